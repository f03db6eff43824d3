// The terms of schema splash-model/2 (laws.hpp, docs/theory.md "Smooth onset and angle-dependent
// threshold"): the smooth onset against its limits (the hinge of Eq. 10 as w -> 0, 0 at Fr = 0, the
// line far above the threshold), the threshold on the energy the bed takes, and the smooth cohesion
// form against the paper's power laws far from their breaks; then a model of that schema evaluated
// the same way by every path.
#include <splash/splash.hpp>

#include "schema_two_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace {

using splash::radians;

double softplus(double y) { return std::log1p(std::exp(y)); }

splash::EjectaLaw onset(double w, double gamma = 0.0) {
  splash::EjectaLaw law;
  law.onset_width = w;
  law.threshold_angle_exponent = gamma;
  return law;
}

TEST(SmoothOnset, ZeroWidthIsTheHingeOfEq10) {
  const splash::EjectaLaw hinge = onset(0.0);
  for (double fr : {0.0, 5.0, 12.0, 13.0, 52.0}) {
    EXPECT_EQ(splash::ejecta_mean(hinge, 0.25, fr, 12.0), splash::ejecta_mean_linear(0.25, fr, 12.0)) << fr;
  }
}

TEST(SmoothOnset, TendsToTheHingeAsTheWidthVanishes) {
  // The largest gap between the two is at Fr = Fr_c: n0 Fr_c w (ln 2 - s(-1/w)) -> 0 linearly in w.
  for (double w : {1e-2, 1e-3}) {
    const double at_threshold = splash::ejecta_mean(onset(w), 0.25, 12.0, 12.0);
    EXPECT_NEAR(at_threshold, 0.25 * 12.0 * w * std::log(2.0), 1e-12) << w;
    EXPECT_NEAR(splash::ejecta_mean(onset(w), 0.25, 52.0, 12.0), 10.0, 0.25 * 12.0 * w) << w;
  }
}

TEST(SmoothOnset, ZeroAtRestAndTheShiftedLineFarAbove) {
  const splash::EjectaLaw law = onset(0.5);
  EXPECT_EQ(splash::ejecta_mean(law, 0.3, 0.0, 20.0), 0.0);
  // Far above: N0 (Fr - Fr_c) - N0 Fr_c w s(-1/w), to the rounding of the line (s((x - 1)/w) = (x - 1)/w
  // + e^-(x-1)/w, negligible at Fr = 400).
  const double shift = 0.3 * 20.0 * 0.5 * softplus(-1.0 / 0.5);
  EXPECT_NEAR(splash::ejecta_mean(law, 0.3, 400.0, 20.0), 0.3 * 380.0 - shift, 1e-9);
  // Below the threshold it still ejects (the DEM's N_ej(Fr) curves up into its line), and rises with Fr.
  const double below = splash::ejecta_mean(law, 0.3, 10.0, 20.0);
  EXPECT_GT(below, 0.0);
  EXPECT_LT(below, splash::ejecta_mean(law, 0.3, 15.0, 20.0));
}

TEST(SmoothOnset, InvalidTermsNameTheArgument) {
  try {
    splash::ejecta_mean(onset(-0.1), 0.3, 30.0, 20.0);
    FAIL();
  } catch (const splash::Error& e) {
    EXPECT_NE(std::string(e.what()).find("onset_width"), std::string::npos) << e.what();
  }
  EXPECT_THROW(splash::threshold_at_restitution(onset(0.0, std::nan("")), 20.0, 0.5), splash::Error);
  EXPECT_THROW(splash::threshold_at_restitution(onset(0.0, 0.5), 20.0, 1.5), splash::Error);
}

TEST(AngleThreshold, AThresholdOnTheEnergyTheBedTakes) {
  // gamma = 1/2: (1 - e^2) Fr_c^2 is the same at every angle.
  const splash::EjectaLaw law = onset(0.0, 0.5);
  for (double e : {0.2, 0.5, 0.7}) {
    const double fr_c = splash::threshold_at_restitution(law, 15.0, e);
    EXPECT_NEAR((1.0 - e * e) * fr_c * fr_c, 225.0, 1e-10) << e;
  }
  EXPECT_EQ(splash::threshold_at_restitution(onset(0.3), 15.0, 0.6), 15.0);  // gamma = 0: the paper's
  EXPECT_TRUE(std::isinf(splash::threshold_at_restitution(law, 15.0, 1.0)));
}

