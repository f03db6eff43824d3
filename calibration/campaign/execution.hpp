// The pieces a run of a campaign is made of, shared by one process (runner.cpp) and by the ranks of an
// MPI job (cluster/): the results folder it completes, the beds' relaxed worlds, the impacts left in the
// order they are handed out, one impact run into its record, and the worker threads. Whoever runs an
// impact, its record depends only on its task and a copy of its bed, and the finished files are sorted
// by id: the order in which impacts are handed out or finish changes no byte of the results.
#ifndef CAMPAIGN_EXECUTION_HPP
#define CAMPAIGN_EXECUTION_HPP

#include "progress.hpp"
#include "runner.hpp"

#include "dem/world.hpp"

#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace campaign {

/// A run's results folder, held for the run by an advisory lock (FOLDER/.lock, released by the kernel
/// however the process ends). Opening it refuses a folder of another campaign, or one that holds
/// impacts without `resume`; then it writes campaign.toml and run.toml and rewrites the results files
/// from what they hold, so that torn lines and orphan ejecta are gone, and opens them for appending.
class ResultsFolder {
 public:
  ResultsFolder(const CampaignSpec& spec, const std::string& folder, bool resume);
  ~ResultsFolder();
  ResultsFolder(const ResultsFolder&) = delete;
  ResultsFolder& operator=(const ResultsFolder&) = delete;

  const std::set<std::int64_t>& done() const { return done_; }
  /// Appends one impact: its ejecta rows first, its impact line last (with its newline), flushed, so
  /// that an impact counts as done only once its row is complete. Not thread-safe: callers serialise.
  /// Throws common::WriteError; what was written before is intact.
  void append(const std::string& ejecta_rows, const std::string& impact_line);
  /// Closes the files; when they hold all `total` impacts, rewrites them sorted by id (the same bytes
  /// however the run went) and returns true.
  bool finish(std::size_t total);

 private:
  class Lock;
  std::string folder_;
  std::unique_ptr<Lock> lock_;
  std::set<std::int64_t> done_;
  std::FILE* impacts_ = nullptr;
  std::FILE* ejecta_ = nullptr;
};

/// Throws CampaignError unless options.part is one of options.parts.
void check_part(const RunOptions& options);

/// The run's first lines: how many impacts are left of `total`, and the beds (none when nothing is left).
void log_run_start(const CampaignSpec& spec, std::size_t left, std::size_t total,
                   const std::function<void(const std::string&)>& log);

/// The campaign file's exact text and the run's run.toml, beside the results: what a fit and a resume
/// check them against.
void write_run_files(const CampaignSpec& spec, const std::string& folder);

/// The relaxed packing of each bed that has impacts to run (empty for the others).
using BedPackings = std::vector<std::optional<protocol::Packing>>;
/// Their worlds: an impact copies its bed's.
using BedWorlds = std::vector<std::optional<dem::World>>;

/// The packings of the beds `tasks` hit, each obtained once (obtain_packing: poured or loaded).
BedPackings load_packings(const CampaignSpec& spec, const std::vector<ImpactTask>& tasks,
                          const std::function<void(const std::string&)>& log);
BedWorlds worlds_of(const BedPackings& packings);

/// The impacts of part `part` of `parts` that are not in `done`.
std::vector<ImpactTask> tasks_left(const CampaignSpec& spec, const std::set<std::int64_t>& done, int part, int parts);

/// An impact's expected cost (progress.hpp), from its bed's grains and step and its Fr.
double expected_cost(const ImpactTask& task, const BedWorlds& beds);

/// Sorts `tasks` costliest first (ties by id), so that the longest impacts do not finish last, and
/// returns their expected costs in that order (what Progress and Recorder weigh them by).
std::vector<double> order_costliest_first(std::vector<ImpactTask>& tasks, const BedWorlds& beds);

/// Runs one impact on a copy of its bed: its record, with its bed and packing.
results::ImpactRecord run_task(const CampaignSpec& spec, const BedWorlds& beds, const ImpactTask& task);

/// The first failure of a run's threads, kept to be rethrown once every thread has stopped.
class FailureLatch {
 public:
  /// Keeps the exception being handled, unless one is kept already. Call from a catch block.
  void capture();
  bool failed() const { return failed_.load(); }
  void rethrow_if_failed();

 private:
  std::mutex mutex_;
  std::exception_ptr first_;
  std::atomic<bool> failed_{false};
};

/// Hands out a run's impacts in order, one at a time, to any thread; none once stopped, failed or past
/// `max_new` (RunOptions).
class TaskDispenser {
 public:
  TaskDispenser(std::vector<ImpactTask> tasks, const RunOptions& options, const FailureLatch& failure);
  std::optional<ImpactTask> next();
  std::size_t size() const { return tasks_.size(); }

 private:
  std::vector<ImpactTask> tasks_;
  const std::atomic<bool>* stop_;
  std::int64_t max_new_;
  const FailureLatch& failure_;
  std::mutex mutex_;
  std::size_t next_ = 0;
};

/// What a run records of each finished impact: its rows into the results folder, its CPU time by Fr,
/// and a progress line every options.progress_every seconds. Thread-safe.
class Recorder {
 public:
  /// `expected_costs`: of every impact to be run now (progress.hpp).
  Recorder(const CampaignSpec& spec, ResultsFolder& folder, const std::vector<double>& expected_costs,
           const RunOptions& options, std::int64_t done_before, std::int64_t total);
  /// Throws common::WriteError, as ResultsFolder::append.
  void record(double fr, double expected_cost, double cpu_seconds, const std::string& ejecta_rows,
              const std::string& impact_line);
  std::int64_t finished() const;
  std::vector<FrCost> cost_by_fr() const;  ///< by ascending Fr

 private:
  const CampaignSpec& spec_;
  ResultsFolder& folder_;
  const RunOptions& options_;
  std::int64_t done_before_, total_;
  mutable std::mutex mutex_;
  Progress progress_;
  std::map<double, FrCost> cost_by_fr_;
  std::int64_t finished_ = 0;
  std::chrono::steady_clock::time_point started_, last_report_;
};

/// CPU seconds of the calling thread: what one impact costs, whatever the other threads do.
double thread_cpu_seconds();

/// Called with each finished impact: its task, its record and the CPU seconds of the thread that ran it.
using ImpactFinished = std::function<void(const ImpactTask&, const results::ImpactRecord&, double)>;

/// What a run's own threads do with each impact they finish: record it into `recorder` (the rows this
/// engine writes, weighed by the impact's expected cost on `beds`).
ImpactFinished recording(Recorder& recorder, const BedWorlds& beds);

/// Runs `threads` worker threads (0: every core), each taking tasks from `next` until it gives none and
/// handing each finished impact to `finished`; returns when all have stopped. The first exception of
/// any of them goes to `failure` (whose next() then gives no more tasks, if `next` asks it).
void run_workers(int threads, const std::function<std::optional<ImpactTask>()>& next, const CampaignSpec& spec,
                 const BedWorlds& beds, const ImpactFinished& finished, FailureLatch& failure);

}  // namespace campaign

#endif
