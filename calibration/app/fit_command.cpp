#include "commands.hpp"

#include "fit/calibration.hpp"
#include "fit/summary.hpp"
#include "report/report.hpp"
#include "results/run_manifest.hpp"
#include "common/files.hpp"
#include "common/input_error.hpp"
#include "results/tables.hpp"  // ResultsError

#include <splash/model.hpp>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <memory>

namespace calibrate {
namespace {

struct FitOptions {
  std::vector<std::string> results;
  std::string output;
  int bootstrap = 200;
  std::vector<std::string> checks;
  std::string report_dir;
  bool validate = false;
  fit::WetLaw wet_law = fit::WetLaw::smooth;
};

std::string today() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char buf[16];
  std::strftime(buf, sizeof buf, "%Y-%m-%d", std::gmtime(&now));
  return buf;
}

/// Writes the model to `output` atomically, after checking that it loads.
void write_model(const splash::detail::ModelContents& model, const std::string& output) {
  const std::string text = splash::detail::write_model_toml(model);
  splash::Model::from_toml(text, output);
  common::write_atomically(output, text);
}

/// Refuses a model file the fit could not write before the fit's minutes, not after them (the report
/// folder is created by the report itself).
void require_writable_output(const std::string& output) {
  const std::filesystem::path parent = std::filesystem::path(output).parent_path();
  const std::filesystem::path folder = parent.empty() ? std::filesystem::path(".") : parent;
  if (!std::filesystem::is_directory(folder)) {
    throw common::InputError("-o " + output + ": the folder " + folder.string() + " does not exist");
  }
  if (const std::string problem = common::write_access_problem(folder, false); !problem.empty()) {
    throw common::WriteError("-o " + output + ": cannot write into " + folder.string() + ": " + problem);
  }
}

void fit(const FitOptions& o) {
  require_writable_output(o.output);
  if (!o.checks.empty()) {
    const bool wet = std::any_of(o.results.begin(), o.results.end(),
                                 [](const auto& folder) { return results::has_wet_beds(results::read_manifest(folder)); });
    if (!wet) throw results::ResultsError("--check compares wet beds with a fitted cohesion law: the fit is dry");
  }
  const std::string name = std::filesystem::path(o.output).stem().string();
  const fit::Calibration c = fit::calibrate(o.results, name, o.bootstrap, today(), o.validate, o.wet_law);
  write_model(c.model, o.output);
  std::fputs(fit::summary_text(c, o.output).c_str(), stdout);
  if (c.validation) std::fputs(fit::validation_text(*c.validation).c_str(), stdout);
  if (!o.report_dir.empty()) report::write_report(c, o.output, o.report_dir, o.checks);
}

}  // namespace

void add_fit_command(CLI::App& app, int& status) {
  auto o = std::make_shared<FitOptions>();
  CLI::App* cmd = app.add_subcommand("fit", "Fit the laws to campaigns' results and write a model file");
  cmd->add_option("RESULTS", o->results,
                  "Results folders (each holds run.toml, impacts.csv, ejecta.csv): one for a dry bed; "
                  "one or more of wet beds, fitted together (Sec. IV)")
      ->required();
  cmd->add_option("-o,--output", o->output, "Model file to write, e.g. models/dem2d-dry.toml")->required();
  cmd->add_option("--bootstrap", o->bootstrap, "Bootstrap refits over impacts for the standard errors")
      ->capture_default_str()
      ->check(CLI::Range(0, 100000));
  cmd->add_option("--check", o->checks,
                  "Results folders of wet beds not fitted on: the report sets them against the fitted law (Fig. 10)");
  cmd->add_flag("--validate", o->validate,
                "Also refit leaving out each packing and each wet bed, and score the predictions of what was left out");
  cmd->add_option_function<std::string>(
         "--wet-law", [o](const std::string& law) { o->wet_law = law == "paper" ? fit::WetLaw::paper : fit::WetLaw::smooth; },
         "Law fitted to wet beds: smooth (a smooth onset, an angle-dependent threshold and smooth power laws, "
         "schema splash-model/2) or paper (Eqs. 22-24 with the hinge of Eq. 10); docs/theory.md")
      ->check(CLI::IsMember({"smooth", "paper"}))
      ->default_str("smooth");
  cmd->add_option("--report", o->report_dir, "Also write figures (PNG) and a Markdown page of the fit into this folder");
  cmd->callback([o, &status] {
    fit(*o);
    status = 0;
  });
}

}  // namespace calibrate
