#include "execution.hpp"

#include "common/files.hpp"
#include "results/run_manifest.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <thread>

#include <fcntl.h>
#include <sys/file.h>
#include <time.h>
#include <unistd.h>

namespace campaign {

using results::ImpactRecord;

namespace {

namespace fs = std::filesystem;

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

/// Appends `text` to `file` and flushes it, or says why it could not.
void append_text(std::FILE* file, const std::string& text, const std::string& path) {
  if (std::fwrite(text.data(), 1, text.size(), file) != text.size() || std::fflush(file) != 0) {
    throw common::WriteError("cannot write " + path + ": " + std::strerror(errno) +
                             "; the impacts written so far are kept: free the space and run again with --resume");
  }
}

}  // namespace

/// flock on FOLDER/.lock: the kernel releases it when the process ends, however it ends, so a killed
/// run never leaves the folder locked.
class ResultsFolder::Lock {
 public:
  explicit Lock(const fs::path& folder) {
    const std::string path = (folder / ".lock").string();
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw common::WriteError("cannot create " + path + ": " + std::strerror(errno));
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      ::close(fd_);
      throw CampaignError(folder.string() +
                          " is in use by another run of this campaign; wait for it to end, or use another output folder");
    }
  }
  ~Lock() { ::close(fd_); }  // closing releases the lock
  Lock(const Lock&) = delete;
  Lock& operator=(const Lock&) = delete;

 private:
  int fd_ = -1;
};

ResultsFolder::ResultsFolder(const CampaignSpec& spec, const std::string& folder, bool resume) : folder_(folder) {
  fs::create_directories(folder);
  lock_ = std::make_unique<Lock>(folder);
  const std::string copy_path = (fs::path(folder) / "campaign.toml").string();
  // What is already there: refuse to mix runs of different campaigns, or to overwrite without --resume.
  std::vector<ImpactRecord> existing = results::read_results(folder);
  if (!existing.empty() && !resume) {
    throw CampaignError(folder + " already holds " + std::to_string(existing.size()) +
                        " impacts: pass --resume to complete them, or choose another output folder");
  }
  if (fs::exists(copy_path) && common::file_text(copy_path) != spec.text) {
    throw CampaignError(copy_path + " differs from " + spec.path +
                        ": these results belong to another campaign (or an edited one); use another output folder");
  }
  write_run_files(spec, folder);
  for (const auto& r : existing) done_.insert(r.id);
  results::write_results(folder, existing);
  impacts_ = std::fopen((fs::path(folder) / "impacts.csv").c_str(), "ab");
  ejecta_ = std::fopen((fs::path(folder) / "ejecta.csv").c_str(), "ab");
  if (!impacts_ || !ejecta_) {
    if (impacts_) std::fclose(impacts_);
    if (ejecta_) std::fclose(ejecta_);
    throw common::WriteError("cannot append to the results files in " + folder + ": " + std::strerror(errno));
  }
}

ResultsFolder::~ResultsFolder() {
  if (impacts_) std::fclose(impacts_);
  if (ejecta_) std::fclose(ejecta_);
}

void ResultsFolder::append(const std::string& ejecta_rows, const std::string& impact_line) {
  append_text(ejecta_, ejecta_rows, folder_ + "/ejecta.csv");
  append_text(impacts_, impact_line, folder_ + "/impacts.csv");
}

bool ResultsFolder::finish(std::size_t total) {
  std::fclose(impacts_);
  std::fclose(ejecta_);
  impacts_ = ejecta_ = nullptr;
  std::vector<ImpactRecord> records = results::read_results(folder_);
  if (records.size() != total) return false;
  results::write_results(folder_, std::move(records));
  return true;
}

void check_part(const RunOptions& options) {
  if (options.parts < 1 || options.part < 0 || options.part >= options.parts) {
    throw CampaignError("part " + std::to_string(options.part + 1) + " of " + std::to_string(options.parts) +
                        " is invalid: parts are numbered 1 to N");
  }
}

void log_run_start(const CampaignSpec& spec, std::size_t left, std::size_t total,
                   const std::function<void(const std::string&)>& log) {
  if (!log || left == 0) return;
  log(spec.name + ": " + std::to_string(left) + " of " + std::to_string(total) + " impacts to run");
  for (const auto& line : describe_beds(spec)) log(line);
}

void write_run_files(const CampaignSpec& spec, const std::string& folder) {
  common::write_atomically((fs::path(folder) / "campaign.toml").string(), spec.text);
  results::write_manifest(folder, describe_run(spec));
}

BedPackings load_packings(const CampaignSpec& spec, const std::vector<ImpactTask>& tasks,
                          const std::function<void(const std::string&)>& log) {
  BedPackings packings(spec.beds.size());
  for (const auto& t : tasks) {
    if (!packings[t.bed]) packings[t.bed] = obtain_packing(spec, t.bed, log);
  }
  return packings;
}

BedWorlds worlds_of(const BedPackings& packings) {
  BedWorlds worlds(packings.size());
  for (std::size_t k = 0; k < packings.size(); ++k) {
    if (packings[k]) worlds[k].emplace(protocol::load_world(*packings[k]));
  }
  return worlds;
}

