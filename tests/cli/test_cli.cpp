// The splash CLI as a user runs it: outputs in each format, sweeps, SI inputs, and one line on stderr
// with exit status 2 for every kind of bad input.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <ostream>
#include <regex>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace {

struct CliRun {
  int status = -1;
  std::string out;
  std::string err;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Runs the CLI with `args` through the shell, after `shell_prefix` (a ulimit, a timeout), its stdout
/// into `stdout_path` when one is given (then `out` is empty).
CliRun splash(const std::string& args, const std::string& shell_prefix = "", const std::string& stdout_path = "") {
  const std::string base = testing::TempDir() + "splash_cli_" + std::to_string(getpid());
  const std::string out_path = stdout_path.empty() ? base + ".out" : stdout_path;
  const std::string cmd = shell_prefix + std::string(SPLASH_CLI) + " " + args + " >" + out_path + " 2>" + base + ".err";
  const int raw = std::system(cmd.c_str());
  CliRun r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = slurp(base + ".out");
  r.err = slurp(base + ".err");
  std::remove((base + ".out").c_str());
  std::remove((base + ".err").c_str());
  return r;
}

int count_lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

const std::string version_pattern =
    "splash [0-9]+\\.[0-9]+\\.[0-9]+ \\(commit ([0-9a-f]{7,40}|[^ ]*-g[0-9a-f]+|unknown)(-dirty)?\\)";

/// `csv` without its first line, which must be the provenance comment naming `model` (none: "").
std::string csv_body(const std::string& csv, const std::string& model) {
  const std::string first = csv.substr(0, csv.find('\n'));
  const std::string model_part = model.empty() ? "" : ", model " + model;
  EXPECT_TRUE(std::regex_match(first, std::regex("# " + version_pattern + model_part))) << first;
  return csv.substr(csv.find('\n') + 1);
}

TEST(CliEval, Fig10CheckValueAsCsv) {
  // Every digit: the same operations evaluated independently in Python give these doubles.
  const CliRun r = splash("eval --fr 60 --theta 10 --co 10 --omega 0.05 --format csv");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(csv_body(r.out, "ralaiarisoa2022"),
            "Fr,theta_deg,Co,Omega,e,e_z,N_ej,Fr_c,N0,Fr_star,regime\n"
            "60,10,10,0.05,0.7449733120798101,1.5776311449430902,6.836700086241033,19.362636609178416,"
            "0.1682368026805888,37.185018473088554,cohesive\n");
}

TEST(CliEval, UncertaintyAddsTheTwoBands) {
  // The columns are Model::uncertainty_bands' (its tests check them against the covariance); the bed
  // band holds the mean band and the packings' spread, so it is the wider.
  const CliRun r = splash("eval --model dem2d-moist --fr 20,80 --theta 10 --co 10 --omega 0.01 --uncertainty --format csv");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string body = csv_body(r.out, "dem2d-moist");
  EXPECT_EQ(body.substr(0, body.find('\n')),
            "Fr,theta_deg,Co,Omega,e,e_z,N_ej,Fr_c,N0,Fr_star,regime,N_ej_mean_sd,N_ej_bed_sd,e_mean_sd,e_bed_sd,e_z_mean_sd,"
            "e_z_bed_sd");
  EXPECT_EQ(count_lines(body), 3);
  const CliRun none = splash("eval --fr 20 --theta 10 --uncertainty");
  EXPECT_EQ(none.status, 2);
  EXPECT_NE(none.err.find("--uncertainty: model 'ralaiarisoa2022' states no uncertainty bands"), std::string::npos) << none.err;
}

TEST(CliEval, SweepsTabulateEveryCombination) {
  const CliRun r = splash("eval --fr 10:120:10 --theta 10,40 --co 0,100 --omega 0.01 --format csv");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(count_lines(csv_body(r.out, "ralaiarisoa2022")), 1 + 12 * 2 * 2);
  EXPECT_NE(r.out.find("\n120,40,100,0.01,"), std::string::npos);
}

TEST(CliEval, TableIsAlignedAndReadable) {
  const CliRun r = splash("eval --fr 52 --theta 10");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("N_ej"), std::string::npos);
  EXPECT_NE(r.out.find("10.8584"), std::string::npos) << r.out;  // 0.27145900 * 40
  EXPECT_NE(r.out.find("cohesionless"), std::string::npos);
}

