#include "report.hpp"

#include "fit/event_fit.hpp"  // record_of_event
#include "fit/summary.hpp"
#include "results/tables.hpp"

#include <splash/model.hpp>
#include <splash/units.hpp>

#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <tuple>

extern char** environ;

namespace report {
namespace {

namespace fs = std::filesystem;

/// Where the report scripts and the library's Python package are: installed, under the prefix of
/// this executable (PREFIX/bin/splash-calibrate, PREFIX/share/splash/report), or else the build
/// tree's (the source tree's scripts, the built library).
struct ScriptPlace {
  fs::path scripts;
  fs::path python_package;  ///< for PYTHONPATH
  std::string library;      ///< for SPLASH_LIBRARY; "" where the installed package finds its own
};

ScriptPlace script_place() {
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  const fs::path prefix = exe.parent_path() / SPLASH_BIN_TO_PREFIX;
  if (!error && fs::exists(prefix / SPLASH_INSTALLED_REPORT_DIR / "sec3_report.py")) {
    return {(prefix / SPLASH_INSTALLED_REPORT_DIR).lexically_normal(), (prefix / SPLASH_INSTALLED_PYTHON_DIR).lexically_normal(), ""};
  }
  return {SPLASH_REPORT_DIR, SPLASH_PYTHON_DIR, SPLASH_SHARED_LIBRARY};
}

/// The interpreter: $SPLASH_PYTHON, else the one chosen when the project was configured (Debian's
/// /usr/bin/python3, which has python3-matplotlib; another python3 may come first on PATH).
std::string python_interpreter() {
  const char* chosen = std::getenv("SPLASH_PYTHON");
  return chosen && *chosen ? chosen : SPLASH_PYTHON_INTERPRETER;
}

/// Has a report script (SCRIPT, in the place above) draw the figures and DIR/report.md from the results
/// and DIR/fit.json. Spawned without a shell: no path needs quoting.
void run_script(const char* script, const std::vector<std::string>& results, const std::string& dir,
                const std::vector<std::string>& checks = {}) {
  const ScriptPlace place = script_place();
  const std::string interpreter = python_interpreter();
  std::vector<std::string> args{interpreter, (place.scripts / script).string(), "--fit", dir + "/fit.json", "--out", dir};
  for (const auto& r : results) args.insert(args.end(), {"--results", r});
  for (const auto& c : checks) args.insert(args.end(), {"--check", c});
  // The environment with the package on PYTHONPATH (and the built library where it is not installed).
  std::vector<std::string> env{"PYTHONPATH=" + place.python_package.string()};
  if (!place.library.empty()) env.push_back("SPLASH_LIBRARY=" + place.library);
  for (char** e = environ; *e; ++e) {
    if (std::strncmp(*e, "PYTHONPATH=", 11) != 0 && std::strncmp(*e, "SPLASH_LIBRARY=", 15) != 0) env.emplace_back(*e);
  }
  const auto pointers = [](std::vector<std::string>& strings) {
    std::vector<char*> out;
    for (auto& s : strings) out.push_back(s.data());
    out.push_back(nullptr);
    return out;
  };
  std::vector<char*> argv = pointers(args), envp = pointers(env);
  pid_t pid = 0;
  if (const int failed = posix_spawn(&pid, interpreter.c_str(), nullptr, nullptr, argv.data(), envp.data())) {
    throw ReportError("cannot start " + interpreter + " (set SPLASH_PYTHON to a python3 with matplotlib): " +
                      std::strerror(failed));
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw ReportError("the report script " + (place.scripts / script).string() + " failed (it needs python3-matplotlib: "
                      "scripts/setup; run it with SPLASH_PYTHON to choose another interpreter)");
  }
  std::printf("report: %s (%s)\n", dir.c_str(), (place.scripts / script).c_str());
}

/// Draws, from the fitted model, ten events at every (bed, angle, Fr) point per DEM impact there, and
/// writes them as results files into `folder`: the report sets their histograms against the DEM's.
void write_model_sample(const std::string& folder, const std::string& model_file,
                        const std::vector<results::ImpactRecord>& dem) {
  const splash::Model model = splash::Model::from_file(model_file).with_range_policy(splash::RangePolicy::extrapolate);
  std::map<std::tuple<double, double, double, double>, int> points;
  for (const auto& r : dem) ++points[{r.co, r.omega, r.theta_deg, r.fr}];
  splash::Generator g(1);
  std::vector<results::ImpactRecord> sample;
  for (const auto& [point, count] : points) {
    const auto& [co, omega, theta_deg, fr] = point;
    const splash::Bed bed = model.bed(co, omega);
    for (int i = 0; i < 10 * count; ++i) {
      results::ImpactRecord r = fit::record_of_event(bed.sample(fr, splash::radians(theta_deg), g), fr, theta_deg, co, omega);
      r.id = static_cast<std::int64_t>(sample.size());
      sample.push_back(std::move(r));
    }
  }
  std::filesystem::create_directories(folder);
  results::write_results(folder, std::move(sample));
}

}  // namespace

void write_report(const fit::Calibration& c, const std::string& model_path, const std::string& dir,
                  const std::vector<std::string>& checks) {
  std::filesystem::create_directories(dir);
  {
    nlohmann::ordered_json summary = fit::summary_json(c, model_path);
    if (c.validation) summary["validation"] = fit::validation_json(*c.validation);
    std::ofstream json(dir + "/fit.json");
    json << summary.dump(1) << "\n";
    if (!json.flush()) throw ReportError("cannot write " + dir + "/fit.json");
  }
  std::vector<std::string> folders;
  for (const auto& r : c.runs) folders.push_back(r.folder);
  run_script(c.dry ? "sec3_report.py" : "sec4_report.py", folders, dir, checks);
  if (c.events) {
    write_model_sample(dir + "/model-sample", model_path, c.records);
    run_script("events_report.py", folders, dir);
  }
}

}  // namespace report
