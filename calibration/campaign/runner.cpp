#include "runner.hpp"

#include "execution.hpp"

#include "protocol/packing_file.hpp"
#include "common/files.hpp"
#include "common/random.hpp"
#include "results/run_manifest.hpp"

#include <splash/version.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace campaign {

using results::ImpactRecord;

namespace {

namespace fs = std::filesystem;

/// splitmix64: decorrelated per-task seeds from the campaign seed and the task id.
std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t id) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (id + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

}  // namespace

std::vector<ImpactTask> plan(const CampaignSpec& spec) {
  std::vector<ImpactTask> tasks;
  std::int64_t id = 0;
  for (std::size_t bed = 0; bed < spec.beds.size(); ++bed) {
    // Every bed takes the same impacts (seeds, hence points): differences between beds are then not
    // blurred by where the impacts fell.
    const std::int64_t first_of_bed = id;
    for (std::size_t k = 0; k < spec.series.size(); ++k) {
      const ImpactSeries& series = spec.series[k];
      for (double theta : series.theta_deg) {
        for (double fr : series.fr) {
          for (int r = 0; r < series.repeats; ++r, ++id) {
            ImpactTask t;
            t.id = id;
            t.bed = bed;
            t.series = k;
            t.fr = fr;
            t.theta_deg = theta;
            t.seed = derive_seed(series.seed, static_cast<std::uint64_t>(id - first_of_bed));
            common::Random rng(t.seed);
            t.x = 0.5 * spec.packing.width + series.spread * (2.0 * rng.uniform() - 1.0);
            tasks.push_back(t);
          }
        }
      }
    }
  }
  return tasks;
}

namespace {

/// The recipe of bed `bed_index`'s dry pour: the campaign's packing with the bed's seed.
protocol::Packing pour_recipe(const CampaignSpec& spec, std::size_t bed_index) {
  protocol::Packing recipe;
  recipe.spec = spec.packing;
  recipe.spec.seed = spec.beds.at(bed_index).packing_seed;
  recipe.dem = recipe.spec.dem;
  return recipe;
}

bool settled_from_dry(const CampaignSpec& spec, std::size_t bed_index) {
  const BedSpec& bed = spec.beds.at(bed_index);
  const protocol::PackingSpec& p = spec.packing;
  return bed.has_bridges() || bed.k_n != p.dem.k_n || bed.dt != p.dem.dt || bed.mu != p.dem.mu;
}

std::string cache_file(const CampaignSpec& spec, const char* kind, const std::string& identity) {
  char name[64];
  std::snprintf(name, sizeof name, "%s-%016llx.pack", kind, static_cast<unsigned long long>(common::fnv1a64(identity)));
  return (fs::path(spec.packing_cache) / name).string();
}

}  // namespace

PackingPaths packing_paths(const CampaignSpec& spec, std::size_t bed_index) {
  protocol::Packing recipe = pour_recipe(spec, bed_index);
  const std::string poured = protocol::recipe_identity(recipe);
  PackingPaths paths;
  paths.dry = cache_file(spec, "dry", poured);
  if (!settled_from_dry(spec, bed_index)) return paths;
  // Every bed of a campaign comes from the same poured packing: bridges set and stiffness changed on it,
  // so its identity is the pour's and the settling's.
  const BedSpec& bed = spec.beds[bed_index];
  recipe.cohesion = bed.cohesion;
  recipe.dem.k_n = bed.k_n;
  recipe.dem.dt = bed.dt;
  recipe.dem.mu = bed.mu;
  paths.settled = cache_file(spec, "bed", poured + " settled " + protocol::recipe_identity(recipe));
  return paths;
}

protocol::Packing pour_packing(const CampaignSpec& spec, std::size_t bed_index) {
  return protocol::build_packing(pour_recipe(spec, bed_index).spec);
}

protocol::Packing settle_packing(const CampaignSpec& spec, std::size_t bed_index, const protocol::Packing& dry) {
  const BedSpec& bed = spec.beds.at(bed_index);
  return protocol::activate_cohesion(dry, bed.cohesion, bed.k_n, bed.dt, bed.mu);
}

void log_packing(const protocol::Packing& packing, const std::function<void(const std::string&)>& log) {
  if (!log) return;
  const protocol::PackingStats s = protocol::measure(packing);
  char line[160];
  std::snprintf(line, sizeof line, "packing: %zu bed grains, bulk volume fraction %.3f, coordination %.2f, surface at %.1f d",
                s.bed_grains, s.volume_fraction, s.mean_coordination, s.surface_height);
  log(line);
}

void require_writable_cache(const CampaignSpec& spec) {
  if (const std::string problem = common::write_access_problem(spec.packing_cache, true); !problem.empty()) {
    throw common::WriteError("cannot write the packing cache " + spec.packing_cache + ": " + problem +
                             " ([output] packing_cache names it)");
  }
}

protocol::Packing obtain_packing(const CampaignSpec& spec, std::size_t bed_index,
                                 const std::function<void(const std::string&)>& log) {
  const PackingPaths paths = packing_paths(spec, bed_index);
  require_writable_cache(spec);
  protocol::Packing dry;
  if (fs::exists(paths.dry)) {
    dry = protocol::load_packing(paths.dry);
    if (log) log("packing: reusing " + paths.dry);
  } else {
    if (log) log("packing: pouring and relaxing a new bed (about a minute per 1,600 grains), cached in " + paths.dry);
    dry = pour_packing(spec, bed_index);
    protocol::save_packing(dry, paths.dry);
    log_packing(dry, log);
  }
  if (paths.settled.empty()) return dry;
  if (fs::exists(paths.settled)) {
    if (log) log("packing: reusing " + paths.settled);
    return protocol::load_packing(paths.settled);
  }
  const BedSpec& bed = spec.beds[bed_index];
  char what[160];
  std::snprintf(what, sizeof what, "packing: settling the bed at Co = %g, Omega = %g, k_n = %g, mu = %g, cached in ",
                bed.cohesion.co, bed.cohesion.omega, bed.k_n, bed.mu);
  if (log) log(what + paths.settled);
  protocol::Packing settled = settle_packing(spec, bed_index, dry);
  protocol::save_packing(settled, paths.settled);
  log_packing(settled, log);
  return settled;
}

