// Fits (calibration/fit): the Section III laws recovered from synthetic noisy impacts with known
// parameters, within their standard errors, and a fitted model file that the runtime library loads.
#include "fit/dry_fit.hpp"
#include "fit/impact_fits.hpp"
#include "fit/least_squares.hpp"
#include "fit/fitted_model.hpp"
#include "results/tables.hpp"
#include "synthetic_run.hpp"

#include <splash/model.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <random>

namespace {

using std::numbers::pi;

struct Truth {
  double A = 0.87, B = 0.72, A_z = 0.30, B_z = 0.15, fr_c = 12.0, alpha = 0.61;
};

/// Impacts at the paper's angles and Froude numbers, 50 a point: Gaussian rebound noise (sd 0.08 on
/// e, 0.1 on e_z), Poisson ejecta counts about Eq. 10 with N0 from Eq. 11.
std::vector<results::ImpactRecord> synthetic(const Truth& t, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<results::ImpactRecord> out;
  std::int64_t id = 0;
  for (double theta : {10.0, 20.0, 40.0, 60.0, 90.0}) {
    const double s = std::sin(theta * pi / 180.0);
    const double e = t.A - t.B * s;
    for (double fr : {5.0, 10.0, 15.0, 20.0, 30.0, 40.0, 60.0, 80.0}) {
      const double mean = t.alpha * (1.0 - e * e) * std::max(0.0, fr - t.fr_c);
      std::poisson_distribution<int> count(mean > 0.0 ? mean : 1e-12);
      for (int r = 0; r < 50; ++r) {
        results::ImpactRecord rec;
        rec.id = id++;
        rec.fr = fr;
        rec.theta_deg = theta;
        rec.outcome.rebound = true;
        rec.outcome.e = e + 0.08 * noise(rng);
        rec.outcome.e_z = t.A_z / s - t.B_z + 0.1 * noise(rng);
        rec.outcome.ejecta.resize(static_cast<std::size_t>(mean > 0.0 ? count(rng) : 0));
        out.push_back(rec);
      }
    }
  }
  return out;
}

TEST(Fit, LeastSquaresRecoversALineExactly) {
  const std::vector<double> x{0, 1, 2, 3, 4}, y{1, 3, 5, 7, 9};
  const fit::Result r = fit::least_squares({{"a", 0.0}, {"b", 0.0}}, x.size(), [&](const Eigen::VectorXd& p, Eigen::VectorXd& res) {
    for (std::size_t i = 0; i < x.size(); ++i) res[static_cast<Eigen::Index>(i)] = y[i] - (p[0] + p[1] * x[i]);
  });
  EXPECT_NEAR(r.at("a"), 1.0, 1e-9);
  EXPECT_NEAR(r.at("b"), 2.0, 1e-9);
  EXPECT_THROW(fit::least_squares({{"a", 0.0}, {"b", 0.0}}, 2, [](const Eigen::VectorXd&, Eigen::VectorXd&) {}), fit::FitError);
}

TEST(Fit, Section3LawsRecoveredWithinTwoStandardErrors) {
  // Over 10 independent data sets, a correct estimator with correct errors lands within 2 standard
  // errors 95 % of the time: require 90 % of the 60 (parameter, data set) pairs, and all within 4.
  const Truth t;
  int within2 = 0, total = 0;
  double worst = 0.0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const fit::DryFit f = fit::fit_dry(synthetic(t, seed), 0);
    const std::pair<const fit::Estimate*, double> checks[] = {
        {&f.A, t.A}, {&f.B, t.B}, {&f.A_z, t.A_z}, {&f.B_z, t.B_z}, {&f.fr_c, t.fr_c}, {&f.alpha, t.alpha}};
    for (const auto& [est, truth] : checks) {
      const double z = std::fabs(est->value - truth) / est->se_fit;
      within2 += z <= 2.0;
      worst = std::max(worst, z);
      if (z > 2.0) std::printf("seed %llu: %.3f vs %.3f, z = %.2f\n", static_cast<unsigned long long>(seed), est->value, truth, z);
      ++total;
    }
  }
  EXPECT_GE(within2, 54) << within2 << " of " << total << " within 2 standard errors";
  EXPECT_LT(worst, 4.0);
}

