// Campaigns end to end on a tiny bed: the campaign file's errors, the plan, a complete run, identical
// results after an interruption (clean or torn) and with one or two threads.
#include "campaign/progress.hpp"
#include "campaign/runner.hpp"
#include "cluster/launcher.hpp"

#include <gtest/gtest.h>

#include <csignal>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <regex>
#include <set>
#include <sstream>

namespace {

namespace fs = std::filesystem;

std::string tiny_campaign(const std::string& folder) {
  return R"(schema = "splash-campaign/1"
name = "tiny"
[packing]
width = 12.0
fill_height = 6.0
seed = 5
[impacts]
Fr = [20, 40]
theta_deg = {from = 40, to = 90, step = 50}
repeats = 3
spread = 2.0
seed = 9
[measurement]
max_time = 10.0
[output]
folder = ")" + folder + R"("
packing_cache = ")" + (fs::path(testing::TempDir()) / "campaign-packings").string() + R"("
)";
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path fresh_folder(const std::string& name) {
  const fs::path p = fs::path(testing::TempDir()) / ("campaign-" + name);
  fs::remove_all(p);
  return p;
}

campaign::RunSummary run(const std::string& folder, campaign::RunOptions options = {}) {
  return campaign::run_campaign(campaign::parse_campaign(tiny_campaign(folder), "tiny.toml"), options);
}

std::string error_of(const std::string& text) {
  try {
    campaign::parse_campaign(text, "c.toml");
  } catch (const campaign::CampaignError& e) {
    return e.what();
  }
  return "";
}

TEST(CampaignFile, ErrorsNameFileLineAndKey) {
  const std::string base = tiny_campaign("x");
  auto edit = [&](const std::string& from, const std::string& to) {
    std::string t = base;
    return t.replace(t.find(from), from.size(), to);
  };
  EXPECT_EQ(error_of(edit("seed = 5", "sead = 5")), "c.toml:6: packing.sead: unknown key (expected one of: width, fill_height, "
                                                   "wall_diameter, min_diameter, max_diameter, grains, seed, k_n, e_n, mu, dt, "
                                                   "rest_energy, max_time)");
  EXPECT_EQ(error_of(edit("repeats = 3", "repeats = 0")), "c.toml:10: impacts.repeats: must be >= 1");
  EXPECT_EQ(error_of(edit("max_time = 10.0", "max_time = 10.0\nactive_depth = -1")),
            "c.toml:15: measurement.active_depth: value -1 is out of range: must be >= 0 (d; 0: the whole bed moves)");
  EXPECT_EQ(error_of(edit("max_time = 10.0", "max_time = 10.0\nactive_depth = 4\nactive_boundary = \"soft\"")),
            "c.toml:16: measurement.active_boundary: expected \"rigid\" or \"absorbing\"");
  EXPECT_EQ(error_of(edit("max_time = 10.0", "max_time = 10.0\nactive_boundary = \"absorbing\"")),
            "c.toml:15: measurement.active_boundary: needs active_depth > 0 (without a held layer there is no boundary)");
  EXPECT_EQ(error_of(edit("Fr = [20, 40]", "Fr = [20, -4]")), "c.toml:8: impacts.Fr: value -4 is out of range: must be > 0");
  EXPECT_NE(error_of(edit("step = 50", "step = 0")).find("impacts.theta_deg.step: value 0 is out of range"), std::string::npos);
  EXPECT_NE(error_of(edit("splash-campaign/1", "splash-campaign/2")).find("c.toml:1: schema: unknown schema"), std::string::npos);
  EXPECT_NE(error_of(edit("spread = 2.0", "spread = 5.0")).find("impacts.spread: leaves less than 2 d to the walls"), std::string::npos);
  EXPECT_NE(error_of(edit("seed = 5", "s\u00e9ed = 5")).find("c.toml:6: not valid TOML: a character beyond ASCII outside a string"),
            std::string::npos);  // refused before toml++, which 3.3.0 would take to undefined behaviour
  std::string no_impacts = base.substr(0, base.find("[impacts]"));
  EXPECT_NE(error_of(no_impacts).find("impacts: missing (required key)"), std::string::npos);
}

TEST(CampaignFile, RequestsBeyondItsBoundsAreRefusedWhileRead) {
  const std::string base = tiny_campaign("x");
  auto edit = [&](const std::string& from, const std::string& to) {
    std::string t = base;
    return t.replace(t.find(from), from.size(), to);
  };
  EXPECT_EQ(error_of(edit("repeats = 3", "repeats = 1000000000")), "c.toml:10: impacts.repeats: must be <= 1000000");
  EXPECT_EQ(error_of(edit("width = 12.0", "width = 1e9")),
            "c.toml:4: packing.width: value 1e+09 is out of range: must be in (0, 1e4] (d)");
  EXPECT_EQ(error_of(edit("width = 12.0\nfill_height = 6.0", "width = 5000.0\nfill_height = 5000.0")),
            "c.toml:4: packing.width: width x fill_height must be <= 1e6 d^2 (about a million grains)");
  EXPECT_NE(error_of(edit("Fr = [20, 40]", "Fr = {from = 1, to = 1e9, step = 1e-3}"))
                .find("impacts.Fr: the sweep gives more than 100000 values"),
            std::string::npos);
  // Each key within its bound, their product not: 2 angles x 50,000 Fr x 1,000 repeats.
  EXPECT_NE(error_of(edit("Fr = [20, 40]\ntheta_deg = {from = 40, to = 90, step = 50}\nrepeats = 3",
                          "Fr = {from = 1, to = 50000, step = 1}\ntheta_deg = {from = 40, to = 90, step = 50}\nrepeats = 1000"))
                .find("the campaign asks for 1e+08 impacts (beds x Fr x theta x repeats), more than 1e7"),
            std::string::npos);
}

TEST(CampaignFile, EveryShippedCampaignParsesAndPlans) {
  int files = 0;
  for (const auto& entry : fs::directory_iterator(SPLASH_CAMPAIGNS_DIR)) {
    if (entry.path().extension() != ".toml") continue;
    ++files;
    const std::string text = slurp(entry.path());
    const std::string name = "calibration/campaigns/" + entry.path().filename().string();
    campaign::CampaignSpec spec;
    ASSERT_NO_THROW(spec = campaign::parse_campaign(text, name)) << name;
    EXPECT_FALSE(campaign::plan(spec).empty()) << name;
    EXPECT_EQ(spec.output, "results/" + spec.name) << name << ": its results belong in results/ under its name";
  }
  EXPECT_GT(files, 30);
}

TEST(CampaignFile, DefaultsAreThePapers) {
  const auto c = campaign::parse_campaign("schema = \"splash-campaign/1\"\nname = \"d\"\n[impacts]\nFr = [40]\ntheta_deg = [10]\n", "d.toml");
  EXPECT_EQ(c.packing.width, 40.0);
  EXPECT_EQ(c.packing.dem.k_n, 2e5);
  EXPECT_EQ(c.packing.dem.dt, 1e-4);  // t_c/25 for a 0.8 d grain at k_n = 2e5, to one digit
  EXPECT_EQ(c.packing.dem.e_n, 0.88);
  ASSERT_EQ(c.series.size(), 1u);
  EXPECT_EQ(c.series[0].repeats, 50);
  ASSERT_EQ(c.beds.size(), 1u);  // dry, impacted at the stiffness it was poured at
  EXPECT_EQ(c.beds[0].k_n, 2e5);
  EXPECT_EQ(c.beds[0].dt, 1e-4);
  EXPECT_EQ(c.measure.rise, 1.0);
  EXPECT_EQ(c.output, "results/d");
  EXPECT_EQ(campaign::default_dt(2e6, 0.8, 6.0 / std::numbers::pi), 4e-5);
}

TEST(CampaignFile, StiffnessRuleOfAppendixA) {
  // K = k_n / Gamma >= 5e3 with Gamma = Co / pi: Co = 1000 needs k_n >= 5e3 x 1000 / pi = 1.59e6.
  const std::string head = "schema = \"splash-campaign/1\"\nname = \"wet\"\n";
  const std::string impacts = "[impacts]\nFr = [40]\ntheta_deg = [10]\n";
  const auto chosen = campaign::parse_campaign(head + "[bed]\nCo = [10.0, 1000.0]\nOmega = 0.01\n" + impacts, "wet.toml");
  ASSERT_EQ(chosen.beds.size(), 2u);
  EXPECT_EQ(chosen.beds[0].k_n, 2e5);  // the default already satisfies K >= 5e3 at Co = 10
  EXPECT_EQ(chosen.beds[0].dt, 1e-4);
  EXPECT_EQ(chosen.beds[1].k_n, 1.6e6);  // raised, rounded up to two digits
  EXPECT_EQ(chosen.beds[1].dt, campaign::default_dt(1.6e6, 0.8, 6.0 / std::numbers::pi));
  EXPECT_EQ(chosen.packing.dem.k_n, 2e5);  // both settled from one dry packing poured at 2e5
  const std::string soft = head + "[bed]\nCo = 1000.0\nOmega = 0.01\nk_n = 2e5\n" + impacts;
  EXPECT_EQ(error_of(soft), "c.toml:6: bed.k_n: K = k_n / Gamma = 628.3 is below 5000 (Appendix A: a softer bed "
                            "compacts under its bridges) for Co = 1000: raise k_n to at least 1.592e+06, leave k_n out "
                            "to have it chosen, or set allow_soft_bed = true");
  const std::string allowed = head + "[bed]\nCo = 1000.0\nOmega = 0.01\nk_n = 2e5\nallow_soft_bed = true\n" + impacts;
  EXPECT_EQ(campaign::parse_campaign(allowed, "wet.toml").beds[0].k_n, 2e5);
  // Without liquid there are no bridges: no rule.
  EXPECT_EQ(error_of(head + "[bed]\nk_n = 2e5\nCo = 1000.0\n" + impacts), "");
}

std::string edit_seed(std::string text, const std::string& seed_line) {
  return text.replace(text.find("k_n = 5e5"), 9, seed_line + "\nk_n = 5e5");
}

TEST(CampaignFile, BedsAndSeries) {
  const std::string text = R"(schema = "splash-campaign/1"
name = "grid"
[packing]
k_n = 5e5
dt = 9e-5
[bed]
Co = [0, 10]
Omega = [0.001, 0.01]
[[impacts]]
Fr = [20, 60]
theta_deg = [10]
repeats = 2
[[impacts]]
Fr = [60]
theta_deg = [10, 40, 60]
repeats = 1
)";
  const auto c = campaign::parse_campaign(text, "grid.toml");
  ASSERT_EQ(c.beds.size(), 4u);  // Co x Omega, Co slowest
  EXPECT_EQ(c.beds[1].cohesion.co, 0.0);
  EXPECT_EQ(c.beds[1].cohesion.omega, 0.01);
  EXPECT_EQ(c.beds[2].cohesion.co, 10.0);
  EXPECT_EQ(c.beds[0].dt, 9e-5);  // the stiffness it was poured at, and its step
  ASSERT_EQ(c.series.size(), 2u);
  EXPECT_EQ(c.fr_range(), std::make_pair(20.0, 60.0));
  EXPECT_EQ(c.theta_range(), std::make_pair(10.0, 60.0));
  const auto tasks = campaign::plan(c);
  ASSERT_EQ(tasks.size(), 4u * (2u * 2u + 3u));  // each bed takes every series
  EXPECT_EQ(tasks[4].series, 1u);
  EXPECT_EQ(tasks[4].theta_deg, 10.0);
  EXPECT_EQ(tasks[6].theta_deg, 60.0);
  EXPECT_EQ(tasks[7].bed, 1u);
  EXPECT_EQ(tasks[27].bed, 3u);
  // An ensemble of packings: every seed takes every bed and every series.
  const auto e = campaign::parse_campaign(edit_seed(text, "seed = [3, 4]"), "grid.toml");
  ASSERT_EQ(e.beds.size(), 8u);
  EXPECT_EQ(e.beds[3].packing_seed, 3u);
  EXPECT_EQ(e.beds[4].packing_seed, 4u);
  EXPECT_EQ(e.beds[4].cohesion.co, 0.0);
  EXPECT_EQ(campaign::plan(e)[7 * 4].seed, tasks[0].seed);  // the second packing takes the same impacts
  EXPECT_NE(error_of(edit_seed(text, "seed = [3, -1]")).find("packing.seed: expected an integer >= 0 or a list of them"),
            std::string::npos);
  // A step that does not follow a stiffness given for the bed is the file's to choose.
  std::string stiff = text;
  stiff.replace(stiff.find("[bed]\n"), 6, "[bed]\nk_n = 2e6\ndt = 3e-5\n");
  EXPECT_EQ(campaign::parse_campaign(stiff, "grid.toml").beds[3].dt, 3e-5);
  EXPECT_EQ(c.beds[0].mu, 0.5);  // the pouring's, unless the bed says otherwise
  std::string loose = text;
  loose.replace(loose.find("[bed]\n"), 6, "[bed]\nmu = 0.3\n");
  EXPECT_EQ(campaign::parse_campaign(loose, "grid.toml").beds[2].mu, 0.3);
  std::string bad = text;
  bad.replace(bad.find("theta_deg = [10, 40, 60]"), 24, "theta_deg = [10, 100]");
  EXPECT_EQ(error_of(bad), "c.toml:15: impacts[1].theta_deg: value 100 is out of range: must be in (0, 90] degrees");
  EXPECT_EQ(error_of("schema = \"splash-campaign/1\"\nname = \"g\"\nimpacts = [1, 2]\n"),
            "c.toml:3: impacts: expected a table or an array of tables");
}