void prepare_packings(const CampaignSpec& spec, const std::function<void(const std::string&)>& log) {
  for (std::size_t bed = 0; bed < spec.beds.size(); ++bed) obtain_packing(spec, bed, log);
}

results::RunManifest describe_run(const CampaignSpec& spec) {
  results::RunManifest run;
  run.campaign = spec.name;
  run.campaign_path = spec.path;
  run.campaign_hash = spec.hash;
  run.engine = std::string("splash-dem ") + SPLASH_VERSION_STRING + " (2D)";
  run.seed = spec.series.front().seed;
  run.rise = spec.measure.rise;
  run.reference = spec.measure.reference == protocol::EjectionReference::surface ? "surface" : "grain";
  run.active_depth = spec.measure.active_depth;
  run.absorbing_boundary = spec.measure.absorbing_boundary;
  run.box_width = spec.packing.width;
  run.fill_height = spec.packing.fill_height;
  run.min_diameter = spec.packing.min_diameter;
  run.max_diameter = spec.packing.max_diameter;
  run.e_n = spec.packing.dem.e_n;
  for (const BedSpec& b : spec.beds) {
    run.beds.push_back({b.packing_seed, b.cohesion.co, b.cohesion.omega, b.k_n, b.dt, b.mu});
  }
  return run;
}

std::vector<std::string> describe_beds(const CampaignSpec& spec) {
  std::vector<std::string> lines;
  const std::size_t per_bed = plan(spec).size() / spec.beds.size();
  for (std::size_t k = 0; k < spec.beds.size(); ++k) {
    const BedSpec& b = spec.beds[k];
    char ratio[32] = "";
    if (b.has_bridges()) std::snprintf(ratio, sizeof ratio, ", K = %.0f", std::floor(stiffness_ratio(b.k_n, b.cohesion.co)));
    char line[220];
    std::snprintf(line, sizeof line, "bed %zu: packing seed %llu, Co = %g, Omega = %g, k_n = %g, dt = %g, mu = %g%s; %zu impacts",
                  k + 1, static_cast<unsigned long long>(b.packing_seed), b.cohesion.co, b.cohesion.omega, b.k_n, b.dt, b.mu,
                  ratio, per_bed);
    lines.emplace_back(line);
  }
  return lines;
}

std::string part_folder(const CampaignSpec& spec, int part, int parts) {
  if (parts <= 1) return spec.output;
  return (fs::path(spec.output) / ("part-" + std::to_string(part + 1) + "-of-" + std::to_string(parts))).string();
}

RunSummary run_campaign(const CampaignSpec& spec, const RunOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  check_part(options);
  ResultsFolder folder(spec, part_folder(spec, options.part, options.parts), options.resume);
  std::vector<ImpactTask> pending = tasks_left(spec, folder.done(), options.part, options.parts);
  RunSummary summary;
  summary.total = static_cast<std::int64_t>(pending.size() + folder.done().size());
  summary.done_before = static_cast<std::int64_t>(folder.done().size());
  if (!pending.empty()) {
    log_run_start(spec, pending.size(), static_cast<std::size_t>(summary.total), options.log);
    const BedWorlds beds = worlds_of(load_packings(spec, pending, options.log));
    const std::vector<double> costs = order_costliest_first(pending, beds);
    Recorder recorder(spec, folder, costs, options, summary.done_before, summary.total);
    FailureLatch failure;
    TaskDispenser dispenser(std::move(pending), options, failure);
    run_workers(options.threads, [&] { return dispenser.next(); }, spec, beds, recording(recorder, beds), failure);
    failure.rethrow_if_failed();
    summary.done_now = recorder.finished();
    summary.cost_by_fr = recorder.cost_by_fr();
  }
  summary.complete = folder.finish(static_cast<std::size_t>(summary.total));
  summary.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return summary;
}

std::size_t merge_parts(const CampaignSpec& spec, int parts) {
  if (parts < 2) throw CampaignError("merging needs at least 2 parts");
  std::vector<ImpactRecord> all;
  for (int k = 0; k < parts; ++k) {
    const std::string folder = part_folder(spec, k, parts);
    const std::string copy = folder + "/campaign.toml";
    if (!fs::exists(copy)) throw CampaignError(folder + ": part " + std::to_string(k + 1) + " has not been run");
    if (common::file_text(copy) != spec.text) throw CampaignError(folder + ": this part belongs to another campaign");
    std::vector<ImpactRecord> records = results::read_results(folder);
    std::size_t expected = 0;
    for (const auto& t : plan(spec)) expected += t.id % parts == k ? 1 : 0;
    if (records.size() != expected) {
      throw CampaignError(folder + ": part " + std::to_string(k + 1) + " holds " + std::to_string(records.size()) +
                          " of its " + std::to_string(expected) + " impacts: complete it with --resume first");
    }
    all.insert(all.end(), std::make_move_iterator(records.begin()), std::make_move_iterator(records.end()));
  }
  fs::create_directories(spec.output);
  write_run_files(spec, spec.output);
  const std::size_t n = all.size();
  results::write_results(spec.output, std::move(all));
  return n;
}

}  // namespace campaign
