// Model and Bed: the built-in models, batched against scalar evaluation, the range policies, and the
// Beladjine et al. (2007) model against its published laws.
#include <splash/splash.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <set>
#include <thread>
#include <vector>

namespace {

using splash::radians;

TEST(Model, DefaultIsThePaper) {
  const splash::Model m = splash::Model::builtin();
  EXPECT_EQ(m.name(), "ralaiarisoa2022");
  EXPECT_EQ(m.origin(), "builtin:ralaiarisoa2022");
  EXPECT_EQ(m.source().doi, "10.1103/PhysRevE.105.054902");
  EXPECT_EQ(m.rebound_law().A, 0.87);
  EXPECT_EQ(m.rebound_law().B, 0.72);
  EXPECT_EQ(m.rebound_law().A_z, 0.30);
  EXPECT_EQ(m.rebound_law().B_z, 0.15);
  EXPECT_EQ(m.ejecta_law().fr_c0, 12.0);
  EXPECT_EQ(m.ejecta_law().alpha, 0.61);
  ASSERT_TRUE(m.cohesion_law().has_value());
  EXPECT_EQ(m.cohesion_law()->co_c0, 5.0);
  EXPECT_EQ(m.cohesion_law()->beta_frc, 0.4);
  EXPECT_EQ(m.cohesion_law()->delta_n0, 0.125);
}

TEST(Model, Fig10CheckValue) {
  // Co = 10, Omega = 5 %, theta = 10 deg: Fr_c = 19.36, N0 = 0.1682 by Eq. 25 (PHYSICS.md); at Fr = 60,
  // N_ej = 0.16823680268058877 (60 - 19.362636609178416) = 6.8367000862410325.
  const splash::EjectaMean ej = splash::Model::builtin().ejecta(60.0, radians(10.0), 10.0, 0.05);
  EXPECT_EQ(ej.regime, splash::Regime::cohesive);
  EXPECT_NEAR(ej.fr_c, 19.362636609178416, 1e-12);
  EXPECT_NEAR(ej.n0, 0.16823680268058877, 1e-13);
  EXPECT_NEAR(ej.n_ej, 6.8367000862410325, 1e-11);
  EXPECT_NEAR(ej.fr_star, 60.0 / 1.6135530507648680, 1e-10);
}

TEST(Model, DryBedUsesEqs10And11) {
  const splash::EjectaMean ej = splash::Model::builtin().ejecta(52.0, radians(10.0), 0.0, 0.0);
  EXPECT_EQ(ej.regime, splash::Regime::cohesionless);
  EXPECT_EQ(ej.fr_c, 12.0);
  EXPECT_NEAR(ej.n_ej, 0.2714590062161911 * 40.0, 1e-12);
  EXPECT_EQ(ej.fr_star, 52.0);
}

TEST(Model, BelowCriticalCohesionTheDryLawHolds) {
  // Co = 1 < Co_c(1 %) = 5: Fig. 6, Fr_c unchanged at 12.
  const auto m = splash::Model::builtin();
  const auto wet = m.ejecta(40.0, radians(30.0), 1.0, 0.01);
  const auto dry = m.ejecta(40.0, radians(30.0), 0.0, 0.0);
  EXPECT_EQ(wet.regime, splash::Regime::cohesionless);
  EXPECT_EQ(wet.n_ej, dry.n_ej);
}

TEST(Model, BatchedEqualsScalarBitForBit) {
  const auto m = splash::Model::builtin();
  std::vector<double> fr, theta, co, omega;
  for (int i = 0; i < 200; ++i) {
    fr.push_back(5.0 + 0.55 * i);
    theta.push_back(radians(10.0 + 0.4 * i));
    co.push_back(i % 3 == 0 ? 0.0 : 0.5 * i);
    omega.push_back(i % 5 == 0 ? 0.0 : 0.0004 * i);
  }
  std::vector<double> by_impact(fr.size()), by_bed(fr.size());
  m.ejecta(fr.size(), fr.data(), theta.data(), co.data(), omega.data(), by_impact.data());
  const splash::Bed bed = m.bed(20.0, 0.02);
  bed.ejecta(fr.size(), fr.data(), theta.data(), by_bed.data());
  for (std::size_t i = 0; i < fr.size(); ++i) {
    EXPECT_EQ(by_impact[i], m.ejecta(fr[i], theta[i], co[i], omega[i]).n_ej) << "impact " << i;
    EXPECT_EQ(by_bed[i], m.ejecta(fr[i], theta[i], 20.0, 0.02).n_ej) << "impact " << i;
  }
  std::vector<double> e(theta.size()), e_z(theta.size());
  m.rebound(theta.size(), theta.data(), e.data(), e_z.data());
  EXPECT_EQ(e[17], m.rebound(theta[17]).e);
  EXPECT_EQ(e_z[17], m.rebound(theta[17]).e_z);
}

TEST(Model, BatchedErrorNamesTheElement) {
  const auto bed = splash::Model::builtin().bed(0.0, 0.0);
  std::vector<double> fr{20.0, 30.0, -4.0, 50.0}, theta(4, radians(20.0)), out(4);
  try {
    bed.ejecta(4, fr.data(), theta.data(), out.data());
    FAIL() << "a negative Froude number was accepted";
  } catch (const splash::Error& e) {
    EXPECT_STREQ(e.what(), "Fr[2] = -4 is invalid: the impact Froude number must be in [0, 1e4]");
  }
  fr[2] = 40.0;
  theta[3] = std::nan("");
  EXPECT_THROW(bed.ejecta(4, fr.data(), theta.data(), out.data()), splash::Error);
}

TEST(Model, RangePolicyError) {
  const auto m = splash::Model::builtin().with_range_policy(splash::RangePolicy::error);
  EXPECT_EQ(m.range_policy(), splash::RangePolicy::error);
  EXPECT_EQ(splash::Model::builtin().range_policy(), splash::RangePolicy::warn_once);  // the default
  try {
    m.ejecta(60.0, radians(10.0), 2000.0, 0.01);
    FAIL() << "Co = 2000 outside [0, 1000] accepted under policy error";
  } catch (const splash::OutOfRangeError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("Co = 2000 is outside the calibrated range [0, 1000] of model 'ralaiarisoa2022'"),
              std::string::npos) << msg;
  }
  EXPECT_THROW(m.rebound(radians(5.0)), splash::OutOfRangeError);  // calibrated from 10 deg
  EXPECT_NO_THROW(m.rebound(radians(10.0)));                      // the range's own end
  EXPECT_NO_THROW(m.ejecta(120.0, radians(90.0), 1000.0, 0.1));
}