splash::CohesionLaw smooth_cohesion() {
  splash::CohesionLaw law;
  law.form = splash::CohesionForm::smooth_power_laws;
  law.co_c0 = 800.0;
  law.co_c0_n0 = 17.0;
  law.beta_frc = 0.13;
  law.beta_n0 = 0.95;
  law.delta_frc = 0.02;
  law.delta_n0 = 0.35;
  return law;
}

TEST(SmoothCohesion, TwoAtTheBreakThePowerLawFarAboveOneFarBelow) {
  splash::CohesionLaw law = smooth_cohesion();
  const splash::CohesionFactors at_break = splash::cohesion_factors(law, 17.0, 0.01);
  EXPECT_NEAR(at_break.n0_factor, 0.5, 1e-14);
  EXPECT_TRUE(at_break.cohesive);
  EXPECT_NEAR(splash::cohesion_factors(law, 800.0, 0.01).fr_c_factor, 2.0, 1e-14);
  // Far above N0's break, N0 / N0^(0) is the paper's (Co / Co_c)^-beta (Omega / Omega0)^-delta to 1 %.
  const double far = splash::cohesion_factors(law, 17.0 * 1e3, 0.03).n0_factor;
  const double power_law = std::pow(1e3, -0.95) * std::pow(3.0, -0.35);
  EXPECT_NEAR(far / power_law, 1.0, 0.01);
  // Far below: the cohesionless law, and no bridges (Omega = 0) is exactly it.
  EXPECT_NEAR(splash::cohesion_factors(law, 1e-6, 0.01).n0_factor, 1.0, 1e-5);
  const splash::CohesionFactors dry = splash::cohesion_factors(law, 100.0, 0.0);
  EXPECT_EQ(dry.n0_factor, 1.0);
  EXPECT_EQ(dry.fr_c_factor, 1.0);
  EXPECT_FALSE(dry.cohesive);
}


TEST(SchemaTwoModel, EveryPathGivesTheLawsOfLawsHpp) {
  const auto model = splash::Model::from_toml(schema_two_model(), "smooth.toml");
  const splash::Bed bed = model.bed(30.0, 0.02);
  const std::vector<double> fr{12.0, 20.0, 35.0, 60.0, 110.0}, theta{radians(10), radians(25), radians(40), radians(55), radians(60)};
  std::vector<double> batched(fr.size());
  bed.ejecta(fr.size(), fr.data(), theta.data(), batched.data());
  const splash::CohesionFactors f = splash::cohesion_factors(smooth_cohesion(), 30.0, 0.02);
  for (std::size_t i = 0; i < fr.size(); ++i) {
    const double e = splash::restitution_mean(model.rebound_law(), theta[i]);
    const double fr_c = splash::threshold_at_restitution(model.ejecta_law(), 16.0 * f.fr_c_factor, e);
    const double n0 = splash::ejecta_slope_cohesionless(model.ejecta_law(), e) * f.n0_factor;
    const double expected = splash::ejecta_mean(model.ejecta_law(), n0, fr[i], fr_c);
    const splash::EjectaMean one = bed.ejecta(fr[i], theta[i]);
    EXPECT_DOUBLE_EQ(one.n_ej, expected) << i;
    EXPECT_DOUBLE_EQ(one.fr_c, fr_c) << i;
    EXPECT_DOUBLE_EQ(batched[i], expected) << i;
    EXPECT_DOUBLE_EQ(model.ejecta(fr[i], theta[i], 30.0, 0.02).n_ej, expected) << i;
  }
  // The threshold falls as impacts steepen (e falls, the bed takes more energy): lower at 60 deg than 10.
  EXPECT_LT(bed.ejecta(40.0, radians(60)).fr_c, bed.ejecta(40.0, radians(10)).fr_c);
}

}  // namespace
