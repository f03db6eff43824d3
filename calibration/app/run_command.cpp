#include "commands.hpp"

#include "campaign/runner.hpp"
#include "cluster/launcher.hpp"
#ifdef SPLASH_HAVE_MPI
#include "cluster/mpi_run.hpp"
#endif

#include <CLI/CLI.hpp>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>
#include <tuple>

namespace calibrate {
namespace {

std::atomic<bool> stop_requested{false};

extern "C" void on_interrupt(int) {
  stop_requested = true;
  std::signal(SIGINT, SIG_DFL);  // a second Ctrl-C ends at once; --resume still loses nothing
}

struct RunOptions {
  std::string campaign;
  bool resume = false;
  int threads = 0;
  std::string part;
  bool plan_only = false;
  bool packings_only = false;
};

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

/// What a run did, on stderr, and its exit status: 0 complete, 130 stopped before the end.
int report_run(const campaign::CampaignSpec& spec, const campaign::RunOptions& options, const campaign::RunSummary& s) {
  // What the impacts cost by Fr (docs/performance.md, "Campaigns").
  for (const auto& c : s.cost_by_fr) {
    std::fprintf(stderr, "%s: Fr = %g: %lld impacts, %.2f s of a core each\n", spec.name.c_str(), c.fr,
                 static_cast<long long>(c.impacts), c.cpu_seconds / static_cast<double>(c.impacts));
  }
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

int run(const RunOptions& o) {
  const campaign::CampaignSpec spec = campaign::load_campaign(o.campaign);
  if (o.plan_only) {
    std::printf("%s: %zu impacts on %zu beds, results in %s\n", spec.name.c_str(), campaign::plan(spec).size(),
                spec.beds.size(), spec.output.c_str());
    for (const auto& line : campaign::describe_beds(spec)) std::printf("%s\n", line.c_str());
    return 0;
  }
  const cluster::Launch launch = cluster::mpi_launch();
  if (o.packings_only) {
    if (launch.by_mpi && launch.ranks.value_or(2) > 1) {
      throw campaign::CampaignError("--packings-only pours on one process: run it without mpirun or srun");
    }
    campaign::prepare_packings(spec, [](const std::string& line) { std::cerr << line << std::endl; });
    std::fprintf(stderr, "%s: the packings of its %zu beds are in %s\n", spec.name.c_str(), spec.beds.size(),
                 spec.packing_cache.c_str());
    return 0;
  }
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
  std::signal(SIGXFSZ, SIG_IGN);  // past a file size limit a write fails (reported, status 74), not the process
  campaign::RunOptions options;
  options.resume = o.resume;
  options.threads = o.threads;
  options.stop = &stop_requested;
  options.log = [](const std::string& line) { std::cerr << line << std::endl; };
  if (!o.part.empty()) std::tie(options.part, options.parts) = parse_part(o.part);
  auto report = [&](const campaign::RunSummary& s) { return report_run(spec, options, s); };
#ifdef SPLASH_HAVE_MPI
  if (launch.by_mpi) {
    const cluster::MpiEnvironment mpi;
    return cluster::run_campaign_on_ranks(mpi, spec, options, report);
  }
#else
  if (launch.by_mpi && launch.ranks.value_or(2) > 1) {
    throw campaign::CampaignError("started as one of several MPI ranks, but this splash-calibrate was built without MPI: "
                                  "install libopenmpi-dev and rebuild it (docs/cluster.md), or use --part K/N");
  }
#endif
  return report(campaign::run_campaign(spec, options));
}

}  // namespace

void add_run_command(CLI::App& app, int& status) {
  auto o = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand("run", "Run a campaign: build or reuse its packing, then its impacts on all cores");
  cmd->add_option("CAMPAIGN", o->campaign, "Campaign file (TOML, docs/calibration.md)")->required();
  cmd->add_flag("--resume", o->resume, "Complete the results already in the output folder");
  cmd->add_option("--threads", o->threads, "Worker threads (default 0: every core; under MPI, per rank: its share of the node's cores)")
      ->check(CLI::Range(0, 4096));
  cmd->footer("Ctrl-C stops after the impacts in progress; nothing is lost: run again with --resume.\n"
              "Under mpirun or srun the ranks share the campaign, its results those of one process (docs/cluster.md).");
  cmd->add_flag("--plan", o->plan_only, "Print the beds (cohesion, stiffness, step) and the impact count, and run nothing");
  cmd->add_flag("--packings-only", o->packings_only,
                "Pour and settle every bed's packing into the cache and run no impact (before the parts of a job array)");
  cmd->add_option("--part", o->part, "Run only part K of N (impacts with id % N == K - 1), for several processes or machines");
  cmd->callback([o, &status] { status = run(*o); });
}

}  // namespace calibrate
