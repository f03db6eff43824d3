// The Section IV fit (calibration/fit/cohesive_fit): per-bed lines, the series' broken power laws and
// the combined law of Eqs. 22-24, recovered from synthetic impacts drawn from known laws; and the
// combined law's fit to this project's committed DEM results, which must not depend on the bootstrap.
#include "fit/cohesive_fit.hpp"
#include "results/tables.hpp"

#include <splash/laws.hpp>

#include <gtest/gtest.h>

#include <algorithm>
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

const std::vector<double> paper_froude{20.0, 40.0, 60.0, 80.0, 100.0, 120.0};

/// The paper's design: Co from 0.1 to 1000 at Omega = 1 % and Omega from 0.01 % to 10 % at Co = 100,
/// at 10 and 40 deg and Fr = 20 to 120 (or `froude`), 30 impacts a point; Poisson counts about the
/// truth's law (Eqs. 22-24, or their smooth form), Gaussian rebounds.
std::vector<results::ImpactRecord> synthetic(const Truth& t, std::uint64_t seed, const std::vector<double>& froude = paper_froude) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<std::pair<double, double>> beds;
  for (double co : {0.1, 1.0, 3.0, 5.0, 10.0, 30.0, 100.0, 300.0, 1000.0}) beds.push_back({co, 0.01});
  for (double omega : {1e-4, 1e-3, 3e-2, 5e-2, 0.1}) beds.push_back({100.0, omega});
  std::vector<results::ImpactRecord> out;
  std::int64_t id = 0;
  for (const auto& [co, omega] : beds) {
    const auto f = splash::cohesion_factors(t.cohesion, co, omega);
    splash::CohesionLaw reference;
    reference.omega0 = t.cohesion.omega0;
    const double x = splash::bond_covariate(reference, co, omega);
    for (double theta : {10.0, 40.0}) {
      const double e = t.rebound.A - t.rebound.B * std::sin(theta * pi / 180.0);
      for (double fr : froude) {
        // The rebound on the bed (less the bonds' energy where the truth has one); the ejecta law keeps Eq. 8's e.
        const double e_bed = splash::restitution_on_bed(t.rebound, theta * pi / 180.0, fr, x);
        const double e_z_bed = splash::vertical_restitution_on_bed(t.rebound, theta * pi / 180.0, fr, x);
        const double mean = splash::ejecta_mean_on_bed(t.ejecta, f, e, fr);
        std::poisson_distribution<int> count(mean > 0.0 ? mean : 1e-12);
        for (int r = 0; r < 30; ++r) {
          results::ImpactRecord rec;
          rec.id = id++;
          rec.fr = fr;
          rec.theta_deg = theta;
          rec.co = co;
          rec.omega = omega;
          rec.outcome.rebound = e_bed > 0.05;  // where the bonds hold the impactor it stays
          rec.outcome.e = e_bed + 0.08 * noise(rng);
          rec.outcome.e_z = e_z_bed + 0.1 * noise(rng);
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
  const fit::CohesiveFit f = fit::fit_cohesive(synthetic(t, 11), 40, 1, fit::WetLaw::paper);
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

TEST(CohesiveFit, RecoversTheReboundsBondEnergy) {
  // Rebounds drawn from e^2 = e8^2 - c Co (Omega/Omega0)^(1/3) / Fr^2 (docs/theory.md, "Rebound on a
  // wet bed") with c = 0.15: c, A and B within three of their errors, c's coordinate in the band's
  // covariance; without a bond energy in the truth the fit finds none worth stating.
  Truth t;
  t.rebound.bond_energy = 0.15;
  const fit::CohesiveFit f = fit::fit_cohesive(synthetic(t, 41), 40, 1, fit::WetLaw::paper);
  for (const auto& [est, truth] : {std::pair{&f.bond_energy, 0.15}, std::pair{&f.A, 0.87}, std::pair{&f.B, 0.72}}) {
    EXPECT_GT(est->se_bootstrap, 0.0);
    EXPECT_LT(z_of(*est, truth), 3.0) << est->value << " +- " << est->uncertainty() << " against " << truth;
  }
  EXPECT_EQ(f.coordinates[2], "rebound.bond_energy");
  EXPECT_GT(f.covariance(2, 2), 0.0);
  const fit::CohesiveFit none = fit::fit_cohesive(synthetic(Truth{}, 41), 0, 1, fit::WetLaw::paper);
  EXPECT_LT(none.bond_energy.value, 3.0 * std::max(none.bond_energy.se_fit, 1e-3)) << none.bond_energy.value;
}

TEST(CohesiveFit, RecoversSeparateBreaksOfThresholdAndSlope) {
  // The threshold breaking at Co_c0 = 2 and the slope at Co_c0_N0 = 20 (CohesionLaw::co_c0_n0): both
  // breaks recovered within three of their errors, and the model's law gives them apart.
  Truth t;
  t.cohesion.co_c0 = 2.0;
  t.cohesion.co_c0_n0 = 20.0;
  const fit::CohesiveFit f = fit::fit_cohesive(synthetic(t, 21), 40, 1, fit::WetLaw::paper);
  EXPECT_LT(z_of(f.co_c0, 2.0), 3.0) << f.co_c0.value << " +- " << f.co_c0.uncertainty();
  EXPECT_LT(z_of(f.co_c0_n0, 20.0), 3.0) << f.co_c0_n0.value << " +- " << f.co_c0_n0.uncertainty();
  EXPECT_LT(z_of(f.beta_n0, 0.45), 3.0) << f.beta_n0.value;
  EXPECT_LT(z_of(f.beta_frc, 0.40), 3.0) << f.beta_frc.value;
}

TEST(CohesiveFit, RecoversTheSmoothLaw) {
  // Counts drawn from the smooth law (docs/theory.md: onset w = 0.5 of the cohesionless threshold,
  // gamma = 1, the bonds' part of the threshold shifted by kappa = 1.5, the smooth power laws with the
  // DEM's two breaks far apart) on the paper's beds with Fr from 10 up, where the onset shows: N0's
  // law, the onset, gamma and kappa within three of their errors (the larger of the fit's and the
  // bootstrap's).
  Truth t;
  t.ejecta = {16.0, 0.7, 0.5, 1.0, 1.5, splash::OnsetScale::cohesionless_threshold};
  t.cohesion = {300.0, 0.01, 0.15, 0.9, 0.05, 0.35, 15.0, splash::CohesionForm::smooth_power_laws};
  const fit::CohesiveFit f = fit::fit_cohesive(synthetic(t, 31, {10.0, 15.0, 20.0, 30.0, 40.0, 60.0, 80.0, 120.0}), 20);
  EXPECT_EQ(f.law, fit::WetLaw::smooth);
  const std::pair<const fit::Estimate*, double> checks[] = {{&f.alpha, 0.7},     {&f.onset_width, 0.5}, {&f.gamma, 1.0},
                                                            {&f.kappa, 1.5},     {&f.co_c0_n0, 15.0},   {&f.beta_n0, 0.9},
                                                            {&f.delta_n0, 0.35}};
  for (const auto& [est, truth] : checks) {
    EXPECT_GT(est->uncertainty(), 0.0);
    EXPECT_LT(z_of(*est, truth), 3.0) << est->value << " +- " << est->uncertainty() << " against " << truth;
  }
  // A threshold that rises slowly with Co is Fr_c0 (1 + X_F) with X_F of small exponent: Fr_c0, Co_c0
  // and beta_Frc trade against each other, and only the thresholds they give are sharp. Those of the
  // beds where N0 is large (Co <= 100) come back within 10 %.
  splash::CohesionLaw fitted = t.cohesion;
  fitted.co_c0 = f.co_c0.value;
  fitted.beta_frc = f.beta_frc.value;
  fitted.delta_frc = f.delta_frc.value;
  for (const auto& [co, omega] : {std::pair{1.0, 0.01}, std::pair{10.0, 0.01}, std::pair{100.0, 0.01}, std::pair{100.0, 0.001}}) {
    const double truth = 16.0 * splash::cohesion_factors(t.cohesion, co, omega).fr_c_factor;
    EXPECT_NEAR(f.fr_c0.value * splash::cohesion_factors(fitted, co, omega).fr_c_factor / truth, 1.0, 0.10) << co << " " << omega;
  }
}

TEST(CohesiveFit, SeriesFollowEqs13To14And20To21) {
  const fit::CohesiveFit f = fit::fit_cohesive(synthetic(Truth{}, 12), 40, 1, fit::WetLaw::paper);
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
    const fit::CohesiveFit f = fit::fit_cohesive(synthetic(t, seed), 0, 1, fit::WetLaw::paper);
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
  const fit::CohesiveFit f = fit::fit_cohesive(data, 0, 1, fit::WetLaw::paper);
  EXPECT_FALSE(f.co_fitted);
  EXPECT_FALSE(f.omega_fitted);
  EXPECT_EQ(f.co_c0.value, 5.0);
  EXPECT_EQ(f.co_c0.se_fit, 0.0);
  EXPECT_LT(z_of(f.fr_c0, 12.0), 3.0);
}

/// The fitted law's N_ej at an impact, evaluated by the runtime's public law functions.
double n_ej_of(const fit::CohesiveFit& f, double co, double omega, double theta_deg, double fr) {
  const bool smooth = f.law == fit::WetLaw::smooth;
  const splash::EjectaLaw ejecta{f.fr_c0.value, f.alpha.value, f.onset_width.value, f.gamma.value, f.kappa.value,
                                 smooth ? splash::OnsetScale::cohesionless_threshold : splash::OnsetScale::threshold};
  splash::CohesionLaw cohesion{f.co_c0.value, f.omega0, f.beta_frc.value, f.beta_n0.value, f.delta_frc.value,
                               f.delta_n0.value, f.co_c0_n0.value};
  if (smooth) cohesion.form = splash::CohesionForm::smooth_power_laws;
  const double e = f.A.value - f.B.value * std::sin(theta_deg * pi / 180.0);
  return splash::ejecta_mean_on_bed(ejecta, splash::cohesion_factors(cohesion, co, omega), e, fr);
}

TEST(CohesiveFit, CombinedLawOfTheDemDoesNotDependOnTheBootstrap) {
  // On seed 1's Sec. IV campaigns the combined law's least squares has several minima; started only
  // from the series' fits, whose weights include bootstrap errors, it found Fr_c0 = 23.6 without a
  // bootstrap and 15.6 with 200 refits. The fit now starts from several points and keeps the lowest:
  // the same law with and without the bootstrap (to the solver's tolerance, 1e-4 relative against the
  // 0.5 between the minima), its N_ej equal at every point of the campaigns. (Not
  // every parameter: on these beds the smooth law's threshold break lies beyond Co = 1000, along a
  // valley where only Fr_c0 Co_c0^-beta is fixed, and Co_c0 ends wherever the steps stop, at 1.5e7.)
  std::vector<results::ImpactRecord> records;
  for (const char* name : {"paper-sec4-co", "paper-sec4-omega", "paper-sec4-threshold"}) {
    auto r = results::read_results(std::string(SPLASH_SOURCE_DIR) + "/results/" + name);
    ASSERT_FALSE(r.empty()) << name;
    records.insert(records.end(), r.begin(), r.end());
  }
  for (const fit::WetLaw law : {fit::WetLaw::paper, fit::WetLaw::smooth}) {
    const fit::CohesiveFit plain = fit::fit_cohesive(records, 0, 1, law), bootstrapped = fit::fit_cohesive(records, 20, 1, law);
    EXPECT_EQ(bootstrapped.bootstrap_samples, 20);
    for (auto member : {&fit::CohesiveFit::fr_c0, &fit::CohesiveFit::alpha, &fit::CohesiveFit::onset_width,
                        &fit::CohesiveFit::gamma, &fit::CohesiveFit::kappa, &fit::CohesiveFit::bond_energy}) {
      EXPECT_NEAR((bootstrapped.*member).value, (plain.*member).value, 1e-4 * (1.0 + std::fabs((plain.*member).value)))
          << fit::wet_law_name(law);
    }
    for (const auto& r : records) {
      const double a = n_ej_of(plain, r.co, r.omega, r.theta_deg, r.fr), b = n_ej_of(bootstrapped, r.co, r.omega, r.theta_deg, r.fr);
      ASSERT_NEAR(a, b, 1e-4 * (1.0 + a)) << fit::wet_law_name(law) << " at Co " << r.co << ", Omega " << r.omega << ", Fr " << r.fr;
    }
  }
}

}  // namespace