TEST(CliEval, JsonIsMachineReadable) {
  // An object: what wrote it (program, version, commit, model) beside the rows.
  const CliRun r = splash("eval --fr 52 --theta 10 --format json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(std::regex_search(r.out, std::regex("^\\{\"program\": \"splash\", \"version\": \"[0-9]+\\.[0-9]+\\.[0-9]+\", "
                                                  "\"commit\": \"[^\"]+\", \"model\": \"ralaiarisoa2022\", \"rows\": \\[\n "
                                                  "\\{\"Fr\": 52, \"theta_deg\": 10, ")))
      << r.out;
  EXPECT_NE(r.out.find("\"N_ej\": 10.858360248647646"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"regime\": \"cohesionless\"}\n]}\n"), std::string::npos) << r.out;
}

TEST(CliEval, SIInputsGiveTheSameAsDimensionless) {
  // 2 m/s on 250 um quartz with water: Fr = 40.39239954205104, Co = 265.97277223031847.
  const CliRun si = splash("eval --speed 2 --diameter 250e-6 --surface-tension 0.072 --theta 12 --omega 0.02 --format csv");
  const CliRun dimless = splash("eval --fr 40.39239954205104 --co 265.97277223031847 --theta 12 --omega 0.02 --format csv");
  ASSERT_EQ(si.status, 0) << si.err;
  ASSERT_EQ(dimless.status, 0) << dimless.err;
  EXPECT_EQ(si.out, dimless.out);
}

TEST(CliEval, OtherModelByNameAndByPath) {
  const CliRun by_name = splash("eval --model beladjine2007 --fr 60 --theta 40 --format csv");
  const CliRun by_path = splash(std::string("eval --model ") + SPLASH_MODELS_DIR + "/beladjine2007.toml --fr 60 --theta 40 --format csv");
  ASSERT_EQ(by_name.status, 0) << by_name.err;
  EXPECT_EQ(by_name.out, by_path.out);
  EXPECT_NE(by_name.out.find(",5.338841120426014,40,"), std::string::npos) << by_name.out;
}

TEST(CliEval, OutOfCalibratedRangeWarnsOrFailsByPolicy) {
  const CliRun warn = splash("eval --fr 150 --theta 10 --format csv");
  EXPECT_EQ(warn.status, 0);
  EXPECT_NE(warn.err.find("warning: Fr = 150 is outside the calibrated range [0, 120]"), std::string::npos) << warn.err;
  const CliRun strict = splash("eval --fr 150 --theta 10 --range-policy error");
  EXPECT_EQ(strict.status, 2);
  EXPECT_EQ(count_lines(strict.err), 1) << strict.err;
  const CliRun quiet = splash("eval --fr 150 --theta 10 --range-policy extrapolate");
  EXPECT_EQ(quiet.status, 0);
  EXPECT_EQ(quiet.err, "");
}

struct BadInput {
  const char* args;
  const char* message;  // expected in the one line on stderr
};

void PrintTo(const BadInput& b, std::ostream* os) { *os << "'" << b.args << "'"; }

class CliBadInput : public testing::TestWithParam<BadInput> {};

