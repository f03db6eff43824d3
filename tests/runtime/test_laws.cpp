// The law functions of laws.hpp against values computed by hand from the paper's equations.
#include <splash/splash.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

namespace {

using splash::radians;

const splash::ReboundLaw paper_rebound{};  // A = 0.87, B = 0.72, A_z = 0.30, B_z = 0.15 (Sec. III A)
const splash::EjectaLaw paper_ejecta{};    // Fr_c0 = 12, alpha = 0.61 (Eqs. 18-19)
const splash::CohesionLaw paper_cohesion{};  // Co_c0 = 5, Omega0 = 1 %, beta = 2/5, delta = 1/8 (Eqs. 28-30)

// Hand values use sin(10 deg) = 0.17364817766693033. Tolerances are a few ulps: the formulas are
// evaluated in the same order as by hand.
constexpr double tight = 1e-14;

TEST(ReboundLaw, Eq8RestitutionAtTenDegrees) {
  // e = 0.87 - 0.72 sin(10 deg) = 0.7449733120798101
  EXPECT_NEAR(splash::restitution_mean(paper_rebound, radians(10.0)), 0.7449733120798101, tight);
}

TEST(ReboundLaw, Eq9VerticalRestitutionAtTenDegrees) {
  // e_z = 0.30 / sin(10 deg) - 0.15 = 1.5776311449430902
  EXPECT_NEAR(splash::vertical_restitution_mean(paper_rebound, radians(10.0)), 1.5776311449430902, tight);
}

TEST(ReboundLaw, NormalImpactGivesEqualCoefficients) {
  // A - B = A_z - B_z = 0.15 makes e = e_z at theta = 90 deg (Sec. III A).
  const double e = splash::restitution_mean(paper_rebound, radians(90.0));
  const double e_z = splash::vertical_restitution_mean(paper_rebound, radians(90.0));
  EXPECT_NEAR(e, 0.15, tight);
  EXPECT_NEAR(e_z, 0.15, tight);
}

TEST(ReboundLaw, AnglesOutsideTheDomainNameTheArgumentAndRange) {
  try {
    splash::restitution_mean(paper_rebound, radians(95.0));
    FAIL() << "an angle of 95 deg was accepted";
  } catch (const splash::Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("theta = 1.658"), std::string::npos) << msg;
    EXPECT_NE(msg.find("[1e-6, pi/2] radians"), std::string::npos) << msg;
    EXPECT_NE(msg.find("95 deg given"), std::string::npos) << msg;
  }
  EXPECT_THROW(splash::restitution_mean(paper_rebound, 0.0), splash::Error);
  EXPECT_THROW(splash::restitution_mean(paper_rebound, -0.1), splash::Error);
  EXPECT_THROW(splash::vertical_restitution_mean(paper_rebound, std::nan("")), splash::Error);
}

TEST(EjectaLaw, Eq11SlopeFromRestitution) {
  // N0 = 0.61 (1 - 0.7449733120798101^2) = 0.2714590062161911
  const double e = splash::restitution_mean(paper_rebound, radians(10.0));
  EXPECT_NEAR(splash::ejecta_slope_cohesionless(paper_ejecta, e), 0.2714590062161911, tight);
  EXPECT_THROW(splash::ejecta_slope_cohesionless(paper_ejecta, 1.2), splash::Error);
}

TEST(EjectaLaw, Eq10LinearAboveThresholdZeroBelow) {
  EXPECT_DOUBLE_EQ(splash::ejecta_mean_linear(0.25, 52.0, 12.0), 10.0);
  EXPECT_EQ(splash::ejecta_mean_linear(0.25, 12.0, 12.0), 0.0);
  EXPECT_EQ(splash::ejecta_mean_linear(0.25, 5.0, 12.0), 0.0);
  EXPECT_THROW(splash::ejecta_mean_linear(0.25, -1.0, 12.0), splash::Error);
  EXPECT_THROW(splash::ejecta_mean_linear(-0.25, 20.0, 12.0), splash::Error);
}

TEST(CohesionLaw, Eq24CriticalCohesionNumber) {
  EXPECT_NEAR(splash::critical_cohesion_number(paper_cohesion, 0.01), 5.0, tight);
  // 5 (5 %/1 %)^(-5/16) = 3.0237221267665904
  EXPECT_NEAR(splash::critical_cohesion_number(paper_cohesion, 0.05), 3.0237221267665904, 1e-13);
  EXPECT_TRUE(std::isinf(splash::critical_cohesion_number(paper_cohesion, 0.0)));
  // A threshold that does not rise with Co (a fit that holds beta_Frc at 0): the break is N0's,
  // Co_c0 (Omega/Omega0)^(-dN/bN).
  splash::CohesionLaw slope_only = paper_cohesion;
  slope_only.beta_frc = 0.0;
  slope_only.delta_frc = 0.0;
  slope_only.beta_n0 = 0.36;
  slope_only.delta_n0 = 0.16;
  EXPECT_NEAR(splash::critical_cohesion_number(slope_only, 0.05), 5.0 * std::pow(5.0, -0.16 / 0.36), 1e-13);
  const auto f = splash::cohesion_factors(slope_only, 100.0, 0.01);
  EXPECT_EQ(f.fr_c_factor, 1.0);
  EXPECT_NEAR(f.n0_factor, std::pow(20.0, -0.36), 1e-14);
  slope_only.beta_n0 = 0.0;
  EXPECT_TRUE(std::isinf(splash::critical_cohesion_number(slope_only, 0.05)));
}

