// The rebound on a wet bed (laws.hpp ReboundLaw::bond_energy, docs/theory.md "Rebound on a wet bed"):
// the energy balance e^2 Fr^2 + c X = e8^2 Fr^2 it stands for, its limits (Eq. 8 far above the bond
// energy and on a dry bed, capture below it), e_z scaled with e; then a model file with the term, read
// and refused, and every path of the runtime (Bed::rebound, the bands, the events) giving it.
#include <splash/splash.hpp>

#include "refused_edits.hpp"
#include "schema_two_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <string>

namespace {

using splash::radians;

const splash::ReboundLaw wet_law{0.72, 0.40, 0.37, 0.18, 0.145};

/// The test model with a bond energy (the schema-two model has a cohesion law with Omega0 = 0.01).
std::string bonded_model(const std::string& bond = "0.145") {
  std::string text = schema_two_model();
  const std::string anchor = "B_z = 0.22\n";
  text.replace(text.find(anchor), anchor.size(), anchor + "bond_energy = " + bond + "\n");
  return text;
}

TEST(WetRebound, TheBondEnergyComesOffTheReboundsKineticEnergy) {
  // Co = 300 at Omega = 1 %: X = 300. e^2 Fr^2 (the rebound's energy) plus c X (the bonds') is the
  // energy Eq. 8 gives, to rounding.
  const double theta = radians(10.0), fr = 20.0, x = 300.0;
  const double e8 = splash::restitution_mean(wet_law, theta);
  const double e = splash::restitution_on_bed(wet_law, theta, fr, x);
  EXPECT_NEAR(e * e * fr * fr + wet_law.bond_energy * x, e8 * e8 * fr * fr, 1e-12 * e8 * e8 * fr * fr);
  EXPECT_LT(e, e8);
  // e_z keeps the rebound's direction: scaled like e.
  EXPECT_NEAR(splash::vertical_restitution_on_bed(wet_law, theta, fr, x) / splash::vertical_restitution_mean(wet_law, theta),
              e / e8, 1e-14);
}

TEST(WetRebound, Eq8FarAboveTheBondEnergyAndCaptureBelowIt) {
  const double theta = radians(40.0), x = 100.0;
  const double e8 = splash::restitution_mean(wet_law, theta);
  // c X / Fr^2 -> 0: e -> e8 as e8 - c X / (2 e8 Fr^2).
  EXPECT_NEAR(splash::restitution_on_bed(wet_law, theta, 1e4, x), e8 - wet_law.bond_energy * x / (2.0 * e8 * 1e8), 1e-12);
  // Below Fr = sqrt(c X) / e8 the impactor cannot pay the bonds: captured, e = 0 (and e_z).
  const double capture = std::sqrt(wet_law.bond_energy * x) / e8;
  EXPECT_EQ(splash::restitution_on_bed(wet_law, theta, 0.99 * capture, x), 0.0);
  EXPECT_EQ(splash::vertical_restitution_on_bed(wet_law, theta, 0.99 * capture, x), 0.0);
  EXPECT_GT(splash::restitution_on_bed(wet_law, theta, 1.01 * capture, x), 0.0);
  EXPECT_EQ(splash::restitution_on_bed(wet_law, theta, 0.0, x), 0.0);
}

TEST(WetRebound, TheLossStopsAtTheFloor) {
  // With e_floor, a grain that rebounds leaves with at least min(e8, e_floor): below the Fr where the
  // bonds' loss would take e under it, e is the floor (the capture is the rebound probability's part).
  splash::ReboundLaw floored = wet_law;
  floored.e_floor = 0.37;
  const double theta = radians(10.0), x = 1000.0;
  const double e8 = splash::restitution_mean(floored, theta);
  EXPECT_EQ(splash::restitution_on_bed(floored, theta, 10.0, x), 0.37);
  EXPECT_EQ(splash::restitution_on_bed(floored, theta, 0.0, x), 0.37);
  EXPECT_EQ(splash::restitution_on_bed(floored, theta, 60.0, x), splash::restitution_on_bed(wet_law, theta, 60.0, x));
  EXPECT_NEAR(splash::vertical_restitution_on_bed(floored, theta, 10.0, x) / splash::vertical_restitution_mean(floored, theta),
              0.37 / e8, 1e-14);
  // Where Eq. 8 itself is below the floor (a steep impact), the floor does not raise it.
  floored.e_floor = 0.9;
  EXPECT_EQ(splash::restitution_on_bed(floored, radians(90.0), 5.0, x), splash::restitution_mean(floored, radians(90.0)));
  floored.e_floor = 1.5;
  EXPECT_THROW(splash::restitution_on_bed(floored, theta, 20.0, x), splash::Error);
}

TEST(WetRebound, ADryBedAndALawWithoutBondEnergyKeepEq8ToTheBit) {
  const splash::ReboundLaw paper;  // bond_energy = 0
  for (double deg : {1.0, 10.0, 45.0, 90.0}) {
    const double theta = radians(deg);
    EXPECT_EQ(splash::restitution_on_bed(paper, theta, 30.0, 500.0), splash::restitution_mean(paper, theta));
    EXPECT_EQ(splash::restitution_on_bed(wet_law, theta, 30.0, 0.0), splash::restitution_mean(wet_law, theta));
    EXPECT_EQ(splash::vertical_restitution_on_bed(wet_law, theta, 30.0, 0.0), splash::vertical_restitution_mean(wet_law, theta));
  }
  const splash::CohesionLaw cohesion;  // Omega0 = 0.01
  EXPECT_EQ(splash::bond_covariate(cohesion, 300.0, 0.0), 0.0);
  EXPECT_EQ(splash::bond_covariate(cohesion, 0.0, 0.05), 0.0);
  EXPECT_NEAR(splash::bond_covariate(cohesion, 300.0, 0.08), 600.0, 1e-12);  // (8)^(1/3) = 2
}

TEST(WetRebound, BadArgumentsAreNamed) {
  EXPECT_THROW(splash::restitution_on_bed(wet_law, radians(10.0), -1.0, 1.0), splash::Error);
  EXPECT_THROW(splash::restitution_on_bed(wet_law, radians(10.0), 20.0, -1.0), splash::Error);
  splash::ReboundLaw negative = wet_law;
  negative.bond_energy = -0.1;
  try {
    splash::restitution_on_bed(negative, radians(10.0), 20.0, 1.0);
    ADD_FAILURE() << "a negative bond energy was taken";
  } catch (const splash::Error& e) {
    EXPECT_NE(std::string(e.what()).find("bond_energy"), std::string::npos) << e.what();
  }
}

TEST(WetRebound, AModelFileCarriesItAndTheBedGivesIt) {
  const splash::Model model = splash::Model::from_toml(bonded_model(), "bonded.toml").with_range_policy(splash::RangePolicy::extrapolate);
  EXPECT_EQ(model.rebound_law().bond_energy, 0.145);
  const double theta = radians(10.0), fr = 20.0;
  // Co = 300 at Omega = 8 %: X = 600.
  const splash::Bed wet = model.bed(300.0, 0.08);
  EXPECT_NEAR(wet.bond_covariate(), 600.0, 1e-12);
  const splash::ReboundMean r = wet.rebound(fr, theta);
  EXPECT_EQ(r.e, splash::restitution_on_bed(model.rebound_law(), theta, fr, wet.bond_covariate()));
  EXPECT_EQ(r.e_z, splash::vertical_restitution_on_bed(model.rebound_law(), theta, fr, wet.bond_covariate()));
  // A dry bed: Model::rebound's, to the bit; the batched call: the scalar's.
  const splash::Bed dry = model.bed(0.0, 0.0);
  EXPECT_EQ(dry.rebound(fr, theta).e, model.rebound(theta).e);
  const double frs[] = {15.0, 20.0, 60.0}, thetas[] = {theta, theta, theta};
  double e[3], e_z[3];
  wet.rebound(3, frs, thetas, e, e_z);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(e[i], wet.rebound(frs[i], theta).e);
    EXPECT_EQ(e_z[i], wet.rebound(frs[i], theta).e_z);
  }
  EXPECT_THROW(wet.rebound(-1.0, theta), splash::Error);
}

