#include "run_manifest.hpp"

#include "tables.hpp"  // ResultsError

#include "common/files.hpp"

#include "toml_reader.hpp"  // src/internal: the strict table reader shared with model and campaign files

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <sstream>

namespace results {
namespace {

constexpr std::string_view schema_id = "splash-run/1";
using Reader = splash::detail::TableReader<ResultsError>;

bool positive(double x) { return x > 0.0; }
bool non_negative(double x) { return x >= 0.0; }

std::string hex64(std::uint64_t x) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(x));
  return buf;
}

/// A seed: an integer >= 0 (campaign files give seeds as TOML integers, so they fit in int64).
std::uint64_t seed_value(Reader& r, std::string_view key) {
  const toml::node& node = r.require(key);
  const std::optional<std::int64_t> v = node.is_integer() ? node.value<std::int64_t>() : std::nullopt;
  if (!v || *v < 0) r.fail(&node, key, "expected an integer >= 0");
  return static_cast<std::uint64_t>(*v);
}

/// A seed as a TOML integer.
std::int64_t seed_entry(std::uint64_t seed) {
  if (seed > static_cast<std::uint64_t>(INT64_MAX)) throw ResultsError("seed " + std::to_string(seed) + " does not fit a TOML integer");
  return static_cast<std::int64_t>(seed);
}

}  // namespace

bool has_wet_beds(const RunManifest& run) {
  return std::any_of(run.beds.begin(), run.beds.end(), [](const BedRecord& b) { return b.has_bridges(); });
}

void write_manifest(const std::string& folder, const RunManifest& run) {
  toml::table root{{"schema", std::string(schema_id)},
                   {"campaign", run.campaign},
                   {"campaign_path", run.campaign_path},
                   {"campaign_fnv1a64", hex64(run.campaign_hash)},
                   {"engine", run.engine},
                   {"seed", seed_entry(run.seed)}};
  toml::table measurement{{"rise", run.rise}, {"reference", run.reference}};
  if (run.active_depth > 0.0) measurement.insert("active_depth", run.active_depth);  // absent: the whole bed moved
  if (run.absorbing_boundary) measurement.insert("active_boundary", "absorbing");     // absent: rigid
  root.insert("measurement", std::move(measurement));
  root.insert("packing", toml::table{{"box_width", run.box_width},
                                     {"fill_height", run.fill_height},
                                     {"min_diameter", run.min_diameter},
                                     {"max_diameter", run.max_diameter},
                                     {"e_n", run.e_n}});
  toml::array beds;
  for (const BedRecord& b : run.beds) {
    beds.push_back(toml::table{{"packing", seed_entry(b.packing)},
                               {"Co", b.co},
                               {"Omega", b.omega},
                               {"k_n", b.k_n},
                               {"dt", b.dt},
                               {"mu", b.mu}});
  }
  root.insert("bed", std::move(beds));
  std::ostringstream text;
  text << "# The run behind impacts.csv and ejecta.csv (docs/calibration.md, \"Results files\")\n" << root << "\n";
  common::write_atomically(folder + "/run.toml", text.str());
}

RunManifest read_manifest(const std::string& folder) {
  const std::string path = folder + "/run.toml";
  if (!std::filesystem::exists(path)) {
    throw ResultsError(path + ": missing: " + folder + " is not a results folder of this version");
  }
  toml::table table;
  try {
    table = splash::detail::parse_toml(common::file_text(path), path);
  } catch (const toml::parse_error& err) {
    throw ResultsError(path, static_cast<int>(err.source().begin.line), "", "not valid TOML: " + std::string(err.description()));
  }
  Reader root(path, table, "");
  if (root.string("schema") != schema_id) {
    root.fail(root.find("schema"), "schema", "unknown schema (this version reads \"" + std::string(schema_id) + "\")");
  }
  RunManifest run;
  run.campaign = root.string("campaign");
  run.campaign_path = root.string("campaign_path");
  const std::string hash = root.string("campaign_fnv1a64");
  try {
    run.campaign_hash = std::stoull(hash, nullptr, 16);
  } catch (const std::exception&) {
    root.fail(root.find("campaign_fnv1a64"), "campaign_fnv1a64", "\"" + hash + "\" is not a 64-bit hexadecimal hash");
  }
  run.engine = root.string("engine");
  run.seed = seed_value(root, "seed");
  {
    Reader m(path, *root.subtable("measurement", true), "measurement");
    run.rise = m.number("rise", non_negative, ">= 0");
    run.reference = m.string("reference");
    if (run.reference != "surface" && run.reference != "grain") {
      m.fail(m.find("reference"), "reference", "expected \"surface\" or \"grain\"");
    }
    if (const toml::node* depth = m.find("active_depth")) {
      run.active_depth = m.check_number(*depth, "active_depth", non_negative, ">= 0 (d)");
    }
    if (m.find("active_boundary")) {
      const std::string boundary = m.string("active_boundary");
      if (boundary != "absorbing" && boundary != "rigid") {
        m.fail(m.find("active_boundary"), "active_boundary", "expected \"rigid\" or \"absorbing\"");
      }
      run.absorbing_boundary = boundary == "absorbing";
    }
    m.reject_unknown({"rise", "reference", "active_depth", "active_boundary"});
  }
  {
    Reader p(path, *root.subtable("packing", true), "packing");
    run.box_width = p.number("box_width", positive, "> 0");
    run.fill_height = p.number("fill_height", positive, "> 0");
    run.min_diameter = p.number("min_diameter", positive, "> 0");
    run.max_diameter = p.number("max_diameter", positive, "> 0");
    run.e_n = p.number("e_n", [](double e) { return e > 0.0 && e <= 1.0; }, "in (0, 1]");
    p.reject_unknown({"box_width", "fill_height", "min_diameter", "max_diameter", "e_n"});
  }
  const toml::node& beds_node = root.require("bed");
  const toml::array* beds = beds_node.as_array();
  if (!beds || beds->empty()) root.fail(&beds_node, "bed", "expected one [[bed]] table or more");
  for (std::size_t i = 0; i < beds->size(); ++i) {
    const toml::table* t = beds->get(i)->as_table();
    if (!t) root.fail(beds->get(i), "bed", "expected [[bed]] tables");
    Reader b(path, *t, "bed[" + std::to_string(i) + "]");
    BedRecord bed;
    bed.packing = seed_value(b, "packing");
    bed.co = b.number("Co", non_negative, ">= 0");
    bed.omega = b.number("Omega", [](double x) { return x >= 0.0 && x < 1.0; }, "in [0, 1)");
    bed.k_n = b.number("k_n", positive, "> 0");
    bed.dt = b.number("dt", positive, "> 0");
    bed.mu = b.number("mu", non_negative, ">= 0");
    b.reject_unknown({"packing", "Co", "Omega", "k_n", "dt", "mu"});
    run.beds.push_back(bed);
  }
  root.reject_unknown({"schema", "campaign", "campaign_path", "campaign_fnv1a64", "engine", "seed", "measurement", "packing",
                       "bed"});
  return run;
}

}  // namespace results