TEST(CampaignPlan, OneTaskPerImpactWithItsOwnSeed) {
  const auto c = campaign::parse_campaign(tiny_campaign("x"), "tiny.toml");
  const auto tasks = campaign::plan(c);
  ASSERT_EQ(tasks.size(), 2u * 2u * 3u);
  EXPECT_EQ(tasks[0].theta_deg, 40.0);
  EXPECT_EQ(tasks[11].theta_deg, 90.0);
  EXPECT_EQ(tasks[3].fr, 40.0);
  for (const auto& t : tasks) {
    EXPECT_GE(t.x, 6.0 - 2.0);
    EXPECT_LE(t.x, 6.0 + 2.0);
  }
  EXPECT_NE(tasks[0].seed, tasks[1].seed);
  EXPECT_EQ(campaign::plan(c)[7].x, tasks[7].x);  // reproducible
}

TEST(CampaignRun, TinyCampaignEndToEnd) {
  const fs::path folder = fresh_folder("complete");
  const auto s = run(folder.string());
  EXPECT_TRUE(s.complete);
  EXPECT_EQ(s.total, 12);
  const auto records = results::read_results(folder.string());
  ASSERT_EQ(records.size(), 12u);
  int rebounds = 0;
  std::size_t ejecta = 0;
  for (const auto& r : records) {
    rebounds += r.outcome.rebound;
    ejecta += r.outcome.ejecta.size();
    EXPECT_TRUE(r.outcome.ended_early) << "impact " << r.id;
    if (r.outcome.rebound) {
      EXPECT_GT(r.outcome.e, 0.0);
    }
  }
  EXPECT_GT(rebounds, 0);
  EXPECT_GT(ejecta, 0u) << "Fr = 40 must splash";
  EXPECT_EQ(slurp(folder / "campaign.toml"), tiny_campaign(folder.string()));
  // run.toml: what the fit needs, the campaign file that ran among it.
  const results::RunManifest manifest = results::read_manifest(folder.string());
  EXPECT_EQ(manifest.campaign_path, "tiny.toml");
  EXPECT_EQ(manifest.campaign_hash, campaign::parse_campaign(tiny_campaign(folder.string()), "tiny.toml").hash);
  ASSERT_EQ(manifest.beds.size(), 1u);
  EXPECT_EQ(manifest.beds[0].packing, records.front().packing);
  EXPECT_EQ(manifest.reference, "grain");  // the campaign file's default
  EXPECT_EQ(manifest.active_depth, 0.0);    // the whole bed moved
  // A second run without --resume is refused rather than mixing runs.
  EXPECT_THROW(run(folder.string()), campaign::CampaignError);
}