TEST(CohesionLaw, Fig10CheckValueByEq25) {
  // Co = 10, Omega = 5 %, theta = 10 deg: Fr_c = 12 (10/5)^0.4 5^0.125 = 19.3626 and
  // N0 = 0.2714590 / 1.61355 = 0.16824 (PHYSICS.md: "Fr_c ~ 19.4 and N0 ~ 0.17 by Eq. 25").
  const splash::CohesionFactors f = splash::cohesion_factors(paper_cohesion, 10.0, 0.05);
  EXPECT_TRUE(f.cohesive);
  EXPECT_NEAR(paper_ejecta.fr_c0 * f.fr_c_factor, 19.362636609178416, 1e-12);
  EXPECT_NEAR(0.2714590062161911 * f.n0_factor, 0.16823680268058877, 1e-13);
  EXPECT_NEAR(paper_ejecta.fr_c0 * f.fr_c_factor, 19.4, 0.05);  // the paper's rounding
  EXPECT_NEAR(0.2714590062161911 * f.n0_factor, 0.17, 0.005);
}

TEST(CohesionLaw, ContinuousAtTheCriticalCohesionNumber) {
  // Eqs. 22-23 meet the cohesionless law at Co_c(Omega): factors -> 1 from both sides.
  for (double omega : {1e-4, 0.01, 0.05, 0.1}) {
    const double co_c = splash::critical_cohesion_number(paper_cohesion, omega);
    const auto below = splash::cohesion_factors(paper_cohesion, co_c * (1 - 1e-9), omega);
    const auto above = splash::cohesion_factors(paper_cohesion, co_c * (1 + 1e-9), omega);
    EXPECT_FALSE(below.cohesive) << "Omega = " << omega;
    EXPECT_TRUE(above.cohesive) << "Omega = " << omega;
    EXPECT_EQ(below.fr_c_factor, 1.0);
    EXPECT_NEAR(above.fr_c_factor, 1.0, 1e-9);
    EXPECT_NEAR(above.n0_factor, 1.0, 1e-9);
  }
}

TEST(CohesionLaw, SeparateExponentsEachContinuousAtTheirOwnBreak) {
  // The paper's one-variable fits: beta1 = 0.40, beta2 = 0.45, delta1 = 0.125, delta2 = 0.11.
  splash::CohesionLaw law;
  law.beta_n0 = 0.45;
  law.delta_n0 = 0.11;
  const auto at_omega0 = splash::cohesion_factors(law, 50.0, 0.01);
  EXPECT_NEAR(at_omega0.fr_c_factor, std::pow(10.0, 0.40), 1e-12);  // Eq. 13
  EXPECT_NEAR(at_omega0.n0_factor, std::pow(10.0, -0.45), 1e-12);   // Eq. 14
  const auto at_break = splash::cohesion_factors(law, 5.0, 0.01);
  EXPECT_NEAR(at_break.fr_c_factor, 1.0, 1e-12);
  EXPECT_NEAR(at_break.n0_factor, 1.0, 1e-12);
}

TEST(CohesionLaw, SlopeWithItsOwnBreak) {
  // co_c0_n0 > 0: N0 breaks at its own critical cohesion number (Eq. 14 with Co_c = 20), Fr_c at
  // co_c0 (Eq. 13 with Co_c = 5); 0 (the default) is the paper's single break.
  splash::CohesionLaw law;
  law.beta_n0 = 0.45;
  law.co_c0_n0 = 20.0;
  const auto f = splash::cohesion_factors(law, 50.0, 0.01);
  EXPECT_NEAR(f.fr_c_factor, std::pow(10.0, 0.40), 1e-12);
  EXPECT_NEAR(f.n0_factor, std::pow(2.5, -0.45), 1e-12);
  const auto between = splash::cohesion_factors(law, 10.0, 0.01);  // above Fr_c's break, below N0's
  EXPECT_GT(between.fr_c_factor, 1.0);
  EXPECT_EQ(between.n0_factor, 1.0);
  law.co_c0_n0 = 0.0;
  EXPECT_NEAR(splash::cohesion_factors(law, 50.0, 0.01).n0_factor, std::pow(10.0, -0.45), 1e-12);
  // A threshold that does not rise with Co: the break of Eq. 24 is N0's own.
  law.beta_frc = 0.0;
  law.co_c0_n0 = 20.0;
  EXPECT_NEAR(splash::critical_cohesion_number(law, 0.01), 20.0, 1e-12);
}