/// Exit 2, nothing on stdout, and one line on stderr that holds the expected message.
void expect_refused(const CliRun& r, const BadInput& input) {
  EXPECT_EQ(r.status, 2) << input.args << ": " << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_EQ(r.err.rfind("splash: error: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find(input.message), std::string::npos) << r.err;
}

TEST_P(CliBadInput, OneLineOnStderrAndExitTwo) { expect_refused(splash(GetParam().args), GetParam()); }

INSTANTIATE_TEST_SUITE_P(
    EveryKind, CliBadInput,
    testing::Values(BadInput{"eval --fr -5 --theta 10", "Fr = -5 is invalid"},
                    BadInput{"eval --fr 20 --theta 95", "--theta 95: the impact angle is in degrees"},
                    BadInput{"eval --fr 20 --theta 10 --omega 5", "Omega = 5 is invalid"},
                    BadInput{"eval --fr 20 --theta 10 --co -1", "Co = -1 is invalid"},
                    BadInput{"eval --fr abc --theta 10", "--fr 'abc': 'abc' is not a number"},
                    BadInput{"eval --fr 10:5:1 --theta 10", "STOP must be >= START"},
                    BadInput{"eval --fr 10:20 --theta 10", "a sweep is START:STOP:STEP"},
                    BadInput{"eval --fr 10:20:0 --theta 10", "the step must be > 0"},
                    BadInput{"eval --fr 20 --theta 10 --co ''", "--co: an empty value"},
                    BadInput{"eval --fr 20 --theta 10 --omega ''", "--omega: an empty value"},
                    BadInput{"eval --theta 10", "the impact needs --fr"},
                    BadInput{"eval --fr 10 --speed 2 --theta 10", "either --fr or --speed"},
                    BadInput{"eval --speed 2 --theta 10", "--speed needs --diameter"},
                    BadInput{"eval --fr 10", "--theta is required"},
                    BadInput{"eval --fr 10 --theta 10 --format xml", "expected table, csv or json"},
                    BadInput{"eval --fr 10 --theta 10 --model nosuch", "model 'nosuch' is not built in"},
                    BadInput{"eval --fr 10 --theta 10 --model /nonexistent.toml", "cannot open the model file"},
                    BadInput{"eval --fr 10 --theta 10 --range-policy maybe", "expected error, warn or extrapolate"},
                    BadInput{"eval --fr 10 --theta 10 --bogus", "bogus"},
                    BadInput{"frobnicate", "unknown command 'frobnicate' (commands: eval, models, sample, moments)"},
                    BadInput{"sample -n 0 --fr 20 --theta 10", "-n 0: the number of events must be >= 1"},
                    BadInput{"sample -n 1 --seed -1 --fr 20 --theta 10", "--seed: '-1' is not a whole number in [0, 2^64)"},
                    BadInput{"sample -n 1 --seed 18446744073709551616 --fr 20 --theta 10", "is not a whole number in [0, 2^64)"},
                    BadInput{"sample --fr 20 --theta 10 --model beladjine2007", "gives means only"},
                    BadInput{"sample --fr 20 --theta 10 --format json", "--format 'json': expected csv or jsonl"},
                    BadInput{"sample --fr 20 --theta 10 --format jsonl --ejecta e.csv", "every event carries its ejecta"},
                    BadInput{"moments --fr-distribution gamma:3 --theta 10", "unknown family 'gamma'"},
                    BadInput{"moments --fr-distribution lognormal:3 --theta 10", "takes 2 parameters"},
                    BadInput{"moments --fr-distribution lognormal:3,x:0.3 --theta 10", "'x' is not a number"},
                    BadInput{"moments --fr 20 --fr-distribution exponential:20 --theta 10", "not both"},
                    BadInput{"", "subcommand"}));

// Inputs that are accepted by type but would take without bound: each is refused before any work,
// within a 1 GB address space (a killed or timed-out run would give a status other than 2).
class CliResourceBound : public testing::TestWithParam<BadInput> {};

TEST_P(CliResourceBound, RefusedAtOnceUnderAGigabyte) {
  expect_refused(splash(GetParam().args, "ulimit -v 1000000; timeout 20 "), GetParam());
}

INSTANTIATE_TEST_SUITE_P(
    EveryEntry, CliResourceBound,
    testing::Values(BadInput{"sample --fr 1e12 --theta 12 -n 1", "Fr[0] = 1e+12 is invalid: the impact Froude number must be in [0, 1e4]"},
                    BadInput{"sample --fr 1e20 --theta 12 -n 1 --model dem2d-moist", "must be in [0, 1e4]"},
                    BadInput{"eval --fr 0:9999999:1 --theta 1:90:1", "the sweeps combine into 9e+08 rows, more than the 1000000"},
                    BadInput{"moments --fr 1:1000:1 --theta 1:90:1 --co 0:11:1", "combine into 1080000 rows"},
                    BadInput{"moments --fr 1e250 --theta 12", "Fr = 1e+250 is invalid"},
                    BadInput{"moments --fr-distribution lognormal:3.4:40 --theta 12", "of its impacts above Fr = 1e4"},
                    BadInput{"eval --fr 20 --theta 1e-5", "in [6e-5, 90]"}));

// Output that cannot be written (a full disk: /dev/full) is an error of its own, exit 1, for every
// subcommand and for --help, not a silent success.
class CliWriteError : public testing::TestWithParam<std::string> {};

TEST_P(CliWriteError, AFullDiskGivesExitOneAndSaysSo) {
  const CliRun r = splash(GetParam(), "", "/dev/full");
  EXPECT_EQ(r.status, 1) << GetParam() << ": " << r.err;
  EXPECT_EQ(r.err, "splash: error: cannot write stdout: No space left on device\n") << GetParam();
}

INSTANTIATE_TEST_SUITE_P(EverySubcommand, CliWriteError,
                         testing::Values("eval --fr 10 --theta 10", "eval --fr 10 --theta 10 --format json",
                                         "moments --fr 10 --theta 10", "models", "models --format json",
                                         "sample -n 5 --fr 20 --theta 10", "sample -n 5 --fr 20 --theta 10 --format jsonl",
                                         "--help", "sample --help", "--version"));

TEST(CliWriteError, AnEjectaFileThatCannotBeWrittenGivesExitOne) {
  const CliRun r = splash("sample -n 5 --fr 20 --theta 10 --ejecta /dev/full");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_EQ(r.err, "splash: error: cannot write '/dev/full': No space left on device\n");
}

/// The numbers of one CSV line (a field that is not a number reads as NaN).
std::vector<double> csv_numbers(const std::string& line) {
  std::vector<double> out;
  std::stringstream in(line);
  for (std::string field; std::getline(in, field, ',');) {
    char* end = nullptr;
    const double x = std::strtod(field.c_str(), &end);
    out.push_back(end != field.c_str() && *end == '\0' ? x : std::nan(""));
  }
  return out;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

TEST(CliSample, EventsAndTheirEjectaAreReproducibleAndEnergyBounded) {
  const std::string ejecta = testing::TempDir() + "splash_cli_ejecta_" + std::to_string(getpid()) + ".csv";
  const std::string args = "sample -n 300 --seed 5 --fr 40 --theta 12 --model dem2d-dry --ejecta " + ejecta;
  const CliRun r = splash(args);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::vector<std::string> events = lines_of(csv_body(r.out, "dem2d-dry"));
  const std::vector<std::string> grains = lines_of(csv_body(slurp(ejecta), "dem2d-dry"));
  ASSERT_EQ(events.size(), 301u);
  EXPECT_EQ(events[0], "event,Fr,theta_deg,Co,Omega,rebound,e,rebound_vx,rebound_vz,rebound_angle_deg,n_ej,energy_limited");
  EXPECT_EQ(grains[0], "event,vx,vz,speed,angle_deg");
  // Per event: its ejecta rows are as many as its n_ej, and e^2 Fr^2 + sum |v|^2 <= Fr^2.
  std::vector<double> energy(300, 0.0), count(300, 0.0);
  for (std::size_t i = 1; i < grains.size(); ++i) {
    const auto g = csv_numbers(grains[i]);
    const auto id = static_cast<std::size_t>(g[0]);
    count[id] += 1.0;
    energy[id] += g[3] * g[3];
  }
  for (std::size_t i = 1; i < events.size(); ++i) {
    const auto e = csv_numbers(events[i]);
    EXPECT_EQ(e[10], count[i - 1]) << events[i];
    EXPECT_LE(e[6] * e[6] * 1600.0 + energy[i - 1], 1600.0 * (1.0 + 1e-12)) << events[i];
  }
  // The same seed: the same events and the same ejecta (the second run rewrites the ejecta file).
  const std::string first_ejecta = slurp(ejecta);
  EXPECT_EQ(splash(args).out, r.out);
  EXPECT_EQ(slurp(ejecta), first_ejecta);
  EXPECT_NE(splash("sample -n 300 --seed 6 --fr 40 --theta 12 --model dem2d-dry").out, r.out);
  std::remove(ejecta.c_str());
}

TEST(CliSample, JsonLinesCarryTheSameEventsAsCsvWithTheirEjecta) {
  // One object per line, the same draws as the CSV (same seed), each event's ejecta velocities as
  // arrays as long as its n_ej and equal to the ejecta CSV's rows; no rebound: null, not 0.
  const std::string ejecta = testing::TempDir() + "splash_cli_jsonl_ejecta_" + std::to_string(getpid()) + ".csv";
  const std::string impact = "-n 40 --seed 9 --fr 25 --theta 30 --model dem2d-moist --co 100 --omega 0.01";
  const auto csv = lines_of(csv_body(splash("sample " + impact + " --ejecta " + ejecta).out, "dem2d-moist"));
  const auto grains = lines_of(csv_body(slurp(ejecta), "dem2d-moist"));
  const CliRun r = splash("sample " + impact + " --format jsonl");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto lines = lines_of(r.out);
  ASSERT_EQ(lines.size(), 40u);
  ASSERT_EQ(csv.size(), 41u);
  const std::regex event_pattern(
      "\\{\"event\": ([0-9]+), \"Fr\": 25, \"theta_deg\": 30, \"Co\": 100, \"Omega\": 0.01, \"rebound\": (true|false), "
      "\"e\": ([^,]+), \"rebound_vx\": ([^,]+), \"rebound_vz\": ([^,]+), \"rebound_angle_deg\": ([^,]+), \"n_ej\": ([0-9]+), "
      "\"energy_limited\": (true|false), \"ejecta_vx\": \\[([^\\]]*)\\], \"ejecta_vz\": \\[([^\\]]*)\\]\\}");
  std::size_t grain = 1, no_rebound = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    std::smatch m;
    ASSERT_TRUE(std::regex_match(lines[i], m, event_pattern)) << lines[i];
    const auto row = csv_numbers(csv[i + 1]);
    EXPECT_EQ(std::stod(m[1]), row[0]);
    EXPECT_EQ(m[2] == "true", row[5] == 1.0) << lines[i];
    if (m[2] == "true") {
      EXPECT_EQ(std::stod(m[3]), row[6]);
      EXPECT_EQ(std::stod(m[4]), row[7]);
    } else {
      ++no_rebound;
      EXPECT_EQ(m[3], "null");
      EXPECT_EQ(m[6], "null");
    }
    const std::size_t n = std::stoul(m[7]);
    EXPECT_EQ(static_cast<double>(n), row[10]);
    const auto vx = csv_numbers(std::regex_replace(std::string(m[9]), std::regex(", "), ","));
    ASSERT_EQ(n == 0 ? 0u : vx.size(), n) << lines[i];
    for (std::size_t k = 0; k < n; ++k, ++grain) EXPECT_EQ(vx[k], csv_numbers(grains[grain])[1]) << lines[i];
  }
  EXPECT_EQ(grain, grains.size());
  EXPECT_GT(no_rebound, 0u) << "Co = 100 at Fr = 25 traps some grains: the null branch must be exercised";
  std::remove(ejecta.c_str());
}

TEST(CliSample, MeanEjectaCountIsEq10sAndMomentsAgree) {
  // Over 20,000 events the mean n_ej lies within 5 standard errors of `splash eval`'s N_ej (Eq. 10),
  // and `splash moments` gives that N_ej to the digit.
  const double n_ej = csv_numbers(lines_of(csv_body(splash("eval --fr 40 --theta 30 --model dem2d-dry --format csv").out, "dem2d-dry"))[1])[6];
  const auto moments = lines_of(csv_body(splash("moments --fr 40 --theta 30 --model dem2d-dry --format csv").out, "dem2d-dry"));
  ASSERT_EQ(moments.size(), 2u);
  const auto m = csv_numbers(moments[1]);
  EXPECT_NEAR(m[11], n_ej, 1e-12 * n_ej);  // N_mean
  const auto events = lines_of(csv_body(splash("sample -n 20000 --seed 3 --fr 40 --theta 30 --model dem2d-dry").out, "dem2d-dry"));
  double sum = 0.0;
  for (std::size_t i = 1; i < events.size(); ++i) sum += csv_numbers(events[i])[10];
  const double mean = sum / 20000.0;
  EXPECT_LT(std::abs(mean - n_ej), 5.0 * std::sqrt(m[12] / 20000.0)) << "sample mean " << mean << ", Eq. 10 " << n_ej;
}

TEST(CliMoments, AveragesOverASpeedDistribution) {
  const CliRun r = splash("moments --fr-distribution lognormal:3.4:0.3 --theta 12,40 --model dem2d-dry --format csv");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = lines_of(csv_body(r.out, "dem2d-dry"));
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[1].rfind("lognormal:3.4:0.3,12,0,0,", 0), 0u) << rows[1];
  EXPECT_EQ(std::count(rows[0].begin(), rows[0].end(), ','), std::count(rows[1].begin(), rows[1].end(), ','));
}

TEST(CliMoments, TabulatesOverListsOfADistributionsParameters) {
  // A comma list per parameter gives a row for every combination, each labelled with its own
  // distribution, and each row equal to that distribution asked alone.
  const CliRun r = splash("moments --fr-distribution lognormal:3,3.4:0.2,0.3 --theta 12 --model dem2d-dry --format csv");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = lines_of(csv_body(r.out, "dem2d-dry"));
  ASSERT_EQ(rows.size(), 5u);
  const char* labels[] = {"lognormal:3:0.2", "lognormal:3:0.3", "lognormal:3.4:0.2", "lognormal:3.4:0.3"};
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(rows[i + 1].rfind(std::string(labels[i]) + ",12,0,0,", 0), 0u) << rows[i + 1];
    const auto alone = lines_of(csv_body(
        splash(std::string("moments --fr-distribution ") + labels[i] + " --theta 12 --model dem2d-dry --format csv").out,
        "dem2d-dry"));
    ASSERT_EQ(alone.size(), 2u);
    EXPECT_EQ(alone[1], rows[i + 1]);
  }
  EXPECT_NE(rows[1], rows[3]);  // the mean speed changes the moments
}