TEST(CampaignRun, CohesiveBedsSettleFromOneDryPacking) {
  // Issue 5's series: beds of several Co from one poured packing. Bed 0 (Co = 0: no bridges) must be
  // the dry packing itself and give the dry campaign's outcomes impact for impact.
  const fs::path dry = fresh_folder("dry-reference"), wet = fresh_folder("wet");
  run(dry.string());
  std::string text = tiny_campaign(wet.string());
  text.replace(text.find("[impacts]"), 9, "[bed]\nCo = [0, 20]\nOmega = 0.01\n[impacts]");
  const campaign::CampaignSpec spec = campaign::parse_campaign(text, "wet.toml");
  EXPECT_TRUE(campaign::run_campaign(spec, {}).complete);
  const auto wet_records = results::read_results(wet.string());
  const auto dry_records = results::read_results(dry.string());
  ASSERT_EQ(wet_records.size(), 24u);
  for (std::size_t i = 0; i < 12; ++i) {
    EXPECT_EQ(wet_records[i].co, 0.0);
    EXPECT_EQ(wet_records[i].outcome.ejecta.size(), dry_records[i].outcome.ejecta.size()) << "impact " << i;
    EXPECT_EQ(wet_records[i].outcome.e, dry_records[i].outcome.e) << "impact " << i;
    EXPECT_EQ(wet_records[i + 12].co, 20.0);
    EXPECT_EQ(wet_records[i].bed, 0u);
    EXPECT_EQ(wet_records[i + 12].bed, 1u);
    EXPECT_EQ(wet_records[i + 12].seed, dry_records[i].seed) << "every bed takes the same impacts";
    EXPECT_EQ(wet_records[i + 12].x, dry_records[i].x);
  }
  EXPECT_TRUE(campaign::obtain_packing(spec, 0, {}).bridges.empty());
  const protocol::Packing bridged = campaign::obtain_packing(spec, 1, {});
  EXPECT_GT(bridged.bridges.size(), bridged.grains.size());  // about two bridges per grain (Z ~ 4)
  EXPECT_EQ(bridged.cohesion.co, 20.0);
}