TEST(CohesionLaw, NoLiquidMeansCohesionless) {
  // Omega = 0: Co_c = infinity, so even Co = 1000 leaves the dry law.
  const auto f = splash::cohesion_factors(paper_cohesion, 1000.0, 0.0);
  EXPECT_FALSE(f.cohesive);
  EXPECT_EQ(f.fr_c_factor, 1.0);
  EXPECT_EQ(f.n0_factor, 1.0);
}

TEST(CohesionLaw, InvalidInputsNameTheArgument) {
  try {
    splash::cohesion_factors(paper_cohesion, 10.0, 5.0);
    FAIL() << "Omega = 5 accepted";
  } catch (const splash::Error& e) {
    EXPECT_NE(std::string(e.what()).find("Omega = 5 is invalid"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("[0, 1)"), std::string::npos) << e.what();
  }
  EXPECT_THROW(splash::cohesion_factors(paper_cohesion, -1.0, 0.01), splash::Error);
  EXPECT_THROW(splash::cohesion_factors(paper_cohesion, std::numeric_limits<double>::infinity(), 0.01), splash::Error);
}

TEST(ModifiedFroude, Eq25CollapsesOntoTheDryLaw) {
  // With equal exponents, N0 (Fr - Fr_c) = N0^(0) (Fr* - Fr_c0) at any (Co, Omega) above Co_c.
  const double n0_dry = 0.2714590062161911;
  for (double co : {10.0, 100.0, 1000.0}) {
    const auto f = splash::cohesion_factors(paper_cohesion, co, 0.01);
    for (double fr : {40.0, 80.0, 120.0}) {
      const double direct = splash::ejecta_mean_linear(n0_dry * f.n0_factor, fr, 12.0 * f.fr_c_factor);
      const double collapsed = splash::ejecta_mean_linear(n0_dry, splash::modified_froude(f, fr), 12.0);
      EXPECT_NEAR(direct, collapsed, 1e-12) << "Co = " << co << ", Fr = " << fr;
    }
  }
  // And cohesion lowers Fr*: the printed sign of Eq. 26 would raise it.
  EXPECT_LT(splash::modified_froude(splash::cohesion_factors(paper_cohesion, 100.0, 0.01), 60.0), 60.0);
}

TEST(EnergeticEstimate, Eq5And7BridgeVolumeAndRupture) {
  // Omega = 1 %: V_l = 0.01 pi 2.5 / 12 = 6.545e-3 d^3, xi = 0.187 d (PHYSICS.md).
  const splash::EnergeticEstimate est;
  const double v = splash::bridge_volume(est, 0.01);
  EXPECT_NEAR(v, 0.01 * std::numbers::pi * 2.5 / 12.0, 1e-16);
  EXPECT_NEAR(splash::rupture_distance(v), 0.18705509634091225, 1e-15);
}

TEST(EnergeticEstimate, Eq32CriticalCohesionAboutOnePointTwoOmegaToMinusOneThird) {
  const splash::EnergeticEstimate est;
  for (double omega : {1e-3, 0.01, 0.1}) {
    const double co_c = splash::energetic_critical_cohesion(est, omega);
    // Exactly (2/n)(pi rho_p Omega / (12 rho_l))^(-1/3) = 1.15176 Omega^(-1/3) for n = 2 ...
    EXPECT_NEAR(co_c * std::cbrt(omega), 1.1517647645939444, 1e-12);
    // ... which the paper rounds to 1.2 Omega^(-1/3) (4 %).
    EXPECT_NEAR(co_c * std::cbrt(omega), 1.2, 0.05);
  }
  EXPECT_TRUE(std::isinf(splash::energetic_critical_cohesion(est, 0.0)));
}

TEST(EnergeticEstimate, Eq31ConsistentWithEq32) {
  // The erratum: at Co = Co_c of Eq. 32, Eq. 31 in its first form gives Fr_c = sqrt(2) Fr_c0.
  const splash::EnergeticEstimate est;
  const double co_c = splash::energetic_critical_cohesion(est, 0.01);
  EXPECT_NEAR(splash::energetic_critical_froude(est, co_c, 0.01), 12.0 * std::sqrt(2.0), 1e-12);
  EXPECT_DOUBLE_EQ(splash::energetic_critical_froude(est, 0.0, 0.01), 12.0);
  // Strong cohesion: Fr_c ~ Co^(1/2) Omega^(1/6) (Eq. 33).
  const double r_co = splash::energetic_critical_froude(est, 4e6, 0.01) / splash::energetic_critical_froude(est, 1e6, 0.01);
  EXPECT_NEAR(r_co, 2.0, 1e-5);
  const double r_omega = splash::energetic_critical_froude(est, 1e6, 0.064) / splash::energetic_critical_froude(est, 1e6, 0.001);
  EXPECT_NEAR(r_omega, 2.0, 1e-3);  // 64^(1/6) = 2
}

}  // namespace