TEST(WetRebound, ModelFilesRefuseABadBondEnergy) {
  std::string v1 = bonded_model();
  v1.replace(v1.find("splash-model/2"), 14, "splash-model/1");
  try {
    splash::Model::from_toml(v1, "v1.toml");
    ADD_FAILURE() << "schema 1 took a bond energy";
  } catch (const splash::ModelFileError& e) {
    EXPECT_NE(std::string(e.what()).find("needs schema"), std::string::npos) << e.what();
  }
  expect_each_edit_refused(bonded_model(), {{"bond_energy = 0.145", "bond_energy = -0.1", "in [0, 1000]"},
                                            {"bond_energy = 0.145", "bond_energy = 1e5", "in [0, 1000]"},
                                            {"bond_energy = 0.145", "bond_energy = 0.145\ne_floor = 1.2", "in [0, 1]"},
                                            {"bond_energy = 0.145", "e_floor = 0.3", "needs bond_energy > 0"}});
  EXPECT_EQ(splash::Model::from_toml(bonded_model("0.145\ne_floor = 0.37"), "floor.toml").rebound_law().e_floor, 0.37);
  std::string dry = bonded_model();
  const auto cohesion = dry.find("[cohesion]");
  dry.erase(cohesion, dry.find("[range]") - cohesion);
  try {
    splash::Model::from_toml(dry, "dry.toml");
    ADD_FAILURE() << "a bond energy without a cohesion law was taken";
  } catch (const splash::ModelFileError& e) {
    EXPECT_NE(std::string(e.what()).find("needs a [cohesion] table"), std::string::npos) << e.what();
  }
}