TEST(CampaignRun, InterruptedAndResumedGivesTheSameFiles) {
  const fs::path whole = fresh_folder("whole"), parts = fresh_folder("parts");
  run(whole.string());
  campaign::RunOptions first;
  first.max_new = 5;  // as if stopped after five impacts
  const auto s1 = run(parts.string(), first);
  EXPECT_FALSE(s1.complete);
  EXPECT_EQ(s1.done_now, 5);
  // As if killed mid-write: a torn impact row and ejecta rows of an impact whose row never came (one
  // not yet run: the order is shuffled).
  std::set<std::int64_t> done;
  for (const auto& r : results::read_results(parts.string())) done.insert(r.id);
  std::int64_t orphan = 0;
  while (done.count(orphan)) ++orphan;
  {
    std::ofstream(parts / "ejecta.csv", std::ios::app) << orphan << ",3,0.5,2.5,2.5,80,0.1\n";
    std::ofstream(parts / "impacts.csv", std::ios::app) << orphan << ",40,90,0,0,6.1,123,1,0.2";
  }
  campaign::RunOptions again;
  again.resume = true;
  const auto s2 = run(parts.string(), again);
  EXPECT_TRUE(s2.complete);
  EXPECT_EQ(s2.done_before, 5);
  EXPECT_EQ(s2.done_now, 7);
  EXPECT_EQ(slurp(parts / "impacts.csv"), slurp(whole / "impacts.csv"));
  EXPECT_EQ(slurp(parts / "ejecta.csv"), slurp(whole / "ejecta.csv"));
}

