#include "report.hpp"

#include "fit/event_fit.hpp"  // record_of_event
#include "fit/summary.hpp"
#include "results/tables.hpp"

#include <splash/model.hpp>
#include <splash/units.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <tuple>

namespace report {
namespace {

/// Has a report script (calibration/report/SCRIPT) draw the figures and DIR/report.md from the results
/// and DIR/fit.json.
void run_script(const char* script, const std::vector<std::string>& results, const std::string& dir,
                const std::vector<std::string>& checks = {}) {
  // Debian's interpreter, which has python3-matplotlib (another python3 may come first on PATH), with
  // the library's Python package, so that the scripts evaluate laws by the library itself.
  std::string command = std::string("PYTHONPATH='") + SPLASH_PYTHON_DIR + "' SPLASH_LIBRARY='" + SPLASH_SHARED_LIBRARY +
                        "' /usr/bin/python3 '" + SPLASH_REPORT_DIR + "/" + script + "' --fit '" + dir + "/fit.json' --out '" +
                        dir + "'";
  for (const auto& r : results) command += " --results '" + r + "'";
  for (const auto& c : checks) command += " --check '" + c + "'";
  if (std::system(command.c_str()) != 0) {
    throw ReportError("the report script failed (needs python3-matplotlib: scripts/setup): " + command);
  }
  std::printf("report: %s (%s)\n", dir.c_str(), script);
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
