#include "mpi_run.hpp"

#include "campaign/execution.hpp"
#include "dem/error.hpp"
#include "protocol/packing_file.hpp"

#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <climits>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <mutex>
#include <stdexcept>
#include <thread>

#include <sched.h>
#include <unistd.h>

namespace cluster {

using campaign::ImpactTask;
using results::ImpactRecord;

namespace {

// Rank 0 receives requests, results, failures and farewells; the others receive the setup's verdict,
// task ids and the run's end.
enum Tag : int { tag_request = 1, tag_result, tag_failure, tag_done, tag_setup, tag_tasks, tag_end };

/// The launcher's process (mpirun, orted, slurmstepd), the parent of every rank while the job lives.
const pid_t launcher = getppid();

/// What a rank waiting for a message does between looks: a millisecond is nothing beside an impact's
/// second, and leaves the core to the threads that simulate. A rank whose launcher is gone (mpirun
/// killed, or ended at a time limit before its ranks) ends there: no peer is left to answer, and every
/// result rank 0 received is already in its files.
void nap() {
  if (getppid() != launcher) std::_Exit(130);
  std::this_thread::sleep_for(std::chrono::milliseconds(1));
}

std::optional<MPI_Status> probe(int source, int tag) {
  int flag = 0;
  MPI_Status status;
  MPI_Iprobe(source, tag, MPI_COMM_WORLD, &flag, &status);
  if (!flag) return std::nullopt;
  return status;
}

MPI_Status wait_for_message(int source, int tag) {
  for (;;) {
    if (const auto status = probe(source, tag)) return *status;
    nap();
  }
}

std::string receive_text(const MPI_Status& status) {
  int n = 0;
  MPI_Get_count(&status, MPI_CHAR, &n);
  std::string text(static_cast<std::size_t>(n), '\0');
  MPI_Recv(text.data(), n, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return text;
}

void send_text(const std::string& text, int to, int tag) {
  MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, to, tag, MPI_COMM_WORLD);
}

int receive_int(const MPI_Status& status) {
  int value = 0;
  MPI_Recv(&value, 1, MPI_INT, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return value;
}

void send_int(int value, int to, int tag) { MPI_Send(&value, 1, MPI_INT, to, tag, MPI_COMM_WORLD); }

std::vector<std::int64_t> receive_ids(const MPI_Status& status) {
  int n = 0;
  MPI_Get_count(&status, MPI_INT64_T, &n);
  std::vector<std::int64_t> ids(static_cast<std::size_t>(n));
  MPI_Recv(ids.data(), n, MPI_INT64_T, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return ids;
}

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

/// Every bed's packing from rank 0 to every rank, once: its file's text (exact hex floats), so each
/// rank's world is rank 0's bit for bit. Collective; empty beds stay empty. Returns the bytes sent.
long long broadcast_packings(campaign::BedPackings& packings, bool root) {
  long long bytes = 0;
  for (std::size_t k = 0; k < packings.size(); ++k) {
    std::string text = root && packings[k] ? protocol::packing_text(*packings[k]) : std::string();
    long long n = static_cast<long long>(text.size());
    MPI_Bcast(&n, 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
    if (n > INT_MAX) throw dem::Error("bed " + std::to_string(k + 1) + "'s packing is too large to broadcast (over 2 GB)");
    if (n == 0) continue;
    bytes += n;
    text.resize(static_cast<std::size_t>(n));
    MPI_Bcast(text.data(), static_cast<int>(n), MPI_CHAR, 0, MPI_COMM_WORLD);
    if (!root) packings[k] = protocol::parse_packing(text, "bed " + std::to_string(k + 1) + "'s packing from rank 0");
  }
  return bytes;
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
int coordinate(const MpiSession& session, const campaign::CampaignSpec& spec, const campaign::RunOptions& options,
               int threads, const std::function<int(const campaign::RunSummary&)>& report) {
  const auto started = std::chrono::steady_clock::now();
  std::optional<campaign::ResultsFolder> folder;
  std::vector<ImpactTask> pending;
  campaign::BedPackings packings;
  try {
    campaign::check_part(options);
    folder.emplace(spec, campaign::part_folder(spec, options.part, options.parts), options.resume);
    pending = campaign::tasks_left(spec, folder->done(), options.part, options.parts);
    campaign::log_run_start(spec, pending.size(), pending.size() + folder->done().size(), options.log);
    packings = campaign::load_packings(spec, pending, options.log);
  } catch (...) {
    for (int r = 1; r < session.ranks(); ++r) send_text("failed", r, tag_setup);  // rank 0 reports why
    throw;
  }
  for (int r = 1; r < session.ranks(); ++r) send_text("", r, tag_setup);
  const auto broadcast_started = std::chrono::steady_clock::now();
  const long long broadcast_bytes = broadcast_packings(packings, true);
  const double broadcast_seconds = seconds_since(broadcast_started);
  const campaign::BedWorlds beds = campaign::worlds_of(packings);
  packings.clear();
  if (options.log && !pending.empty()) {
    options.log("MPI: " + std::to_string(session.ranks()) + " ranks of " + std::to_string(threads) + " threads each");
  }

  campaign::RunSummary summary;
  summary.done_before = static_cast<std::int64_t>(folder->done().size());
  summary.total = summary.done_before + static_cast<std::int64_t>(pending.size());
  campaign::order_costliest_first(pending, beds);
  std::vector<double> costs;
  for (const auto& t : pending) costs.push_back(campaign::expected_cost(t, beds));
  campaign::Recorder recorder(spec, *folder, costs, options, summary.done_before, summary.total);
  campaign::FailureLatch failure;
  campaign::TaskDispenser dispenser(std::move(pending), options, failure);
  const std::vector<ImpactTask> all = campaign::plan(spec);

  std::thread own([&] {
    campaign::run_workers(
        threads, [&] { return dispenser.next(); }, spec, beds,
        [&](const ImpactTask& task, const ImpactRecord& rec, double cpu) {
          recorder.record(task.fr, campaign::expected_cost(task, beds), cpu, results::ejecta_rows(rec),
                          results::impact_row(rec) + "\n");
        },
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
    MPI_Send(ids.data(), static_cast<int>(ids.size()), MPI_INT64_T, to, tag_tasks, MPI_COMM_WORLD);
  };
  // What serving the other ranks costs rank 0's main thread: the figure that says how many ranks one
  // coordinator can feed (docs/cluster.md).
  long long messages = 0;
  double serving_seconds = 0.0;
  for (int active = session.ranks() - 1; active > 0;) {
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
  if (options.log && session.ranks() > 1) {
    char line[200];
    std::snprintf(line, sizeof line, "MPI: packings broadcast in %.3f s (%.1f MB); rank 0 served %lld messages, %.1f us each",
                  broadcast_seconds, 1e-6 * static_cast<double>(broadcast_bytes), messages,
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
  for (int r = 1; r < session.ranks(); ++r) send_int(error ? 0 : status, r, tag_end);
  if (error) std::rethrow_exception(error);
  return status;
}

/// Every other rank: its share of threads, fed task ids by rank 0 and sending back each result, until
/// rank 0 has no more to give or this rank is told to stop.
int work(const campaign::CampaignSpec& spec, const campaign::RunOptions& options, int threads) {
  if (!receive_text(wait_for_message(0, tag_setup)).empty()) return 0;  // rank 0 reports why
  campaign::BedPackings packings(spec.beds.size());
  broadcast_packings(packings, false);
  const campaign::BedWorlds beds = campaign::worlds_of(packings);
  packings.clear();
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

MpiSession::MpiSession() {
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  if (provided < MPI_THREAD_FUNNELED) {
    MPI_Finalize();
    throw std::runtime_error("this MPI does not let threads run beside its main thread (MPI_THREAD_FUNNELED)");
  }
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks_);
}

MpiSession::~MpiSession() { MPI_Finalize(); }

int run_campaign_on_ranks(const MpiSession& session, const campaign::CampaignSpec& spec,
                          const campaign::RunOptions& options,
                          const std::function<int(const campaign::RunSummary&)>& report) {
  const int threads = threads_per_rank(options.threads);
  if (session.rank() == 0) return coordinate(session, spec, options, threads, report);
  return work(spec, options, threads);
}

}  // namespace cluster