TEST(CampaignRun, TakesImpactsInAShuffledOrder) {
  // The time left (progress.hpp) rests on the impacts done being a fair sample of those left; in plan
  // order the first would all be the cheap Fr = 20 ones.
  const fs::path folder = fresh_folder("shuffled");
  campaign::RunOptions first;
  first.max_new = 4;
  first.threads = 1;
  run(folder.string(), first);
  std::set<std::int64_t> ids;
  for (const auto& r : results::read_results(folder.string())) ids.insert(r.id);
  ASSERT_EQ(ids.size(), 4u);
  EXPECT_NE(ids, (std::set<std::int64_t>{0, 1, 2, 3}));
}

TEST(CampaignRun, ReportsTheCostOfItsImpactsByFr) {
  const fs::path folder = fresh_folder("costs");
  campaign::RunOptions one;
  one.threads = 1;
  const campaign::RunSummary s = run(folder.string(), one);
  ASSERT_EQ(s.cost_by_fr.size(), 2u);  // Fr = 20 and 40, ascending, six impacts each
  EXPECT_EQ(s.cost_by_fr[0].fr, 20.0);
  EXPECT_EQ(s.cost_by_fr[1].fr, 40.0);
  EXPECT_EQ(s.cost_by_fr[0].impacts + s.cost_by_fr[1].impacts, 12);
  EXPECT_EQ(s.cost_by_fr[0].impacts, 6);
  // Seconds of the one worker's CPU, spent within the run's wall time (which adds the packing's pour).
  EXPECT_GT(s.cost_by_fr[0].cpu_seconds, 0.0);
  EXPECT_GT(s.cost_by_fr[1].cpu_seconds, 0.0);
  EXPECT_LE(s.cost_by_fr[0].cpu_seconds + s.cost_by_fr[1].cpu_seconds, s.wall_seconds);
  // A resumed run that finds everything done ran nothing and costs nothing.
  campaign::RunOptions again;
  again.resume = true;
  EXPECT_TRUE(run(folder.string(), again).cost_by_fr.empty());
}

