#include "runner.hpp"

#include "progress.hpp"

#include "protocol/packing_file.hpp"
#include "common/files.hpp"
#include "common/random.hpp"
#include "results/run_manifest.hpp"

#include <splash/version.hpp>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <random>
#include <set>
#include <sstream>
#include <thread>

#include <fcntl.h>
#include <time.h>
#include <sys/file.h>
#include <unistd.h>

namespace campaign {

using results::ImpactRecord;
using results::read_results;
using results::write_results;

namespace {

namespace fs = std::filesystem;

/// splitmix64: decorrelated per-task seeds from the campaign seed and the task id.
std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t id) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (id + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

/// The campaign file's exact text and the run's run.toml, beside the results: what a fit and a resume
/// check them against.
void write_run_files(const fs::path& folder, const CampaignSpec& spec) {
  common::write_atomically((folder / "campaign.toml").string(), spec.text);
  results::write_manifest(folder.string(), describe_run(spec));
}

/// CPU time of the calling thread: what one impact costs, whatever the other threads do.
double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

std::string duration_text(double seconds) {
  char buf[32];
  if (seconds < 90) {
    std::snprintf(buf, sizeof buf, "%.0f s", seconds);
  } else if (seconds < 5400) {
    std::snprintf(buf, sizeof buf, "%.0f min", seconds / 60.0);
  } else {
    std::snprintf(buf, sizeof buf, "%.1f h", seconds / 3600.0);
  }
  return buf;
}

/// An advisory lock on a results folder (flock on FOLDER/.lock), held while it lives: the kernel
/// releases it when the process ends, however it ends, so a killed run never leaves the folder locked.
class FolderLock {
 public:
  explicit FolderLock(const fs::path& folder) {
    const std::string path = (folder / ".lock").string();
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw common::WriteError("cannot create " + path + ": " + std::strerror(errno));
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      ::close(fd_);
      throw CampaignError(folder.string() + " is in use by another run of this campaign; wait for it to end, or use another output folder");
    }
  }
  ~FolderLock() { ::close(fd_); }  // closing releases the lock
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
};

/// The packing cache must be able to take what a pour is about to make: checked before the pour's
/// minutes, not after them.
void require_writable_cache(const fs::path& folder) {
  if (const std::string problem = common::write_access_problem(folder, true); !problem.empty()) {
    throw common::WriteError("cannot write the packing cache " + folder.string() + ": " + problem +
                             " ([output] packing_cache names it)");
  }
}

/// Appends `text` to `file` and flushes it, or says why it could not.
void append(std::FILE* file, const std::string& text, const std::string& path) {
  if (std::fwrite(text.data(), 1, text.size(), file) != text.size() || std::fflush(file) != 0) {
    throw common::WriteError("cannot write " + path + ": " + std::strerror(errno) +
                     "; the impacts written so far are kept: free the space and run again with --resume");
  }
}

/// What a new packing turned out to be: its grains, bulk volume fraction and coordination.
void log_stats(const protocol::Packing& packing, const std::function<void(const std::string&)>& log) {
  if (!log) return;
  const protocol::PackingStats s = protocol::measure(packing);
  char line[160];
  std::snprintf(line, sizeof line, "packing: %zu bed grains, bulk volume fraction %.3f, coordination %.2f, surface at %.1f d",
                s.bed_grains, s.volume_fraction, s.mean_coordination, s.surface_height);
  log(line);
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

protocol::Packing obtain_packing(const CampaignSpec& spec, std::size_t bed_index,
                                 const std::function<void(const std::string&)>& log) {
  const BedSpec& bed = spec.beds.at(bed_index);
  protocol::PackingSpec p = spec.packing;
  p.seed = bed.packing_seed;
  protocol::Packing recipe;
  recipe.spec = p;
  recipe.dem = p.dem;
  const std::string poured = protocol::recipe_identity(recipe);
  char name[64];
  std::snprintf(name, sizeof name, "dry-%016llx.pack", static_cast<unsigned long long>(common::fnv1a64(poured)));
  require_writable_cache(spec.packing_cache);
  const std::string dry_path = (fs::path(spec.packing_cache) / name).string();
  protocol::Packing dry;
  if (fs::exists(dry_path)) {
    dry = protocol::load_packing(dry_path);
    if (log) log("packing: reusing " + dry_path);
  } else {
    if (log) log("packing: pouring and relaxing a new bed (about a minute per 1,600 grains), cached in " + dry_path);
    dry = protocol::build_packing(p);
    protocol::save_packing(dry, dry_path);
    log_stats(dry, log);
  }
  if (!bed.has_bridges() && bed.k_n == p.dem.k_n && bed.dt == p.dem.dt && bed.mu == p.dem.mu) return dry;
  // Every bed of a campaign comes from the same poured packing: bridges set and stiffness changed on it,
  // so its identity is the pour's and the settling's.
  recipe.cohesion = bed.cohesion;
  recipe.dem.k_n = bed.k_n;
  recipe.dem.dt = bed.dt;
  recipe.dem.mu = bed.mu;
  std::snprintf(name, sizeof name, "bed-%016llx.pack",
                static_cast<unsigned long long>(common::fnv1a64(poured + " settled " + protocol::recipe_identity(recipe))));
  const std::string bed_path = (fs::path(spec.packing_cache) / name).string();
  if (fs::exists(bed_path)) {
    if (log) log("packing: reusing " + bed_path);
    return protocol::load_packing(bed_path);
  }
  char what[160];
  std::snprintf(what, sizeof what, "packing: settling the bed at Co = %g, Omega = %g, k_n = %g, mu = %g, cached in ",
                bed.cohesion.co, bed.cohesion.omega, bed.k_n, bed.mu);
  if (log) log(what + bed_path);
  protocol::Packing settled = protocol::activate_cohesion(dry, bed.cohesion, bed.k_n, bed.dt, bed.mu);
  protocol::save_packing(settled, bed_path);
  log_stats(settled, log);
  return settled;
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
  auto log = [&](const std::string& s) {
    if (options.log) options.log(s);
  };
  if (options.parts < 1 || options.part < 0 || options.part >= options.parts) {
    throw CampaignError("part " + std::to_string(options.part + 1) + " of " + std::to_string(options.parts) +
                        " is invalid: parts are numbered 1 to N");
  }
  const fs::path folder(part_folder(spec, options.part, options.parts));
  fs::create_directories(folder);
  const FolderLock lock(folder);
  const std::string impacts_path = (folder / "impacts.csv").string(), ejecta_path = (folder / "ejecta.csv").string();
  const std::string copy_path = (folder / "campaign.toml").string();

  // What is already there: refuse to mix runs of different campaigns, or to overwrite without --resume.
  std::vector<ImpactRecord> existing = read_results(folder.string());
  if (!existing.empty() && !options.resume) {
    throw CampaignError(folder.string() + " already holds " + std::to_string(existing.size()) +
                        " impacts: pass --resume to complete them, or choose another output folder");
  }
  if (fs::exists(copy_path) && common::file_text(copy_path) != spec.text) {
    throw CampaignError(copy_path + " differs from " + spec.path +
                        ": these results belong to another campaign (or an edited one); use another output folder");
  }
  write_run_files(folder, spec);
  std::set<std::int64_t> done;
  for (const auto& r : existing) done.insert(r.id);
  // Start the append files afresh from what was read, so that torn lines and orphan ejecta are gone.
  write_results(folder.string(), existing);

  std::vector<ImpactTask> all;
  for (const auto& t : plan(spec)) {
    if (t.id % options.parts == options.part) all.push_back(t);
  }
  std::vector<ImpactTask> pending;
  for (const auto& t : all) {
    if (!done.count(t.id)) pending.push_back(t);
  }
  RunSummary summary;
  summary.total = static_cast<std::int64_t>(all.size());
  summary.done_before = static_cast<std::int64_t>(done.size());
  if (!pending.empty()) {
    log(spec.name + ": " + std::to_string(pending.size()) + " of " + std::to_string(all.size()) + " impacts to run");
    for (const auto& line : describe_beds(spec)) log(line);
    // One relaxed world per bed that still has impacts to run; each impact copies its bed's.
    std::vector<std::optional<dem::World>> beds(spec.beds.size());
    for (const auto& t : pending) {
      if (!beds[t.bed]) beds[t.bed].emplace(protocol::load_world(obtain_packing(spec, t.bed, options.log)));
    }
    // A shuffled order (progress.hpp): an impact's outcome depends only on its own seed and a copy of
    // its bed, and the finished files are sorted by id, so the order changes no result.
    std::shuffle(pending.begin(), pending.end(), std::mt19937_64(0x5eedULL));
    std::vector<double> costs;
    for (const auto& t : pending) costs.push_back(expected_impact_cost(beds[t.bed]->size(), beds[t.bed]->parameters().dt));
    Progress progress(costs);

    std::FILE* impacts = std::fopen(impacts_path.c_str(), "ab");
    std::FILE* ejecta = std::fopen(ejecta_path.c_str(), "ab");
    if (!impacts || !ejecta) {
      throw common::WriteError("cannot append to the results files in " + folder.string() + ": " + std::strerror(errno));
    }
    std::mutex write_mutex;
    std::map<double, FrCost> cost_by_fr;  // with write_mutex held
    std::atomic<std::size_t> next{0};
    std::atomic<std::int64_t> finished{0};
    std::exception_ptr failure;
    std::atomic<bool> failed{false};  // set with `failure`: the workers stop taking impacts
    auto record_failure = [&] {  // with write_mutex held
      if (!failure) failure = std::current_exception();
      failed = true;
    };
    const auto run_started = std::chrono::steady_clock::now();
    auto last_report = run_started;

    auto worker = [&] {
      for (;;) {
        if ((options.stop && options.stop->load()) || failed.load()) return;
        const std::size_t k = next.fetch_add(1);
        if (k >= pending.size()) return;
        if (options.max_new >= 0 && static_cast<std::int64_t>(k) >= options.max_new) return;
        const ImpactTask& t = pending[k];
        ImpactRecord rec;
        rec.id = t.id;
        rec.bed = t.bed;
        rec.packing = spec.beds[t.bed].packing_seed;
        rec.fr = t.fr;
        rec.theta_deg = t.theta_deg;
        rec.co = spec.beds[t.bed].cohesion.co;
        rec.omega = spec.beds[t.bed].cohesion.omega;
        rec.x = t.x;
        rec.seed = t.seed;
        const double cpu_before = thread_cpu_seconds();
        try {
          rec.outcome = protocol::run_impact(*beds[t.bed], {t.fr, t.theta_deg, t.x, spec.series[t.series].impactor_diameter},
                                             spec.measure);
        } catch (...) {
          std::lock_guard lock(write_mutex);
          record_failure();
          return;
        }
        const double cpu = thread_cpu_seconds() - cpu_before;
        std::lock_guard lock(write_mutex);
        if (failure) return;  // another worker failed while this one ran its impact
        // Ejecta first, the impact row last: an impact counts as done only once its row is complete.
        try {
          append(ejecta, ejecta_rows(rec), ejecta_path);
          append(impacts, impact_row(rec) + "\n", impacts_path);
        } catch (...) {
          record_failure();
          return;
        }
        FrCost& cost = cost_by_fr[t.fr];  // the impacts written, as done_now counts them
        cost.fr = t.fr;
        ++cost.impacts;
        cost.cpu_seconds += cpu;
        const std::int64_t n = ++finished;
        progress.finished(costs[k]);
        const auto now = std::chrono::steady_clock::now();
        if (std::chrono::duration<double>(now - last_report).count() >= options.progress_every) {
          last_report = now;
          const double elapsed = std::chrono::duration<double>(now - run_started).count();
          const double rate = static_cast<double>(n) / elapsed;
          char line[200];
          std::snprintf(line, sizeof line, "%s: %lld/%lld impacts (%.1f %%), %.2f impacts/s, about %s left",
                        spec.name.c_str(), static_cast<long long>(summary.done_before + n),
                        static_cast<long long>(summary.total),
                        100.0 * static_cast<double>(summary.done_before + n) / static_cast<double>(summary.total), rate,
                        duration_text(progress.seconds_left(elapsed)).c_str());
          log(line);
        }
      }
    };
    const int threads = options.threads > 0 ? options.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    std::vector<std::thread> pool;
    for (int i = 0; i < threads; ++i) pool.emplace_back(worker);
    for (auto& th : pool) th.join();
    std::fclose(impacts);
    std::fclose(ejecta);
    if (failure) std::rethrow_exception(failure);
    summary.done_now = finished.load();
    for (const auto& [fr, cost] : cost_by_fr) summary.cost_by_fr.push_back(cost);
  }
  const std::vector<ImpactRecord> final_records = read_results(folder.string());
  summary.complete = static_cast<std::int64_t>(final_records.size()) == summary.total;
  if (summary.complete) write_results(folder.string(), final_records);  // sorted: the same bytes however run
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
    std::vector<ImpactRecord> records = read_results(folder);
    std::size_t expected = 0;
    for (const auto& t : plan(spec)) expected += t.id % parts == k ? 1 : 0;
    if (records.size() != expected) {
      throw CampaignError(folder + ": part " + std::to_string(k + 1) + " holds " + std::to_string(records.size()) +
                          " of its " + std::to_string(expected) + " impacts: complete it with --resume first");
    }
    all.insert(all.end(), std::make_move_iterator(records.begin()), std::make_move_iterator(records.end()));
  }
  fs::create_directories(spec.output);
  write_run_files(spec.output, spec);
  const std::size_t n = all.size();
  write_results(spec.output, std::move(all));
  return n;
}

}  // namespace campaign