/// The hinge's sum of squares at a threshold, its slopes in closed form: an independent brute force.
double hinge_sum_of_squares(const std::vector<results::ImpactRecord>& data, double fr_c) {
  std::map<double, std::pair<double, double>> sums;  // theta -> (sum n h, sum h^2)
  for (const auto& r : data) {
    const double h = std::max(0.0, r.fr - fr_c);
    sums[r.theta_deg].first += static_cast<double>(r.outcome.ejecta.size()) * h;
    sums[r.theta_deg].second += h * h;
  }
  double ss = 0.0;
  for (const auto& r : data) {
    const auto& [nh, hh] = sums[r.theta_deg];
    const double res = static_cast<double>(r.outcome.ejecta.size()) - (hh > 0 ? nh / hh : 0.0) * std::max(0.0, r.fr - fr_c);
    ss += res * res;
  }
  return ss;
}

TEST(Fit, HingeThresholdIsTheGlobalMinimum) {
  // The hinge has a local minimum between each pair of Froude numbers; a fit started at one threshold
  // can stop in the wrong one (it did: 15.2 instead of 13.5 on paper-sec3-surface). Against a scan of
  // every threshold from 0 to 80 in steps of 0.01, on that campaign's committed results and on synthetic
  // data with a dry and a cohesive-like threshold:
  std::vector<std::vector<results::ImpactRecord>> sets{results::read_results(SPLASH_SOURCE_DIR "/results/paper-sec3-surface")};
  ASSERT_EQ(sets.front().size(), 2000u);
  for (double truth : {12.0, 45.0}) {
    Truth t;
    t.fr_c = truth;
    sets.push_back(synthetic(t, 3));
  }
  for (std::size_t set = 0; set < sets.size(); ++set) {
    const auto& data = sets[set];
    const fit::Hinge h = fit::fit_hinge(fit::all_of(data));
    double best = 0.0, best_ss = HUGE_VAL;
    for (int i = 0; i < 8000; ++i) {
      const double ss = hinge_sum_of_squares(data, 0.01 * i);
      if (ss < best_ss) {
        best_ss = ss;
        best = 0.01 * i;
      }
    }
    EXPECT_NEAR(h.result.value[0], best, 0.02) << "data set " << set << " (0: paper-sec3-surface)";
    EXPECT_LE(h.result.chi2, best_ss * (1.0 + 1e-9)) << "data set " << set;
  }
}

TEST(Fit, BootstrapErrorsAgreeWithTheFitsErrors) {
  const fit::DryFit f = fit::fit_dry(synthetic(Truth{}, 42), 100, 7);
  EXPECT_EQ(f.bootstrap_samples, 100);
  for (const fit::Estimate* e : {&f.A, &f.B, &f.fr_c, &f.alpha}) {
    EXPECT_GT(e->se_bootstrap, 0.5 * e->se_fit);
    EXPECT_LT(e->se_bootstrap, 2.0 * e->se_fit);
  }
  ASSERT_EQ(f.slopes.size(), 5u);
  EXPECT_EQ(f.slopes.front().theta_deg, 10.0);
}

TEST(Fit, PackingSpreadIsTheStandardErrorOfThePackingsMean) {
  // Three packings' alpha 1, 2, 4: sample sd sqrt(7/3), over sqrt(3): sqrt(7)/3.
  std::vector<fit::DryFit> packings(3);
  for (std::size_t i = 0; i < 3; ++i) packings[i].alpha.value = double(1 << i);
  fit::DryFit ensemble;
  EXPECT_TRUE(fit::add_packing_spread(ensemble, packings, {&fit::DryFit::alpha}));
  EXPECT_NEAR(ensemble.alpha.se_packings, std::sqrt(7.0) / 3.0, 1e-15);
  EXPECT_EQ(ensemble.A.se_packings, 0.0);  // not listed
  EXPECT_EQ(ensemble.alpha.uncertainty(), ensemble.alpha.se_packings);
  packings.pop_back();  // two packings give no spread worth the name
  fit::DryFit two;
  EXPECT_FALSE(fit::add_packing_spread(two, packings, {&fit::DryFit::alpha}));
  EXPECT_EQ(two.alpha.se_packings, 0.0);
}

