#include "mpi_run.hpp"

#include "messages.hpp"
#include "packings.hpp"

#include "campaign/execution.hpp"
#include "dem/error.hpp"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <mutex>
#include <stdexcept>
#include <thread>

#include <sched.h>

namespace cluster {

using campaign::ImpactTask;
using results::ImpactRecord;

namespace {

/// One finished impact as a rank sends it to rank 0: the rows rank 0 appends, byte for byte what it
/// would have written itself, and how many new tasks the rank asks for with it.
struct ResultMessage {
  std::int64_t id = 0;
  int want = 0;
  double cpu_seconds = 0.0;
  std::string ejecta_rows, impact_line;
};

std::string encode(const ResultMessage& m) {
  char header[96];
  std::snprintf(header, sizeof header, "%lld %d %a %zu\n", static_cast<long long>(m.id), m.want, m.cpu_seconds,
                m.ejecta_rows.size());
  return header + m.ejecta_rows + m.impact_line;
}

ResultMessage decode(const std::string& text) {
  ResultMessage m;
  long long id = 0;
  std::size_t ejecta = 0;
  int used = 0;
  if (std::sscanf(text.c_str(), "%lld %d %la %zu\n%n", &id, &m.want, &m.cpu_seconds, &ejecta, &used) != 4 ||
      static_cast<std::size_t>(used) + ejecta > text.size()) {
    throw std::runtime_error("a malformed result message between ranks");
  }
  m.id = id;
  m.ejecta_rows = text.substr(static_cast<std::size_t>(used), ejecta);
  m.impact_line = text.substr(static_cast<std::size_t>(used) + ejecta);
  return m;
}

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

/// Threads for each rank when --threads does not say: the cores the launcher bound this rank to, but no
/// more than its share of the node's (an unbound rank may run anywhere on the node). Collective.
int threads_per_rank(int asked) {
  MPI_Comm node;
  MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node);
  int ranks_here = 1;
  MPI_Comm_size(node, &ranks_here);
  MPI_Comm_free(&node);
  if (asked > 0) return asked;
  cpu_set_t mask;
  const int bound = sched_getaffinity(0, sizeof mask, &mask) == 0 ? CPU_COUNT(&mask) : 1;
  const int share = static_cast<int>(std::max(1u, std::thread::hardware_concurrency())) / ranks_here;
  return std::max(1, std::min(bound, share));
}

std::string failure_text(campaign::FailureLatch& failure) {
  try {
    failure.rethrow_if_failed();
  } catch (const std::exception& e) {
    return e.what();
  } catch (...) {
  }
  return "an unknown error";
}

/// Rank 0: the results folder, the packings, the dispenser that its own threads and the other ranks
/// take from, and every result written as it arrives.
int coordinate(const MpiEnvironment& mpi, const campaign::CampaignSpec& spec, const campaign::RunOptions& options,
               int threads, const std::function<int(const campaign::RunSummary&)>& report, bool& peers_told) {
  const auto started = std::chrono::steady_clock::now();
  std::optional<campaign::ResultsFolder> folder;
  std::vector<ImpactTask> pending;
  std::string state;
  try {
    campaign::check_part(options);
    folder.emplace(spec, campaign::part_folder(spec, options.part, options.parts), options.resume);
    pending = campaign::tasks_left(spec, folder->done(), options.part, options.parts);
    campaign::log_run_start(spec, pending.size(), pending.size() + folder->done().size(), options.log);
    state = cache_state(spec, pending);
  } catch (...) {
    for (int r = 1; r < mpi.ranks(); ++r) send_text("F", r, tag_setup);  // rank 0 reports why
    peers_told = true;
    throw;
  }
  for (int r = 1; r < mpi.ranks(); ++r) send_text("K" + state, r, tag_setup);
  const auto sharing_started = std::chrono::steady_clock::now();
  const campaign::BedWorlds beds =
      campaign::worlds_of(make_packings_on_ranks(0, mpi.ranks(), spec, state, options.log));
  const double sharing_seconds = seconds_since(sharing_started);
  if (options.log && !pending.empty()) {
    options.log("MPI: " + std::to_string(mpi.ranks()) + " ranks of " + std::to_string(threads) + " threads each");
  }

  campaign::RunSummary summary;
  summary.done_before = static_cast<std::int64_t>(folder->done().size());
  summary.total = summary.done_before + static_cast<std::int64_t>(pending.size());
  const std::vector<double> costs = campaign::order_costliest_first(pending, beds);
  campaign::Recorder recorder(spec, *folder, costs, options, summary.done_before, summary.total);
  campaign::FailureLatch failure;
  campaign::TaskDispenser dispenser(std::move(pending), options, failure);
  const std::vector<ImpactTask> all = campaign::plan(spec);

  std::thread own([&] {
    campaign::run_workers(threads, [&] { return dispenser.next(); }, spec, beds, campaign::recording(recorder, beds),
                          failure);
  });
  auto hand_out = [&](int count, int to) {
    if (count <= 0) return;
    std::vector<std::int64_t> ids;
    while (static_cast<int>(ids.size()) < count) {
      const std::optional<ImpactTask> task = dispenser.next();
      if (!task) break;
      ids.push_back(task->id);
    }
    send_ids(ids, to, tag_tasks);
  };
  // What serving the other ranks costs rank 0's main thread: the figure that says how many ranks one
  // coordinator can feed (docs/cluster.md).
  long long messages = 0;
  double serving_seconds = 0.0;
  for (int active = mpi.ranks() - 1; active > 0;) {
    const std::optional<MPI_Status> status = probe(MPI_ANY_SOURCE, MPI_ANY_TAG);
    if (!status) {
      nap();
      continue;
    }
    const auto served = std::chrono::steady_clock::now();
    ++messages;
    const int from = status->MPI_SOURCE;
    switch (status->MPI_TAG) {
      case tag_request:
        hand_out(receive_int(*status), from);
        break;
      case tag_result: {
        const ResultMessage m = decode(receive_text(*status));
        try {
          const ImpactTask& task = all.at(static_cast<std::size_t>(m.id));
          recorder.record(task.fr, campaign::expected_cost(task, beds), m.cpu_seconds, m.ejecta_rows, m.impact_line);
        } catch (...) {
          failure.capture();
        }
        hand_out(m.want, from);
        break;
      }
      case tag_failure: {
        const std::string what = receive_text(*status);
        try {
          throw dem::Error("rank " + std::to_string(from) + ": " + what);
        } catch (...) {
          failure.capture();
        }
        break;
      }
      default:  // tag_done: that rank has sent all its results
        receive_text(*status);
        --active;
    }
    serving_seconds += seconds_since(served);
  }
  own.join();
  if (options.log && mpi.ranks() > 1) {
    char line[200];
    std::snprintf(line, sizeof line, "MPI: packings made and shared in %.3f s; rank 0 served %lld messages, %.1f us each",
                  sharing_seconds, messages,
                  messages ? 1e6 * serving_seconds / static_cast<double>(messages) : 0.0);
    options.log(line);
  }

  int status = 0;
  std::exception_ptr error;
  try {
    failure.rethrow_if_failed();
    summary.done_now = recorder.finished();
    summary.cost_by_fr = recorder.cost_by_fr();
    summary.complete = folder->finish(static_cast<std::size_t>(summary.total));
    summary.wall_seconds = seconds_since(started);
    status = report(summary);
  } catch (...) {
    error = std::current_exception();
  }
  for (int r = 1; r < mpi.ranks(); ++r) send_int(error ? 0 : status, r, tag_end);
  peers_told = true;
  if (error) std::rethrow_exception(error);
  return status;
}

/// Every other rank: its share of threads, fed task ids by rank 0 and sending back each result, until
/// rank 0 has no more to give or this rank is told to stop.
int work(const MpiEnvironment& mpi, const campaign::CampaignSpec& spec, const campaign::RunOptions& options,
         int threads) {
  const std::string setup = receive_text(wait_for_message(0, tag_setup));
  if (setup.front() != 'K') return 0;  // rank 0 reports why
  const campaign::BedWorlds beds =
      campaign::worlds_of(make_packings_on_ranks(mpi.rank(), mpi.ranks(), spec, setup.substr(1), {}));
  const std::vector<ImpactTask> all = campaign::plan(spec);

  std::mutex mutex;  // guards what follows
  std::condition_variable task_arrived, result_ready;
  std::deque<std::int64_t> queue;
  bool no_more = false, workers_done = false;
  std::deque<ResultMessage> outbox;
  campaign::FailureLatch failure;
  auto stopping = [&] { return (options.stop && options.stop->load()) || failure.failed(); };

  auto next = [&]() -> std::optional<ImpactTask> {
    std::unique_lock lock(mutex);
    // Timed: a signal sets the stop flag without notifying anyone.
    while (queue.empty() && !no_more && !stopping()) task_arrived.wait_for(lock, std::chrono::milliseconds(50));
    if (stopping() || queue.empty()) return std::nullopt;
    const std::int64_t id = queue.front();
    queue.pop_front();
    return all.at(static_cast<std::size_t>(id));
  };
  auto finished = [&](const ImpactTask& task, const ImpactRecord& rec, double cpu) {
    {
      std::lock_guard lock(mutex);
      outbox.push_back({task.id, 0, cpu, results::ejecta_rows(rec), results::impact_row(rec) + "\n"});
    }
    result_ready.notify_one();
  };
  std::thread pool([&] {
    campaign::run_workers(threads, next, spec, beds, finished, failure);
    std::lock_guard lock(mutex);
    workers_done = true;
  });

  send_int(threads, 0, tag_request);
  int replies_owed = 1;  // rank 0 answers every request, and every result that asks for more
  bool failure_sent = false;
  for (;;) {
    while (replies_owed > 0) {
      const std::optional<MPI_Status> status = probe(0, tag_tasks);
      if (!status) break;
      const std::vector<std::int64_t> ids = receive_ids(*status);
      --replies_owed;
      {
        std::lock_guard lock(mutex);
        if (ids.empty()) no_more = true;
        queue.insert(queue.end(), ids.begin(), ids.end());
      }
      task_arrived.notify_all();
    }
    std::deque<ResultMessage> to_send;
    bool done = false, asking = false;
    {
      std::lock_guard lock(mutex);
      to_send.swap(outbox);
      done = workers_done;
      asking = !no_more && !stopping();
    }
    for (ResultMessage& m : to_send) {
      m.want = asking ? 1 : 0;
      replies_owed += m.want;
      send_text(encode(m), 0, tag_result);
    }
    if (failure.failed() && !failure_sent) {
      send_text(failure_text(failure), 0, tag_failure);
      failure_sent = true;
    }
    if (done && replies_owed == 0) break;
    std::unique_lock lock(mutex);
    result_ready.wait_for(lock, std::chrono::milliseconds(1), [&] { return !outbox.empty(); });
  }
  pool.join();
  send_text("", 0, tag_done);
  return receive_int(wait_for_message(0, tag_end));
}

}  // namespace