TEST(Model, RangePolicyWarnOnceThenSilent) {
  const auto m = splash::Model::builtin().with_range_policy(splash::RangePolicy::warn_once);
  testing::internal::CaptureStderr();
  const double first = m.ejecta(150.0, radians(10.0), 0.0, 0.0).n_ej;
  m.ejecta(160.0, radians(10.0), 0.0, 0.0);
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NEAR(first, 0.2714590062161911 * 138.0, 1e-12);  // extrapolated linearly
  EXPECT_NE(err.find("Fr = 150 is outside the calibrated range [0, 120]"), std::string::npos) << err;
  EXPECT_EQ(err.find("Fr = 160"), std::string::npos) << "warned twice: " << err;
}

TEST(Model, RangePolicyExtrapolateIsSilent) {
  const auto m = splash::Model::builtin().with_range_policy(splash::RangePolicy::extrapolate);
  testing::internal::CaptureStderr();
  m.ejecta(150.0, radians(5.0), 5000.0, 0.2);
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
}

TEST(Model, ImpossibleInputsAreErrorsUnderEveryPolicy) {
  const auto m = splash::Model::builtin().with_range_policy(splash::RangePolicy::extrapolate);
  EXPECT_THROW(m.ejecta(-1.0, radians(10.0), 0.0, 0.0), splash::Error);
  EXPECT_THROW(m.ejecta(20.0, radians(91.0), 0.0, 0.0), splash::Error);
  EXPECT_THROW(m.ejecta(20.0, radians(10.0), -1.0, 0.0), splash::Error);
  EXPECT_THROW(m.ejecta(20.0, radians(10.0), 1.0, 1.0), splash::Error);
  EXPECT_THROW(m.bed(std::nan(""), 0.0), splash::Error);
}