TEST(CampaignRun, RecordsItsActiveRegionInRunToml) {
  const fs::path folder = fresh_folder("active-region");
  std::string text = tiny_campaign(folder.string());
  text.replace(text.find("max_time = 10.0"), 15, "max_time = 10.0\nactive_depth = 3.5\nactive_boundary = \"absorbing\"");
  const campaign::CampaignSpec spec = campaign::parse_campaign(text, "tiny.toml");
  EXPECT_EQ(spec.measure.active_depth, 3.5);
  EXPECT_TRUE(spec.measure.absorbing_boundary);
  campaign::RunOptions one;
  one.max_new = 1;
  campaign::run_campaign(spec, one);
  const results::RunManifest manifest = results::read_manifest(folder.string());
  EXPECT_EQ(manifest.active_depth, 3.5);
  EXPECT_TRUE(manifest.absorbing_boundary);
}

TEST(ClusterLaunch, TellsARankOfAnMpiJobFromItsLaunchersVariables) {
  // What Open MPI's mpirun and MPICH's or Slurm's PMI put in each rank's environment; none of them: one
  // process (a build without MPI then runs alone, and refuses to run as one of several ranks).
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"}) unsetenv(name);
  EXPECT_FALSE(cluster::mpi_launch().by_mpi);
  setenv("OMPI_COMM_WORLD_SIZE", "4", 1);
  EXPECT_TRUE(cluster::mpi_launch().by_mpi);
  EXPECT_EQ(cluster::mpi_launch().ranks, 4);
  unsetenv("OMPI_COMM_WORLD_SIZE");
  setenv("PMI_SIZE", "1", 1);
  EXPECT_EQ(cluster::mpi_launch().ranks, 1);
  unsetenv("PMI_SIZE");
  setenv("PMIX_RANK", "0", 1);  // PMIx says the rank, not the size
  EXPECT_TRUE(cluster::mpi_launch().by_mpi);
  EXPECT_FALSE(cluster::mpi_launch().ranks.has_value());
  unsetenv("PMIX_RANK");
}

TEST(CampaignProgress, TimeLeftWeighsEachImpactByItsBedsCost) {
  // Two impacts on a bed stepped at dt = 1e-4 and two on a stiff bed at 5e-5, 1,000 grains each: an
  // impact on the stiff bed takes twice the steps.
  const double soft = campaign::expected_impact_cost(1000, 1e-4, 20.0),
               stiff = campaign::expected_impact_cost(1000, 5e-5, 20.0);
  EXPECT_DOUBLE_EQ(stiff, 2.0 * soft);
  // The duration's line over the committed impacts: 1.21 + 0.0162 Fr time units, 1.37 at Fr = 10 and
  // 3.15 at Fr = 120 (their means there: 1.35 and 3.21).
  EXPECT_NEAR(campaign::expected_impact_cost(1000, 1e-4, 120.0) / campaign::expected_impact_cost(1000, 1e-4, 10.0),
              3.21 / 1.35, 0.1);
  campaign::Progress progress({soft, soft, stiff, stiff});
  EXPECT_TRUE(std::isinf(progress.seconds_left(1.0)));
  progress.finished(soft);  // one soft impact in 10 s; what is left costs 1 + 2 + 2 of it
  EXPECT_DOUBLE_EQ(progress.seconds_left(10.0), 50.0);
  progress.finished(stiff);  // 3 of 6 done in 30 s
  EXPECT_DOUBLE_EQ(progress.seconds_left(30.0), 30.0);
}

TEST(CampaignRun, OneAndTwoThreadsGiveTheSameFiles) {
  const fs::path one = fresh_folder("one"), two = fresh_folder("two");
  campaign::RunOptions o1, o2;
  o1.threads = 1;
  o2.threads = 2;
  run(one.string(), o1);
  run(two.string(), o2);
  EXPECT_EQ(slurp(one / "impacts.csv"), slurp(two / "impacts.csv"));
  EXPECT_EQ(slurp(one / "ejecta.csv"), slurp(two / "ejecta.csv"));
}