TEST(WetRebound, TheEventsReboundWithTheBedsRestitution) {
  // The events' e is a truncated normal on [0, 1] about the bed's mean e with the model's coefficient
  // of variation (docs/distributions.md): with the bond energy, about the lower e of the bed, and the
  // drawn rebounds follow it.
  // dem2d-moist as shipped (its fitted bond energy and floor) and without the terms.
  std::ifstream in(std::string(SPLASH_MODELS_DIR) + "/dem2d-moist.toml");
  const std::string bonded((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::string text = bonded;
  for (const char* key : {"\nbond_energy = ", "\ne_floor = "}) {
    const auto line = text.find(key);
    ASSERT_NE(line, std::string::npos) << key;
    text.erase(line, text.find('\n', line + 1) - line);
  }
  const auto policy = splash::RangePolicy::extrapolate;
  const splash::Model model = splash::Model::from_toml(bonded, "bonded.toml").with_range_policy(policy);
  const splash::Bed plain = splash::Model::from_toml(text, "plain.toml").with_range_policy(policy).bed(300.0, 0.01);
  const splash::Bed wet = model.bed(300.0, 0.01);
  const double theta = radians(20.0), fr = 20.0;
  const double e = wet.rebound(fr, theta).e;
  ASSERT_LT(e, 0.9 * plain.rebound(fr, theta).e);  // X = 300 at Fr = 20: a quarter of the rebound's energy goes to the bonds
  const double cv = model.event_laws()->e_cv;
  EXPECT_NEAR(wet.moments(fr, theta).e.mean, splash::mean(splash::TruncatedNormal{e, cv * e, 0.0, 1.0}), 1e-9);
  splash::Generator g(11);
  double sum = 0.0, squares = 0.0;
  int rebounds = 0;
  for (int i = 0; i < 20000; ++i) {
    const splash::SplashEvent ev = wet.sample(fr, theta, g);
    if (!ev.rebound) continue;
    sum += ev.e;
    squares += ev.e * ev.e;
    ++rebounds;
  }
  ASSERT_GT(rebounds, 1000);
  const double mean = sum / rebounds, sd = std::sqrt(squares / rebounds - mean * mean);
  EXPECT_LT(std::abs(mean - wet.moments(fr, theta).e.mean), 5.0 * sd / std::sqrt(rebounds));
}

}  // namespace
