// The Section IV fit (calibration/fit/cohesive_fit): per-bed lines, the series' broken power laws and
// the combined law of Eqs. 22-24, recovered from synthetic impacts drawn from known laws; and the
// combined law's fit to this project's committed DEM results, which must not depend on the bootstrap.
#include "fit/cohesive_fit.hpp"
#include "results/tables.hpp"

#include <splash/laws.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace {

using std::numbers::pi;

struct Truth {
  splash::ReboundLaw rebound{0.87, 0.72, 0.30, 0.15};
  splash::EjectaLaw ejecta{12.0, 0.61};
  splash::CohesionLaw cohesion{5.0, 0.01, 0.40, 0.45, 0.125, 0.11};
};

/// The paper's design: Co from 0.1 to 1000 at Omega = 1 % and Omega from 0.01 % to 10 % at Co = 100,
/// at 10 deg and Fr = 20 to 120, 30 impacts a point; Poisson counts about Eqs. 22-24, Gaussian rebounds.
std::vector<results::ImpactRecord> synthetic(const Truth& t, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<std::pair<double, double>> beds;
  for (double co : {0.1, 1.0, 3.0, 5.0, 10.0, 30.0, 100.0, 300.0, 1000.0}) beds.push_back({co, 0.01});
  for (double omega : {1e-4, 1e-3, 3e-2, 5e-2, 0.1}) beds.push_back({100.0, omega});
  std::vector<results::ImpactRecord> out;
  std::int64_t id = 0;
  for (const auto& [co, omega] : beds) {
    const auto f = splash::cohesion_factors(t.cohesion, co, omega);
    for (double theta : {10.0, 40.0}) {
      const double e = t.rebound.A - t.rebound.B * std::sin(theta * pi / 180.0);
      for (double fr : {20.0, 40.0, 60.0, 80.0, 100.0, 120.0}) {
        const double mean = splash::ejecta_mean_linear(t.ejecta.alpha * (1 - e * e) * f.n0_factor, fr, t.ejecta.fr_c0 * f.fr_c_factor);
        std::poisson_distribution<int> count(mean > 0.0 ? mean : 1e-12);
        for (int r = 0; r < 30; ++r) {
          results::ImpactRecord rec;
          rec.id = id++;
          rec.fr = fr;
          rec.theta_deg = theta;
          rec.co = co;
          rec.omega = omega;
          rec.outcome.rebound = true;
          rec.outcome.e = e + 0.08 * noise(rng);
          rec.outcome.e_z = t.rebound.A_z / std::sin(theta * pi / 180.0) - t.rebound.B_z + 0.1 * noise(rng);
          rec.outcome.ejecta.resize(static_cast<std::size_t>(mean > 0.0 ? count(rng) : 0));
          out.push_back(rec);
        }
      }
    }
  }
  return out;
}

/// Distance from the truth in standard errors: the larger of the fit's and the bootstrap's, as the model
/// file records. The fit's alone is too small for Co_c0 (counts are Poisson, their scatter grows with
/// the mean, and the kinks of Eqs. 22-24 make the linearised covariance poor): over 20 synthetic data
/// sets its z reached 5.5, the bootstrap's 1.9.
double z_of(const fit::Estimate& e, double truth) { return std::abs(e.value - truth) / e.uncertainty(); }

TEST(CohesiveFit, RecoversTheCombinedLawOfEqs22To24) {
  const Truth t;
  const fit::CohesiveFit f = fit::fit_cohesive(synthetic(t, 11), 40);
  EXPECT_TRUE(f.co_fitted);
  EXPECT_TRUE(f.omega_fitted);
  EXPECT_EQ(f.theta_ref, 10.0);
  EXPECT_EQ(f.lines.size(), 14u);
  const std::pair<const fit::Estimate*, double> checks[] = {
      {&f.fr_c0, 12.0}, {&f.alpha, 0.61}, {&f.co_c0, 5.0}, {&f.beta_frc, 0.40}, {&f.beta_n0, 0.45},
      {&f.delta_frc, 0.125}, {&f.delta_n0, 0.11}, {&f.A, 0.87}, {&f.B, 0.72}, {&f.co_c0_n0, 5.0}};
  for (const auto& [est, truth] : checks) {
    EXPECT_GT(est->se_fit, 0.0);
    EXPECT_GT(est->se_bootstrap, 0.0);
    EXPECT_LT(z_of(*est, truth), 3.0) << est->value << " +- " << est->uncertainty() << " against " << truth;
  }
}

TEST(CohesiveFit, RecoversSeparateBreaksOfThresholdAndSlope) {
  // The threshold breaking at Co_c0 = 2 and the slope at Co_c0_N0 = 20 (CohesionLaw::co_c0_n0): both
  // breaks recovered within three of their errors, and the model's law gives them apart.
  Truth t;
  t.cohesion.co_c0 = 2.0;
  t.cohesion.co_c0_n0 = 20.0;
  const fit::CohesiveFit f = fit::fit_cohesive(synthetic(t, 21), 40);
  EXPECT_LT(z_of(f.co_c0, 2.0), 3.0) << f.co_c0.value << " +- " << f.co_c0.uncertainty();
  EXPECT_LT(z_of(f.co_c0_n0, 20.0), 3.0) << f.co_c0_n0.value << " +- " << f.co_c0_n0.uncertainty();
  EXPECT_LT(z_of(f.beta_n0, 0.45), 3.0) << f.beta_n0.value;
  EXPECT_LT(z_of(f.beta_frc, 0.40), 3.0) << f.beta_frc.value;
}

