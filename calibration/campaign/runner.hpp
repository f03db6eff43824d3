// The campaign runner: independent impact tasks, each with its own derived seed, run on all cores
// from one shared relaxed packing, appended to the results files as each finishes, resumable after an
// interruption of any kind. Results depend on the campaign file alone, not on the number of threads.
#ifndef CAMPAIGN_RUNNER_HPP
#define CAMPAIGN_RUNNER_HPP

#include "common/write_error.hpp"
#include "results/run_manifest.hpp"
#include "results/tables.hpp"
#include "spec.hpp"

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace campaign {

/// One impact to run: everything needed to reproduce it.
struct ImpactTask {
  std::int64_t id = 0;
  std::size_t bed = 0;                    ///< index in spec.beds
  std::size_t series = 0;                 ///< index in spec.series

  double fr = 0.0;
  double theta_deg = 0.0;
  double x = 0.0;
  std::uint64_t seed = 0;
};

/// The campaign's impacts in id order: bed, series, theta, Fr, then repeat; x drawn from the task's own
/// seed. Every bed takes the same impacts: the seed derives from the impact's place within its bed.
std::vector<ImpactTask> plan(const CampaignSpec& spec);

/// Where the packing cache keeps bed `bed_index`'s packings, named by everything that shapes them: its
/// dry pour, and the bed settled from it ("" when the bed is the dry packing itself: no bridges, and the
/// pour's stiffness, step and friction).
struct PackingPaths {
  std::string dry, settled;
};
PackingPaths packing_paths(const CampaignSpec& spec, std::size_t bed_index);
/// Bed `bed_index`'s dry packing poured and relaxed (a minute per 1,600 grains), and the bed settled
/// from it with its bridges and at its stiffness: what obtain_packing caches.
protocol::Packing pour_packing(const CampaignSpec& spec, std::size_t bed_index);
protocol::Packing settle_packing(const CampaignSpec& spec, std::size_t bed_index, const protocol::Packing& dry);
/// Throws common::WriteError unless the packing cache can take new files: checked before a pour's
/// minutes, not after them.
void require_writable_cache(const CampaignSpec& spec);
/// One line on what a new packing turned out to be: its grains, bulk volume fraction, coordination.
void log_packing(const protocol::Packing& packing, const std::function<void(const std::string&)>& log);

/// The relaxed packing of bed `bed_index`: the dry packing is poured once (at [packing]'s k_n and dt),
/// then settled with the bed's bridges and at its stiffness; both are cached in spec.packing_cache
/// (keyed by everything that shapes them) and reused.
protocol::Packing obtain_packing(const CampaignSpec& spec, std::size_t bed_index,
                                 const std::function<void(const std::string&)>& log);

/// Every bed's packing into spec.packing_cache (poured, settled or found there), and no impact: what
/// the parts of a campaign then load instead of each pouring its own.
void prepare_packings(const CampaignSpec& spec, const std::function<void(const std::string&)>& log);

struct RunOptions {
  bool resume = false;            ///< complete an existing results folder instead of refusing it
  int threads = 0;                ///< 0: every core
  const std::atomic<bool>* stop = nullptr;  ///< set it (e.g. from SIGINT) to stop taking new impacts
  std::int64_t max_new = -1;      ///< stop after this many new impacts (tests simulate interruptions)
  std::function<void(const std::string&)> log;  ///< progress and messages (stderr in the CLI)
  double progress_every = 2.0;    ///< seconds between progress lines
  /// Run only part `part` (0-based) of `parts`: the impacts whose id % parts == part, into
  /// OUTPUT/part-K-of-N (K = part + 1), so that processes or machines can share a campaign;
  /// merge_parts() then joins them.
  int part = 0;
  int parts = 1;
};

/// What the impacts at one Fr cost in this run: the CPU time of the thread that ran each one.
struct FrCost {
  double fr = 0.0;
  std::int64_t impacts = 0;
  double cpu_seconds = 0.0;  ///< summed over those impacts
};

struct RunSummary {
  std::int64_t total = 0;
  std::int64_t done_before = 0;  ///< found in the folder when resuming
  std::int64_t done_now = 0;
  bool complete = false;         ///< every impact done: the files were rewritten sorted by id
  double wall_seconds = 0.0;
  std::vector<FrCost> cost_by_fr;  ///< the impacts run now, by ascending Fr
};

/// Runs the campaign's impacts that are not in its results folder yet. Holds an advisory lock on the
/// folder (FOLDER/.lock) for the run: a second run on the same folder is refused with CampaignError.
/// Throws common::WriteError when a results file cannot be written, after the workers have stopped;
/// what was written is intact, and --resume completes the run once the cause is gone.
RunSummary run_campaign(const CampaignSpec& spec, const RunOptions& options);

/// What the results folder's run.toml says of this campaign: its file, hash, beds and counting rule.
results::RunManifest describe_run(const CampaignSpec& spec);

/// One line per bed: its cohesion, stiffness, step, K = k_n / Gamma and impact count.
std::vector<std::string> describe_beds(const CampaignSpec& spec);

/// The folder a part of a campaign writes to.
std::string part_folder(const CampaignSpec& spec, int part, int parts);

/// Joins the complete parts OUTPUT/part-K-of-N (K = 1..N) of a campaign into OUTPUT, sorted by id: the
/// same files as one run of the whole campaign. Throws CampaignError if a part is missing, incomplete
/// or of another campaign. Returns the number of impacts.
std::size_t merge_parts(const CampaignSpec& spec, int parts);

}  // namespace campaign

#endif