std::vector<ImpactTask> tasks_left(const CampaignSpec& spec, const std::set<std::int64_t>& done, int part, int parts) {
  std::vector<ImpactTask> left;
  for (const auto& t : plan(spec)) {
    if (t.id % parts == part && !done.count(t.id)) left.push_back(t);
  }
  return left;
}

double expected_cost(const ImpactTask& task, const BedWorlds& beds) {
  const dem::World& bed = *beds.at(task.bed);
  return expected_impact_cost(bed.size(), bed.parameters().dt, task.fr);
}

std::vector<double> order_costliest_first(std::vector<ImpactTask>& tasks, const BedWorlds& beds) {
  std::vector<std::pair<double, ImpactTask>> costed;
  for (const auto& t : tasks) costed.emplace_back(expected_cost(t, beds), t);
  std::stable_sort(costed.begin(), costed.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<double> costs;
  for (std::size_t k = 0; k < costed.size(); ++k) {
    tasks[k] = costed[k].second;
    costs.push_back(costed[k].first);
  }
  return costs;
}

ImpactRecord run_task(const CampaignSpec& spec, const BedWorlds& beds, const ImpactTask& t) {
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
  rec.outcome = protocol::run_impact(*beds.at(t.bed), {t.fr, t.theta_deg, t.x, spec.series[t.series].impactor_diameter},
                                     spec.measure);
  return rec;
}

void FailureLatch::capture() {
  std::lock_guard lock(mutex_);
  if (!first_) first_ = std::current_exception();
  failed_ = true;
}

void FailureLatch::rethrow_if_failed() {
  std::lock_guard lock(mutex_);
  if (first_) std::rethrow_exception(first_);
}

TaskDispenser::TaskDispenser(std::vector<ImpactTask> tasks, const RunOptions& options, const FailureLatch& failure)
    : tasks_(std::move(tasks)), stop_(options.stop), max_new_(options.max_new), failure_(failure) {}

std::optional<ImpactTask> TaskDispenser::next() {
  std::lock_guard lock(mutex_);
  if ((stop_ && stop_->load()) || failure_.failed() || next_ >= tasks_.size()) return std::nullopt;
  if (max_new_ >= 0 && static_cast<std::int64_t>(next_) >= max_new_) return std::nullopt;
  return tasks_[next_++];
}

Recorder::Recorder(const CampaignSpec& spec, ResultsFolder& folder, const std::vector<double>& expected_costs,
                   const RunOptions& options, std::int64_t done_before, std::int64_t total)
    : spec_(spec),
      folder_(folder),
      options_(options),
      done_before_(done_before),
      total_(total),
      progress_(expected_costs),
      started_(std::chrono::steady_clock::now()),
      last_report_(started_) {}

void Recorder::record(double fr, double expected_cost, double cpu_seconds, const std::string& ejecta_rows,
                      const std::string& impact_line) {
  std::lock_guard lock(mutex_);
  folder_.append(ejecta_rows, impact_line);
  FrCost& cost = cost_by_fr_[fr];
  cost.fr = fr;
  ++cost.impacts;
  cost.cpu_seconds += cpu_seconds;
  const std::int64_t n = ++finished_;
  progress_.finished(expected_cost);
  const auto now = std::chrono::steady_clock::now();
  if (!options_.log || std::chrono::duration<double>(now - last_report_).count() < options_.progress_every) return;
  last_report_ = now;
  const double elapsed = std::chrono::duration<double>(now - started_).count();
  char line[200];
  std::snprintf(line, sizeof line, "%s: %lld/%lld impacts (%.1f %%), %.2f impacts/s, about %s left", spec_.name.c_str(),
                static_cast<long long>(done_before_ + n), static_cast<long long>(total_),
                100.0 * static_cast<double>(done_before_ + n) / static_cast<double>(total_),
                static_cast<double>(n) / elapsed, duration_text(progress_.seconds_left(elapsed)).c_str());
  options_.log(line);
}

std::int64_t Recorder::finished() const {
  std::lock_guard lock(mutex_);
  return finished_;
}

std::vector<FrCost> Recorder::cost_by_fr() const {
  std::lock_guard lock(mutex_);
  std::vector<FrCost> costs;
  for (const auto& [fr, cost] : cost_by_fr_) costs.push_back(cost);
  return costs;
}

double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

ImpactFinished recording(Recorder& recorder, const BedWorlds& beds) {
  return [&recorder, &beds](const ImpactTask& task, const ImpactRecord& rec, double cpu) {
    recorder.record(task.fr, expected_cost(task, beds), cpu, results::ejecta_rows(rec), results::impact_row(rec) + "\n");
  };
}

void run_workers(int threads, const std::function<std::optional<ImpactTask>()>& next, const CampaignSpec& spec,
                 const BedWorlds& beds, const ImpactFinished& finished, FailureLatch& failure) {
  auto worker = [&] {
    try {
      while (const std::optional<ImpactTask> task = next()) {
        const double cpu_before = thread_cpu_seconds();
        const ImpactRecord rec = run_task(spec, beds, *task);
        finished(*task, rec, thread_cpu_seconds() - cpu_before);
      }
    } catch (...) {
      failure.capture();
    }
  };
  const int n = threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::vector<std::thread> pool;
  for (int i = 0; i < n; ++i) pool.emplace_back(worker);
  for (auto& th : pool) th.join();
}

}  // namespace campaign