TEST(CohesiveFit, SeriesFollowEqs13To14And20To21) {
  const fit::CohesiveFit f = fit::fit_cohesive(synthetic(Truth{}, 12), 40);
  ASSERT_EQ(f.series.size(), 2u);
  const fit::SeriesFit& co = f.series[0];
  EXPECT_EQ(co.variable, "Co");
  EXPECT_EQ(co.fixed, 0.01);
  ASSERT_TRUE(co.fr_c && co.n0) << co.problem;
  EXPECT_LT(z_of(co.fr_c->exponent, 0.40), 3.0) << co.fr_c->exponent.value;
  EXPECT_LT(z_of(co.n0->exponent, -0.45), 3.0) << co.n0->exponent.value;
  EXPECT_LT(std::abs(std::log(co.fr_c->x_c.value / 5.0)), 0.7) << "Co_c " << co.fr_c->x_c.value;
  const fit::SeriesFit& omega = f.series[1];
  EXPECT_EQ(omega.variable, "Omega");
  EXPECT_EQ(omega.fixed, 100.0);
  EXPECT_EQ(omega.lines.size(), 6u);  // 0.01 % to 10 %, with the 1 % bed of the Co series
  ASSERT_TRUE(omega.fr_c) << omega.problem;
  EXPECT_LT(z_of(omega.fr_c->exponent, 0.125), 3.0) << omega.fr_c->exponent.value;
}

TEST(CohesiveFit, ExponentsStayWithinTheLawsBounds) {
  // N0 independent of Omega (delta_N0 = 0): a free fit lands below 0 about half the time, which the
  // model format refuses; the fit then holds it at 0, says so, and refits the rest.
  Truth t;
  t.cohesion.delta_n0 = 0.0;
  int held = 0;
  for (std::uint64_t seed = 40; seed < 46; ++seed) {
    const fit::CohesiveFit f = fit::fit_cohesive(synthetic(t, seed), 0);
    EXPECT_GE(f.delta_n0.value, 0.0);
    EXPECT_GE(f.beta_n0.value, 0.0);
    for (const auto& [name, preferred] : f.at_bound) {
      EXPECT_LT(preferred, 0.0) << name;
      if (name == "delta_N0") {
        EXPECT_EQ(f.delta_n0.value, 0.0);
      }
      ++held;
    }
    EXPECT_LT(z_of(f.delta_frc, 0.125), 4.0);
  }
  EXPECT_GT(held, 0) << "six draws at the bound should hold it at least once";
}

TEST(CohesiveFit, ADryOnlyCampaignKeepsThePapersCohesionLaw) {
  Truth t;
  auto data = synthetic(t, 13);
  data.erase(std::remove_if(data.begin(), data.end(), [](const auto& r) { return r.co != 0.1; }), data.end());
  const fit::CohesiveFit f = fit::fit_cohesive(data, 0);
  EXPECT_FALSE(f.co_fitted);
  EXPECT_FALSE(f.omega_fitted);
  EXPECT_EQ(f.co_c0.value, 5.0);
  EXPECT_EQ(f.co_c0.se_fit, 0.0);
  EXPECT_LT(z_of(f.fr_c0, 12.0), 3.0);
}

TEST(CohesiveFit, CombinedLawOfTheDemDoesNotDependOnTheBootstrap) {
  // On seed 1's Sec. IV campaigns the combined law's least squares has several minima; started only
  // from the series' fits, whose weights include bootstrap errors, it found Fr_c0 = 23.6 without a
  // bootstrap and 15.6 with 200 refits. The fit now starts from several points and keeps the lowest.
  std::vector<results::ImpactRecord> records;
  for (const char* name : {"paper-sec4-co", "paper-sec4-omega", "paper-sec4-threshold"}) {
    auto r = results::read_results(std::string(SPLASH_SOURCE_DIR) + "/results/" + name);
    ASSERT_FALSE(r.empty()) << name;
    records.insert(records.end(), r.begin(), r.end());
  }
  const fit::CohesiveFit plain = fit::fit_cohesive(records, 0), bootstrapped = fit::fit_cohesive(records, 20);
  EXPECT_EQ(bootstrapped.bootstrap_samples, 20);
  for (auto member : {&fit::CohesiveFit::fr_c0, &fit::CohesiveFit::alpha, &fit::CohesiveFit::co_c0,
                      &fit::CohesiveFit::beta_frc, &fit::CohesiveFit::beta_n0, &fit::CohesiveFit::delta_frc,
                      &fit::CohesiveFit::delta_n0}) {
    EXPECT_NEAR((bootstrapped.*member).value, (plain.*member).value, 1e-6 * (1.0 + std::fabs((plain.*member).value)));
  }
}

}  // namespace
