#include "spec.hpp"

#include "toml_reader.hpp"
#include "validate.hpp"         // format_number  // src/internal: the strict table reader shared with model files

#include "common/files.hpp"  // fnv1a64

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>

namespace campaign {
namespace {

using Reader = splash::detail::TableReader<CampaignError>;

bool positive(double x) { return x > 0.0; }
bool non_negative(double x) { return x >= 0.0; }

// What a campaign may ask for: far beyond any 2D campaign (the shipped ones hold 40 d x 40 d beds of
// 1,600 grains and a few thousand impacts), and small enough that a typo (a repeats of 1e9, a box of
// 1e9 d) is refused while it is read, not after hours or at an allocation that fails.
constexpr std::size_t max_sweep_values = 100'000;
constexpr std::int64_t max_repeats = 1'000'000;
constexpr double max_box_side = 1e4;       // d
constexpr double max_box_area = 1e6;       // d^2: about a million grains
constexpr std::int64_t max_grains = 1'000'000;
constexpr double max_impacts = 1e7;        // beds x points x repeats

/// A list [a, b, ...] or a sweep {from = a, to = b, step = s} (inclusive).
std::vector<double> values(Reader& r, std::string_view key, const std::function<bool(double)>& rule,
                           std::string_view rule_text) {
  const toml::node& node = r.require(key);
  std::vector<double> out;
  if (const toml::array* a = node.as_array()) {
    for (const toml::node& item : *a) out.push_back(r.check_number(item, key, rule, rule_text));
  } else if (const toml::table* t = node.as_table()) {
    Reader sweep(r.origin(), *t, r.key_path(key));
    const double from = sweep.number("from", rule, rule_text);
    const double to = sweep.number("to", rule, rule_text);
    const double step = sweep.number("step", positive, "> 0");
    sweep.reject_unknown({"from", "to", "step"});
    if (to < from) r.fail(&node, key, "'to' must be >= 'from'");
    const double count = std::floor((to - from) / step + 1e-9) + 1.0;
    if (!(count <= static_cast<double>(max_sweep_values))) {
      r.fail(&node, key, "the sweep gives more than " + std::to_string(max_sweep_values) + " values");
    }
    const auto n = static_cast<std::size_t>(count);
    for (std::size_t i = 0; i < n; ++i) out.push_back(from + static_cast<double>(i) * step);
  } else {
    r.fail(&node, key, "expected a list of numbers or a table {from, to, step}");
  }
  if (out.empty()) r.fail(&node, key, "needs at least one value");
  return out;
}

/// A number or a list of numbers, `fallback` alone when the key is absent.
std::vector<double> one_or_more(Reader& r, std::string_view key, double fallback, const std::function<bool(double)>& rule,
                                std::string_view rule_text) {
  const toml::node* node = r.find(key);
  if (!node) return {fallback};
  if (!node->as_array()) return {r.check_number(*node, key, rule, rule_text)};
  return values(r, key, rule, rule_text);
}

double number_or(Reader& r, std::string_view key, double fallback, const std::function<bool(double)>& rule,
                 std::string_view rule_text) {
  const toml::node* node = r.find(key);
  return node ? r.check_number(*node, key, rule, rule_text) : fallback;
}

std::int64_t integer_or(Reader& r, std::string_view key, std::int64_t fallback, std::int64_t min,
                        std::int64_t max = std::numeric_limits<std::int64_t>::max()) {
  const toml::node* node = r.find(key);
  if (!node) return fallback;
  if (!node->is_integer()) r.fail(node, key, "expected an integer");
  const std::int64_t v = *node->value<std::int64_t>();
  if (v < min) r.fail(node, key, "must be >= " + std::to_string(min));
  if (v > max) r.fail(node, key, "must be <= " + std::to_string(max));
  return v;
}

/// [packing] seed: one integer >= 0, or a list of them (an ensemble of beds poured alike).
std::vector<std::uint64_t> seeds(Reader& r) {
  const toml::node* node = r.find("seed");
  if (!node) return {1};
  std::vector<const toml::node*> items;
  if (const toml::array* a = node->as_array()) {
    for (const toml::node& item : *a) items.push_back(&item);
    if (items.empty()) r.fail(node, "seed", "needs at least one value");
  } else {
    items.push_back(node);
  }
  std::vector<std::uint64_t> out;
  for (const toml::node* item : items) {
    if (!item->is_integer() || *item->value<std::int64_t>() < 0) r.fail(node, "seed", "expected an integer >= 0 or a list of them");
    out.push_back(static_cast<std::uint64_t>(*item->value<std::int64_t>()));
  }
  return out;
}

std::string string_or(Reader& r, std::string_view key, const std::string& fallback) {
  const std::string s = r.optional_string(key);
  return s.empty() ? fallback : s;
}

const toml::table& table_or_empty(Reader& r, std::string_view key) {
  static const toml::table empty;
  const toml::table* t = r.subtable(key, false);
  return t ? *t : empty;
}

/// Rounds up to two significant digits (1.59e6 -> 1.6e6).
double round_up_2(double x) {
  const double scale = std::pow(10.0, std::floor(std::log10(x)) - 1.0);
  return std::ceil(x / scale - 1e-9) * scale;
}

}  // namespace

double minimum_stiffness(double co) { return min_stiffness_ratio * co / std::numbers::pi; }

double stiffness_ratio(double k_n, double co) { return k_n * std::numbers::pi / co; }

double default_dt(double k_n, double min_diameter, double density) {
  const double m = density * std::numbers::pi * std::pow(min_diameter, 3) / 6.0;
  const double dt = dem::contact_time(k_n, m) / 25.0;
  const double scale = std::pow(10.0, std::floor(std::log10(dt)));
  return std::floor(dt / scale) * scale;
}

namespace {

/// [bed]: the beds (packing seed) x Co x Omega, each at the impacts' stiffness. Appendix A: with bridges, K = k_n / Gamma
/// must stay >= 5e3, so a k_n left out is raised per bed to the smallest value that keeps it (to two
/// digits), with a step to match; a k_n given below it is refused unless allow_soft_bed = true.
void read_beds(CampaignSpec& c, Reader& root) {
  Reader r(c.path, table_or_empty(root, "bed"), "bed");
  const auto cos = one_or_more(r, "Co", 0.0, non_negative, ">= 0");
  const auto omegas = one_or_more(r, "Omega", 0.0, [](double x) { return x >= 0.0 && x < 1.0; }, "a mass fraction in [0, 1)");
  const toml::node* kn_node = r.find("k_n");
  const toml::node* dt_node = r.find("dt");
  const double k_n = number_or(r, "k_n", c.packing.dem.k_n, positive, "> 0 (m g / d)");
  const double dt = number_or(r, "dt", 0.0, positive, "> 0");
  const bool allow_soft = r.boolean_or("allow_soft_bed", false);
  const double mu = number_or(r, "mu", c.packing.dem.mu, non_negative, ">= 0");
  r.reject_unknown({"Co", "Omega", "k_n", "dt", "mu", "allow_soft_bed"});
  for (std::uint64_t seed : c.packing_seeds) {
    for (double co : cos) {
      for (double omega : omegas) {
        BedSpec b;
        b.packing_seed = seed;
        b.mu = mu;
        b.cohesion.co = co;
        b.cohesion.omega = omega;
        b.k_n = k_n;
        const double needed = b.has_bridges() ? minimum_stiffness(co) : 0.0;
        if (!kn_node) {
          b.k_n = std::max(k_n, needed > 0.0 ? round_up_2(needed) : 0.0);
        } else if (k_n < needed && !allow_soft) {
          char text[320];
          std::snprintf(text, sizeof text,
                        "K = k_n / Gamma = %.4g is below %.0f (Appendix A: a softer bed compacts under its bridges) "
                        "for Co = %g: raise k_n to at least %.4g, leave k_n out to have it chosen, or set "
                        "allow_soft_bed = true",
                        stiffness_ratio(k_n, co), min_stiffness_ratio, co, needed);
          r.fail(kn_node, "k_n", text);
        }
        if (dt_node) {
          b.dt = dt;
        } else if (b.k_n == c.packing.dem.k_n) {
          b.dt = c.packing.dem.dt;
        } else {
          b.dt = default_dt(b.k_n, c.packing.min_diameter, c.packing.dem.density);
        }
        c.beds.push_back(b);
      }
    }
  }
}

ImpactSeries read_one_series(Reader& r, double width) {
  ImpactSeries s;
  s.fr = values(r, "Fr", positive, "> 0");
  s.theta_deg = values(r, "theta_deg", [](double x) { return x > 0.0 && x <= 90.0; }, "in (0, 90] degrees");
  s.repeats = static_cast<int>(integer_or(r, "repeats", s.repeats, 1, max_repeats));
  s.spread = number_or(r, "spread", s.spread, non_negative, ">= 0 (d)");
  s.seed = static_cast<std::uint64_t>(integer_or(r, "seed", 1, 0));
  s.impactor_diameter = number_or(r, "diameter", 1.0, positive, "> 0 (d)");
  if (s.spread > 0.5 * width - 2.0) r.fail(r.find("spread"), "spread", "leaves less than 2 d to the walls");
  r.reject_unknown({"Fr", "theta_deg", "repeats", "spread", "seed", "diameter"});
  return s;
}

/// [impacts] (one series) or [[impacts]] (several, run in order on every bed).
void read_series(CampaignSpec& c, Reader& root) {
  const toml::node& node = root.require("impacts");
  if (const toml::array* list = node.as_array()) {
    if (list->empty() || !list->is_array_of_tables()) root.fail(&node, "impacts", "expected a table or an array of tables");
    for (std::size_t i = 0; i < list->size(); ++i) {
      Reader r(c.path, *list->get(i)->as_table(), "impacts[" + std::to_string(i) + "]");
      c.series.push_back(read_one_series(r, c.packing.width));
    }
    return;
  }
  Reader r(c.path, *root.subtable("impacts", true), "impacts");
  c.series.push_back(read_one_series(r, c.packing.width));
}

}  // namespace

CampaignSpec load_campaign(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CampaignError(path + ": cannot open the campaign file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_campaign(text.str(), path);
}

CampaignSpec parse_campaign(const std::string& text, const std::string& path) {
  toml::table root_table;
  try {
    root_table = splash::detail::parse_toml(text, path);
  } catch (const toml::parse_error& err) {
    throw CampaignError(path, static_cast<int>(err.source().begin.line), "", "not valid TOML: " + std::string(err.description()));
  }
  CampaignSpec c;
  c.path = path;
  c.text = text;
  c.hash = common::fnv1a64(text);
  Reader root(path, root_table, "");
  const std::string schema = root.string("schema");
  if (schema != "splash-campaign/1") root.fail(root.find("schema"), "schema", "unknown schema \"" + schema + "\" (expected \"splash-campaign/1\")");
  c.name = root.string("name");

  {
    Reader r(path, table_or_empty(root, "packing"), "packing");
    protocol::PackingSpec& p = c.packing;
    const auto box_side = [](double x) { return x > 0.0 && x <= max_box_side; };
    p.width = number_or(r, "width", p.width, box_side, "in (0, 1e4] (d)");
    p.fill_height = number_or(r, "fill_height", p.fill_height, box_side, "in (0, 1e4] (d)");
    if (p.width * p.fill_height > max_box_area) {
      r.fail(r.find("width") ? r.find("width") : r.find("fill_height"), "width",
             "width x fill_height must be <= 1e6 d^2 (about a million grains)");
    }
    p.wall_diameter = number_or(r, "wall_diameter", p.wall_diameter, positive, "> 0");
    p.min_diameter = number_or(r, "min_diameter", p.min_diameter, positive, "> 0");
    p.max_diameter = number_or(r, "max_diameter", p.max_diameter, positive, "> 0");
    if (p.max_diameter < p.min_diameter) r.fail(r.find("max_diameter"), "max_diameter", "must be >= min_diameter");
    p.grains = static_cast<std::size_t>(integer_or(r, "grains", 0, 0, max_grains));
    c.packing_seeds = seeds(r);
    p.seed = c.packing_seeds.front();
    p.dem.k_n = number_or(r, "k_n", p.dem.k_n, positive, "> 0 (m g / d)");
    p.dem.e_n = number_or(r, "e_n", p.dem.e_n, [](double x) { return x > 0.0 && x <= 1.0; }, "in (0, 1]");
    p.dem.mu = number_or(r, "mu", p.dem.mu, non_negative, ">= 0");
    p.dem.dt = number_or(r, "dt", default_dt(p.dem.k_n, p.min_diameter, p.dem.density), positive, "> 0");
    p.rest_energy = number_or(r, "rest_energy", p.rest_energy, positive, "> 0");
    p.max_time = number_or(r, "max_time", p.max_time, positive, "> 0");
    r.reject_unknown({"width", "fill_height", "wall_diameter", "min_diameter", "max_diameter", "grains", "seed", "k_n",
                      "e_n", "mu", "dt", "rest_energy", "max_time"});
  }
  read_beds(c, root);
  read_series(c, root);
  double impacts = 0.0;
  for (const ImpactSeries& s : c.series) {
    impacts += static_cast<double>(s.fr.size()) * static_cast<double>(s.theta_deg.size()) * s.repeats;
  }
  impacts *= static_cast<double>(c.beds.size());
  if (impacts > max_impacts) {
    root.fail(root.find("impacts"), "impacts",
              "the campaign asks for " + splash::detail::format_number(impacts) +
                  " impacts (beds x Fr x theta x repeats), more than 1e7: split it into several campaigns");
  }
  {
    Reader r(path, table_or_empty(root, "measurement"), "measurement");
    protocol::MeasureSpec& m = c.measure;
    m.rise = number_or(r, "rise", m.rise, positive, "> 0 (d)");
    m.max_time = number_or(r, "max_time", m.max_time, positive, "> 0");
    m.end_early = r.boolean_or("end_early", m.end_early);
    m.check_every = static_cast<int>(integer_or(r, "check_every", m.check_every, 1));
    m.margin = number_or(r, "margin", m.margin, non_negative, ">= 0 (d)");
    m.active_depth = number_or(r, "active_depth", m.active_depth, non_negative, ">= 0 (d; 0: the whole bed moves)");
    const std::string reference = string_or(r, "reference", "grain");
    if (reference == "surface") {
      m.reference = protocol::EjectionReference::surface;
    } else if (reference != "grain") {
      r.fail(r.find("reference"), "reference", "expected \"grain\" (its own height) or \"surface\" (the bed surface)");
    }
    const std::string boundary = string_or(r, "active_boundary", "rigid");
    if (boundary == "absorbing") {
      m.absorbing_boundary = true;
    } else if (boundary != "rigid") {
      r.fail(r.find("active_boundary"), "active_boundary", "expected \"rigid\" or \"absorbing\"");
    }
    if (m.absorbing_boundary && !(m.active_depth > 0.0)) {
      r.fail(r.find("active_boundary"), "active_boundary", "needs active_depth > 0 (without a held layer there is no boundary)");
    }
    r.reject_unknown({"rise", "max_time", "end_early", "check_every", "margin", "reference", "active_depth", "active_boundary"});
  }
  {
    Reader r(path, table_or_empty(root, "output"), "output");
    c.output = string_or(r, "folder", "results/" + c.name);
    c.packing_cache = string_or(r, "packing_cache", "results/packings");
    r.reject_unknown({"folder", "packing_cache"});
  }
  root.optional_string("description");
  root.reject_unknown({"schema", "name", "description", "packing", "bed", "impacts", "measurement", "output"});
  return c;
}

bool CampaignSpec::cohesive() const {
  return std::any_of(beds.begin(), beds.end(), [](const BedSpec& b) { return b.has_bridges(); });
}

namespace {
std::pair<double, double> range_of(const std::vector<ImpactSeries>& series, std::vector<double> ImpactSeries::*member) {
  double lo = HUGE_VAL, hi = -HUGE_VAL;
  for (const auto& s : series) {
    for (double v : s.*member) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  return {lo, hi};
}
}  // namespace

std::pair<double, double> CampaignSpec::fr_range() const { return range_of(series, &ImpactSeries::fr); }
std::pair<double, double> CampaignSpec::theta_range() const { return range_of(series, &ImpactSeries::theta_deg); }

}  // namespace campaign