TEST(CampaignRun, PartsRunSeparatelyMergeIntoTheWholeCampaign) {
  const fs::path whole = fresh_folder("whole-for-parts"), split = fresh_folder("split");
  run(whole.string());
  const campaign::CampaignSpec spec = campaign::parse_campaign(tiny_campaign(split.string()), "tiny.toml");
  for (int k = 0; k < 3; ++k) {
    campaign::RunOptions part;
    part.part = k;
    part.parts = 3;
    EXPECT_TRUE(campaign::run_campaign(spec, part).complete);
    EXPECT_EQ(results::read_results(campaign::part_folder(spec, k, 3)).size(), 4u);  // 12 impacts in 3 parts
  }
  EXPECT_EQ(campaign::merge_parts(spec, 3), 12u);
  EXPECT_EQ(slurp(split / "impacts.csv"), slurp(whole / "impacts.csv"));
  EXPECT_EQ(slurp(split / "ejecta.csv"), slurp(whole / "ejecta.csv"));
  EXPECT_THROW(campaign::merge_parts(spec, 4), campaign::CampaignError);  // no such parts were run
}

TEST(CampaignRun, RefusesResultsOfAnotherCampaign) {
  const fs::path folder = fresh_folder("other");
  run(folder.string());
  std::string edited = tiny_campaign(folder.string());
  edited.replace(edited.find("repeats = 3"), 11, "repeats = 4");
  campaign::RunOptions resume;
  resume.resume = true;
  try {
    campaign::run_campaign(campaign::parse_campaign(edited, "tiny.toml"), resume);
    FAIL();
  } catch (const campaign::CampaignError& e) {
    EXPECT_NE(std::string(e.what()).find("belong to another campaign"), std::string::npos) << e.what();
  }
}

TEST(CampaignRun, ASecondRunOnAFolderInUseIsRefused) {
  const fs::path folder = fresh_folder("in-use");
  fs::create_directories(folder);
  // Another run holds the folder's lock (flock locks belong to an open file, so a second open in
  // this process conflicts as another process's would).
  const int held = ::open((folder / ".lock").c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  ASSERT_GE(held, 0);
  ASSERT_EQ(::flock(held, LOCK_EX | LOCK_NB), 0);
  try {
    run(folder.string());
    ADD_FAILURE() << "a run on a folder in use went ahead";
  } catch (const campaign::CampaignError& e) {
    EXPECT_EQ(std::string(e.what()), folder.string() + " is in use by another run of this campaign; wait for it to end, "
                                                       "or use another output folder");
  }
  EXPECT_TRUE(results::read_results(folder.string()).empty());
  ::close(held);  // the other run ends: this one may go
  EXPECT_TRUE(run(folder.string()).complete);
}

TEST(CampaignRun, AFailedWriteStopsTheRunAndResumeCompletesItToTheSameBytes) {
  const fs::path reference = fresh_folder("write-reference"), folder = fresh_folder("write-failure");
  ASSERT_TRUE(run(reference.string()).complete);  // also caches the bed, before any limit
  // A full disk, as a file size limit: every write past 1,500 bytes fails (EFBIG, SIGXFSZ ignored).
  rlimit before{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &before), 0);
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = before;
  small.rlim_cur = 1500;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  std::string message;
  try {
    run(folder.string(), campaign::RunOptions{});
  } catch (const common::WriteError& e) {
    message = e.what();
  }
  ::setrlimit(RLIMIT_FSIZE, &before);
  std::signal(SIGXFSZ, old_handler);
  EXPECT_NE(message.find("cannot write"), std::string::npos) << message;
  EXPECT_NE(message.find("run again with --resume"), std::string::npos) << message;
  EXPECT_LT(results::read_results(folder.string()).size(), 12u);
  campaign::RunOptions resume;
  resume.resume = true;
  EXPECT_TRUE(run(folder.string(), resume).complete);
  EXPECT_EQ(slurp(folder / "impacts.csv"), slurp(reference / "impacts.csv"));
  EXPECT_EQ(slurp(folder / "ejecta.csv"), slurp(reference / "ejecta.csv"));
}

}  // namespace
