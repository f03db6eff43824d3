// Dimensional helpers (units.hpp): SI in, the paper's dimensionless groups out (Fr, Eq. 6).
#include <splash/splash.hpp>

#include <gtest/gtest.h>
#include <numbers>

namespace {

TEST(Units, FroudeNumberOfASandGrain) {
  // 2 m/s on 250 um sand: Fr = 2 / sqrt(9.80665 * 2.5e-4) = 40.39239954205104
  EXPECT_NEAR(splash::froude_number(2.0, 250e-6), 40.39239954205104, 1e-12);
}

TEST(Units, Eq6CohesionNumberOfWetSand) {
  // Water (0.072 N/m) on 250 um quartz (2650 kg/m^3): Co = 6 Gamma / (rho_p d^2 g) = 265.97277223031847
  EXPECT_NEAR(splash::cohesion_number(0.072, 2650.0, 250e-6), 265.97277223031847, 1e-10);
}

TEST(Units, ImpactToDimensionless) {
  splash::ImpactSI si;
  si.speed = 2.0;
  si.angle = splash::radians(12.0);
  si.grain_diameter = 250e-6;
  si.surface_tension = 0.072;
  si.liquid_content = 0.02;
  const splash::Impact impact = splash::to_dimensionless(si);
  EXPECT_NEAR(impact.fr, 40.39239954205104, 1e-12);
  EXPECT_NEAR(impact.co, 265.97277223031847, 1e-10);
  EXPECT_DOUBLE_EQ(impact.theta, splash::radians(12.0));
  EXPECT_DOUBLE_EQ(impact.omega, 0.02);
}

TEST(Units, InvalidSIInputsNameTheQuantityAndUnit) {
  try {
    splash::froude_number(2.0, 0.0);
    FAIL() << "a zero diameter was accepted";
  } catch (const splash::Error& e) {
    EXPECT_STREQ(e.what(), "grain diameter = 0 is invalid: must be finite and > 0 (m)");
  }
  EXPECT_THROW(splash::froude_number(-1.0, 1e-4), splash::Error);
  EXPECT_THROW(splash::cohesion_number(-0.07, 2650.0, 1e-4), splash::Error);
  EXPECT_THROW(splash::cohesion_number(0.07, 2650.0, 1e-4, 0.0), splash::Error);
  splash::ImpactSI si;
  si.speed = 1.0;
  si.grain_diameter = 1e-4;
  si.angle = 100.0;  // degrees passed where radians are expected
  EXPECT_THROW(splash::to_dimensionless(si), splash::Error);
}

TEST(Units, DegreesRadiansRoundTrip) {
  EXPECT_DOUBLE_EQ(splash::degrees(splash::radians(37.0)), 37.0);
  EXPECT_DOUBLE_EQ(splash::radians(180.0), std::numbers::pi);
}

}  // namespace