TEST(Fit, PackingSpreadFindsPackingsThatDiffer) {
  // Four packings whose true A differs (sd 0.0258): the spread of their fits recovers it within the
  // scatter of a four-point standard deviation (a factor of two), while each fit's own se is 3x smaller.
  std::vector<fit::DryFit> packings;
  std::vector<results::ImpactRecord> pooled;
  for (int k = 0; k < 4; ++k) {
    Truth t;
    t.A = 0.85 + 0.02 * k;
    auto r = synthetic(t, 100 + k);
    packings.push_back(fit::fit_dry(r, 0));
    pooled.insert(pooled.end(), r.begin(), r.end());
  }
  fit::DryFit ensemble = fit::fit_dry(pooled, 0);
  ASSERT_TRUE(fit::add_packing_spread(ensemble, packings, {&fit::DryFit::A}));
  const double truth = 0.02 * std::sqrt(5.0 / 3.0) / 2.0;  // sd of 0.85..0.91 over sqrt(4)
  EXPECT_GT(ensemble.A.se_packings, 0.5 * truth);
  EXPECT_LT(ensemble.A.se_packings, 2.0 * truth);
  EXPECT_GT(ensemble.A.se_packings, 3.0 * ensemble.A.se_fit);
  EXPECT_NEAR(ensemble.A.value, 0.88, 3.0 * ensemble.A.se_packings);
}

TEST(Fit, FittedModelFileLoadsWithItsProvenance) {
  const auto impacts = synthetic(Truth{}, 3);
  const fit::DryFit f = fit::fit_dry(impacts, 20);
  const fit::FittedRun run = fit::fitted_run("results/synthetic", synthetic_run({1}), impacts);
  const std::string text = splash::detail::write_model_toml(fit::dry_model("dem2d-test", f, nullptr, run, "2026-12-13"));
  const splash::Model m = splash::Model::from_toml(text, "dem2d-test.toml");
  EXPECT_EQ(m.name(), "dem2d-test");
  EXPECT_EQ(m.source().kind, "calibration");
  EXPECT_NEAR(m.ejecta_law().alpha, f.alpha.value, 1e-5 * f.alpha.value);
  EXPECT_NEAR(m.rebound_law().A, f.A.value, 1e-5);
  EXPECT_EQ(m.range().fr.hi, 80.0);
  EXPECT_NEAR(*m.uncertainty("ejecta.Fr_c0"), f.fr_c.uncertainty(), 1e-5 * f.fr_c.uncertainty());
  bool has_hash = false, has_kn = false;
  for (const auto& [k, v] : m.source().details) {
    has_hash = has_hash || k == "campaign_fnv1a64";
    has_kn = has_kn || k == "dem.k_n";
  }
  EXPECT_TRUE(has_hash);
  EXPECT_TRUE(has_kn);
  EXPECT_NE(text.find("calibration/campaigns/synthetic.toml"), std::string::npos);  // the file that ran
  EXPECT_NE(text.find("0123456789abcdef"), std::string::npos);
  // The folder fitted and the bootstrap: the command that refits the file.
  EXPECT_NE(text.find("splash-calibrate fit results/synthetic --bootstrap 20 -o models/dem2d-test.toml"), std::string::npos);
  // An ensemble of pours names every packing, not only the first.
  const fit::FittedRun ensemble = fit::fitted_run("results/synthetic", synthetic_run({3, 1, 2}), impacts);
  const splash::Model e = splash::Model::from_toml(
      splash::detail::write_model_toml(fit::dry_model("dem2d-test", f, nullptr, ensemble, "2026-12-13")), "e.toml");
  std::string seeds;
  for (const auto& [k, v] : e.source().details) {
    if (k == "dem.packing_seeds") seeds = v;
    EXPECT_NE(k, "dem.packing_seed");
  }
  EXPECT_EQ(seeds, "[ 1, 2, 3 ]");
}

}  // namespace