TEST(CliModels, ListsEveryBuiltinWithItsSource) {
  const CliRun r = splash("models --format csv");
  ASSERT_EQ(r.status, 0) << r.err;
  csv_body(r.out, "");  // the provenance line, without a model
  EXPECT_NE(r.out.find("beladjine2007,experiment,no,-,"), std::string::npos) << r.out;  // cohesion, distributions
  EXPECT_NE(r.out.find("ralaiarisoa2022,publication,yes,splash,"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("kok2009,publication,yes,kok-renno-2009,\"[0, 120]\",\"[1, 90]\","), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("10.1103/PhysRevE.105.054902"), std::string::npos);
  EXPECT_NE(r.out.find("10.1103/PhysRevE.75.061305"), std::string::npos);
}

TEST(CliModels, JsonIsTyped) {
  // Booleans, ranges as arrays of numbers, null for what a model does not state.
  const CliRun r = splash("models --format json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("{\"name\": \"dem2d-moist\", \"kind\": \"calibration\", \"cohesion\": true, \"distributions\": "
                       "\"splash\", \"Fr\": [10, 120], \"theta_deg\": [10, 60], \"Co\": [0, 1000], \"Omega\": [0, 0.1], "
                       "\"doi\": null,"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("\"name\": \"beladjine2007\", \"kind\": \"experiment\", \"cohesion\": false, \"distributions\": null,"),
            std::string::npos);
}

TEST(CliVersion, NamesTheProgramTheLibraryVersionAndTheCommit) {
  const CliRun r = splash("--version");
  EXPECT_EQ(r.status, 0) << r.err;
  // "splash 0.1.0 (commit 1a2b3c4d5e6f)", "-dirty" for a tree with changes, "unknown" outside git.
  EXPECT_TRUE(std::regex_match(r.out, std::regex(version_pattern + "\n"))) << r.out;
}

TEST(CliHelp, HelpEverywhereExitsZero) {
  for (const char* args : {"--help", "eval --help", "models --help", "sample --help", "moments --help"}) {
    const CliRun r = splash(args);
    EXPECT_EQ(r.status, 0) << args;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << args << ": " << r.out;
  }
  EXPECT_NE(splash("eval --help").out.find("START:STOP:STEP"), std::string::npos);
}

}  // namespace