TEST(Model, Beladjine2007PublishedLaws) {
  // 3D experiments: e = 0.87 - 0.72 sin(theta), e_z = 0.30/sin(theta) - 0.15, Fr_c = 40, alpha = 0.32.
  const auto m = splash::Model::builtin("beladjine2007");
  EXPECT_EQ(m.source().kind, "experiment");
  EXPECT_FALSE(m.cohesion_law().has_value());
  const auto r = m.rebound(radians(40.0));
  EXPECT_NEAR(r.e, 0.87 - 0.72 * std::sin(radians(40.0)), 1e-15);
  EXPECT_NEAR(r.e_z, 0.30 / std::sin(radians(40.0)) - 0.15, 1e-15);
  // Fr = 60 at 40 deg: N_ej = 0.32 (1 - 0.40719292102569177^2) (60 - 40) = 5.338841120426014
  const auto ej = m.ejecta(60.0, radians(40.0), 0.0, 0.0);
  EXPECT_EQ(ej.fr_c, 40.0);
  EXPECT_NEAR(ej.n_ej, 5.338841120426014, 1e-12);
  EXPECT_EQ(m.ejecta(39.0, radians(40.0), 0.0, 0.0).n_ej, 0.0);  // below the 3D threshold
}

TEST(Model, ModelWithoutCohesionLawIgnoresCohesionWhenExtrapolating) {
  const auto m = splash::Model::builtin("beladjine2007").with_range_policy(splash::RangePolicy::error);
  EXPECT_THROW(m.bed(10.0, 0.01), splash::OutOfRangeError);
  const auto x = m.with_range_policy(splash::RangePolicy::extrapolate);
  EXPECT_EQ(x.ejecta(60.0, radians(40.0), 10.0, 0.01).n_ej, x.ejecta(60.0, radians(40.0), 0.0, 0.0).n_ej);
}

TEST(Model, UnknownBuiltinNameListsTheKnownOnes) {
  try {
    splash::Model::builtin("nosuch");
    FAIL();
  } catch (const splash::UnknownModelError& e) {
    EXPECT_NE(std::string(e.what()).find("built-in models: beladjine2007, "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("ralaiarisoa2022"), std::string::npos) << e.what();
  }
}

TEST(Model, EveryShippedFileLoadsAndIsBuiltIn) {
  std::set<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(SPLASH_MODELS_DIR)) {
    if (entry.path().extension() != ".toml") continue;
    const auto m = splash::Model::from_file(entry.path().string());
    EXPECT_EQ(m.name(), entry.path().stem().string()) << "a model's name must match its file name";
    files.insert(m.name());
    const auto b = splash::Model::builtin(m.name());
    EXPECT_EQ(b.ejecta_law().alpha, m.ejecta_law().alpha);
    EXPECT_EQ(b.range().fr.hi, m.range().fr.hi);
  }
  const auto names = splash::Model::builtin_names();
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()), files);
  EXPECT_GE(files.size(), 2u);
}

TEST(Model, LoadTellsPathsFromNames) {
  EXPECT_EQ(splash::Model::load("beladjine2007").origin(), "builtin:beladjine2007");
  const std::string path = std::string(SPLASH_MODELS_DIR) + "/beladjine2007.toml";
  EXPECT_EQ(splash::Model::load(path).origin(), path);
  EXPECT_THROW(splash::Model::load("./missing.toml"), splash::ModelFileError);
}

TEST(Model, ConcurrentEvaluationAgrees) {
  const auto bed = splash::Model::builtin().bed(50.0, 0.02);
  std::vector<double> fr(10000), theta(10000);
  for (std::size_t i = 0; i < fr.size(); ++i) {
    fr[i] = 10.0 + 0.01 * static_cast<double>(i);
    theta[i] = radians(10.0 + 0.008 * static_cast<double>(i));
  }
  std::vector<double> a(fr.size()), b(fr.size());
  std::thread t([&] { bed.ejecta(fr.size(), fr.data(), theta.data(), a.data()); });
  bed.ejecta(fr.size(), fr.data(), theta.data(), b.data());
  t.join();
  EXPECT_EQ(a, b);
}

}  // namespace