MpiEnvironment::MpiEnvironment() {
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  if (provided < MPI_THREAD_FUNNELED) {
    MPI_Finalize();
    throw std::runtime_error("this MPI does not let threads run beside its main thread (MPI_THREAD_FUNNELED)");
  }
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks_);
}

MpiEnvironment::~MpiEnvironment() { MPI_Finalize(); }

int run_campaign_on_ranks(const MpiEnvironment& mpi, const campaign::CampaignSpec& spec,
                          const campaign::RunOptions& options,
                          const std::function<int(const campaign::RunSummary&)>& report) {
  const int threads = threads_per_rank(options.threads);
  bool peers_told = false;  // rank 0's error reached the other ranks, which then end by themselves
  try {
    if (mpi.rank() == 0) return coordinate(mpi, spec, options, threads, report, peers_told);
    return work(mpi, spec, options, threads);
  } catch (const std::exception& e) {
    if (peers_told) throw;
    // Anywhere else (a pour that fails on some rank, a packing rank 0 cannot cache) the other ranks
    // would wait for this one for ever: say why, and end the job.
    std::fprintf(stderr, "splash-calibrate: rank %d: %s; ending every rank\n", mpi.rank(), e.what());
    MPI_Abort(MPI_COMM_WORLD, 1);
    throw;
  }
}

}  // namespace cluster
