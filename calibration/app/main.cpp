// splash-calibrate: runs DEM impact campaigns and fits the laws to their results. Parses
// the command line and calls the campaign library; bad input gives one line on stderr and exit 2.
#include "campaign/runner.hpp"
#include "fit/least_squares.hpp"
#include "fit_command.hpp"

#include <splash/errors.hpp>

#include "parse_command_line.hpp"  // src/internal: shared with the splash CLI

#include <splash/version.hpp>

#include <CLI/CLI.hpp>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <tuple>

namespace {

std::atomic<bool> stop_requested{false};

extern "C" void on_interrupt(int) {
  stop_requested = true;
  std::signal(SIGINT, SIG_DFL);  // a second Ctrl-C ends at once; --resume still loses nothing
}

/// "K/N" -> (K - 1, N).
std::pair<int, int> parse_part(const std::string& text) {
  const auto slash = text.find('/');
  try {
    if (slash != std::string::npos) {
      const int k = std::stoi(text.substr(0, slash)), n = std::stoi(text.substr(slash + 1));
      if (n >= 1 && k >= 1 && k <= n) return {k - 1, n};
    }
  } catch (const std::exception&) {
  }
  throw campaign::CampaignError("--part '" + text + "': expected K/N with 1 <= K <= N, e.g. 2/4");
}

int run(const std::string& path, bool resume, int threads, const std::string& part, bool plan_only) {
  const campaign::CampaignSpec spec = campaign::load_campaign(path);
  if (plan_only) {
    std::printf("%s: %zu impacts on %zu beds, results in %s\n", spec.name.c_str(), campaign::plan(spec).size(),
                spec.beds.size(), spec.output.c_str());
    for (const auto& line : campaign::describe_beds(spec)) std::printf("%s\n", line.c_str());
    return 0;
  }
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
  campaign::RunOptions options;
  options.resume = resume;
  options.threads = threads;
  options.stop = &stop_requested;
  options.log = [](const std::string& line) { std::cerr << line << std::endl; };
  if (!part.empty()) std::tie(options.part, options.parts) = parse_part(part);
  const campaign::RunSummary s = campaign::run_campaign(spec, options);
  if (s.complete) {
    std::cerr << spec.name << ": complete, " << s.total << " impacts (" << s.done_now << " run now in "
              << static_cast<long>(s.wall_seconds) << " s); results in "
              << campaign::part_folder(spec, options.part, options.parts) << "\n";
    return 0;
  }
  std::cerr << spec.name << ": stopped with " << s.done_before + s.done_now << " of " << s.total
            << " impacts done; run again with --resume to complete it\n";
  return 130;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"splash-calibrate: DEM impact campaigns that calibrate splash models"};
  app.set_version_flag("--version", SPLASH_VERSION_STRING);
  app.require_subcommand(1);
  std::string campaign_path;
  bool resume = false;
  int threads = 0;
  CLI::App* run_cmd = app.add_subcommand("run", "Run a campaign: build or reuse its packing, then its impacts on all cores");
  run_cmd->add_option("CAMPAIGN", campaign_path, "Campaign file (TOML, docs/calibration.md)")->required();
  run_cmd->add_flag("--resume", resume, "Complete the results already in the output folder");
  run_cmd->add_option("--threads", threads, "Worker threads (default: every core)")->check(CLI::NonNegativeNumber);
  run_cmd->footer("Ctrl-C stops after the impacts in progress; nothing is lost: run again with --resume.");
  bool plan_only = false;
  run_cmd->add_flag("--plan", plan_only, "Print the beds (cohesion, stiffness, step) and the impact count, and run nothing");
  std::string part;
  run_cmd->add_option("--part", part, "Run only part K of N (impacts with id % N == K - 1), for several processes or machines");
  int merge_parts = 0;
  std::string merge_campaign;
  CLI::App* merge_cmd = app.add_subcommand("merge", "Join the complete parts of a campaign run with --part K/N");
  merge_cmd->add_option("CAMPAIGN", merge_campaign, "Campaign file")->required();
  merge_cmd->add_option("--parts", merge_parts, "N, the number of parts")->required()->check(CLI::PositiveNumber);
  std::vector<std::string> results;
  std::string model_out, report_dir;
  int bootstrap = 200;
  CLI::App* fit_cmd = app.add_subcommand("fit", "Fit the laws to campaigns' results and write a model file");
  fit_cmd->add_option("RESULTS", results,
                      "Results folders (each holds campaign.toml, impacts.csv, ejecta.csv): one for a dry bed; "
                      "one or more of wet beds, fitted together (Sec. IV)")
      ->required();
  fit_cmd->add_option("-o,--output", model_out, "Model file to write, e.g. models/dem2d-dry.toml")->required();
  fit_cmd->add_option("--bootstrap", bootstrap, "Bootstrap refits over impacts for the standard errors")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  std::vector<std::string> check_dirs;
  fit_cmd->add_option("--check", check_dirs,
                      "Results folders of wet beds not fitted on: the report sets them against the fitted law (Fig. 10)");
  fit_cmd->add_option("--report", report_dir, "Also write figures (PNG) and a Markdown page of the fit into this folder");
  if (const auto status = splash::cli::parse_command_line(app, argc, argv, "splash-calibrate")) return *status;
  try {
    if (*run_cmd) return run(campaign_path, resume, threads, part, plan_only);
    if (*merge_cmd) {
      const campaign::CampaignSpec spec = campaign::load_campaign(merge_campaign);
      const std::size_t n = campaign::merge_parts(spec, merge_parts);
      std::cerr << spec.name << ": merged " << merge_parts << " parts, " << n << " impacts, into " << spec.output << "\n";
      return 0;
    }
    if (*fit_cmd) return fit_command(results, model_out, bootstrap, report_dir, check_dirs);
  } catch (const common::InputError& e) {  // a campaign file or results folder that cannot be used
    std::cerr << "splash-calibrate: error: " << e.what() << "\n";
    return 2;
  } catch (const fit::FitError& e) {
    std::cerr << "splash-calibrate: fit failed: " << e.what() << "\n";
    return 1;
  } catch (const splash::Error& e) {
    std::cerr << "splash-calibrate: the fitted model does not load: " << e.what() << "\n";
    return 1;
  } catch (const dem::Error& e) {
    std::cerr << "splash-calibrate: DEM stopped: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "splash-calibrate: internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
