// The terms of schema splash-model/2 (laws.hpp, docs/theory.md "Smooth onset and angle-dependent
// threshold"): the smooth onset against its limits (the hinge of Eq. 10 as w -> 0, 0 at Fr = 0, the
// line far above the threshold), the threshold on the energy the bed takes, and the smooth cohesion
// form against the paper's power laws far from their breaks; then a model of that schema evaluated
// the same way by every path.
#include <splash/splash.hpp>

#include "schema_two_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <utility>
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

TEST(BondsThreshold, ItsOwnAngleExponentAndAnOnsetThatCohesionDoesNotWiden) {
  // EjectaLaw: Fr_c = Fr_c0 [(1 - e^2)^-gamma + (f - 1) (1 - e^2)^(kappa - gamma)], computed here by
  // hand at Fr_c0 = 10, gamma = 1, kappa = 2.5 on a bed of f = 4.
  splash::EjectaLaw law = onset(0.5, 1.0);
  law.fr_c0 = 10.0;
  law.cohesive_threshold_angle_shift = 2.5;
  splash::CohesionFactors bed;
  bed.fr_c_factor = 4.0;
  bed.n0_factor = 0.3;
  for (double e : {0.3, 0.6, 0.8}) {
    const double energy = 1.0 - e * e;
    EXPECT_NEAR(splash::threshold_on_bed(law, bed, e), 10.0 * (1.0 / energy + 3.0 * std::pow(energy, 1.5)), 1e-12) << e;
  }
  // kappa > gamma: the bonds' part rises as impacts steepen (e falls), so on this bed the threshold of
  // a steep impact (e = 0.3) lies above a grazing one's (e = 0.8), unlike the cohesionless threshold.
  EXPECT_GT(splash::threshold_on_bed(law, bed, 0.3), splash::threshold_on_bed(law, bed, 0.8));
  EXPECT_LT(splash::threshold_at_restitution(law, 10.0, 0.3), splash::threshold_at_restitution(law, 10.0, 0.8));
  // kappa = 0 or a cohesionless bed: Fr_c0 f (1 - e^2)^-gamma, to the bit.
  splash::EjectaLaw plain = law;
  plain.cohesive_threshold_angle_shift = 0.0;
  EXPECT_EQ(splash::threshold_on_bed(plain, bed, 0.6), splash::threshold_at_restitution(plain, 40.0, 0.6));
  EXPECT_EQ(splash::threshold_on_bed(law, splash::CohesionFactors{}, 0.6), splash::threshold_at_restitution(law, 10.0, 0.6));

  // The onset: N0 s [softplus((Fr - Fr_c) / s) - softplus(-Fr_c / s)], s = w times the threshold, or
  // times the cohesionless threshold Fr_c0 (1 - e^2)^-gamma (OnsetScale::cohesionless_threshold).
  const double e = 0.6, energy = 1.0 - e * e, fr_c = splash::threshold_on_bed(law, bed, e), n0 = 0.7 * energy * 0.3;
  law.alpha = 0.7;
  for (const auto scale : {splash::OnsetScale::threshold, splash::OnsetScale::cohesionless_threshold}) {
    law.onset_scale = scale;
    const double s = 0.5 * (scale == splash::OnsetScale::threshold ? fr_c : 10.0 / energy);
    for (double fr : {5.0, 30.0, 60.0, 90.0}) {
      const double expected = n0 * s * (softplus((fr - fr_c) / s) - softplus(-fr_c / s));
      EXPECT_NEAR(splash::ejecta_mean_on_bed(law, bed, e, fr), expected, 1e-12 * (1.0 + expected)) << fr;
    }
  }
  // Half-way to the threshold of a bed f = 10 times the cohesionless one, the onset as wide as the
  // threshold still ejects a grain and more where one as wide as the cohesionless threshold has none.
  bed.fr_c_factor = 10.0;
  plain.alpha = 0.7;
  plain.onset_scale = splash::OnsetScale::threshold;
  const double half = 0.5 * splash::threshold_on_bed(plain, bed, e);
  EXPECT_GT(splash::ejecta_mean_on_bed(plain, {10.0, 1.0, true}, e, half), 1.0);
  plain.onset_scale = splash::OnsetScale::cohesionless_threshold;
  EXPECT_LT(splash::ejecta_mean_on_bed(plain, {10.0, 1.0, true}, e, half), 1e-3);
}

TEST(BondsThreshold, BadTermsNameTheArgument) {
  splash::EjectaLaw law = onset(0.5, 1.0);
  const auto message = [](auto call) {
    try {
      call();
    } catch (const splash::Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  law.cohesive_threshold_angle_shift = std::nan("");
  EXPECT_NE(message([&] { splash::threshold_on_bed(law, {}, 0.5); }).find("cohesive_threshold_angle_shift"), std::string::npos);
  law.cohesive_threshold_angle_shift = 1.0;
  EXPECT_NE(message([&] { splash::threshold_on_bed(law, {0.5, 1.0, true}, 0.5); }).find("fr_c_factor"), std::string::npos);
  EXPECT_NE(message([&] { splash::ejecta_mean_on_bed(law, {2.0, 1.5, true}, 0.5, 30.0); }).find("n0_factor"), std::string::npos);
  law.onset_scale = static_cast<splash::OnsetScale>(7);
  EXPECT_NE(message([&] { splash::ejecta_mean_on_bed(law, {}, 0.5, 30.0); }).find("onset_scale"), std::string::npos);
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


/// The law at an impact of mean restitution e and Froude number fr on a bed of factors f, by the
/// functions of laws.hpp: {N_ej, its threshold}.
using LawsHppEjecta = std::function<std::pair<double, double>(const splash::CohesionFactors& f, double e, double fr)>;

/// Bed::ejecta one by one and batched and Model::ejecta on the bed (co, omega) give `expected` at
/// impacts from Fr = 12 to 110 and 10 to 60 deg; f is the model's cohesion law's factors there.
void expect_every_path_gives(const splash::Model& model, double co, double omega, const LawsHppEjecta& expected) {
  const splash::Bed bed = model.bed(co, omega);
  const std::vector<double> fr{12.0, 20.0, 35.0, 60.0, 110.0}, theta{radians(10), radians(25), radians(40), radians(55), radians(60)};
  std::vector<double> batched(fr.size());
  bed.ejecta(fr.size(), fr.data(), theta.data(), batched.data());
  const splash::CohesionFactors f = splash::cohesion_factors(smooth_cohesion(), co, omega);
  for (std::size_t i = 0; i < fr.size(); ++i) {
    const auto [n_ej, fr_c] = expected(f, splash::restitution_mean(model.rebound_law(), theta[i]), fr[i]);
    const splash::EjectaMean one = bed.ejecta(fr[i], theta[i]);
    EXPECT_DOUBLE_EQ(one.n_ej, n_ej) << i;
    EXPECT_DOUBLE_EQ(one.fr_c, fr_c) << i;
    EXPECT_DOUBLE_EQ(batched[i], n_ej) << i;
    EXPECT_DOUBLE_EQ(model.ejecta(fr[i], theta[i], co, omega).n_ej, n_ej) << i;
  }
}

TEST(SchemaTwoModel, EveryPathGivesTheLawsOfLawsHpp) {
  const auto model = splash::Model::from_toml(schema_two_model(), "smooth.toml");
  const splash::EjectaLaw law = model.ejecta_law();
  expect_every_path_gives(model, 30.0, 0.02, [&](const splash::CohesionFactors& f, double e, double fr) {
    const double fr_c = splash::threshold_at_restitution(law, 16.0 * f.fr_c_factor, e);
    return std::pair{splash::ejecta_mean(law, splash::ejecta_slope_cohesionless(law, e) * f.n0_factor, fr, fr_c), fr_c};
  });
  // The threshold falls as impacts steepen (e falls, the bed takes more energy): lower at 60 deg than 10.
  const splash::Bed bed = model.bed(30.0, 0.02);
  EXPECT_LT(bed.ejecta(40.0, radians(60)).fr_c, bed.ejecta(40.0, radians(10)).fr_c);
}

/// The schema-2 model with the bonds' threshold angle shift and the onset of the cohesionless width.
std::string bonds_threshold_model() {
  std::string text = schema_two_model();
  const std::string key = "threshold_angle_exponent = 1.0\n";
  return text.replace(text.find(key), key.size(), key + "cohesive_threshold_angle_shift = 2.5\nonset_scale = \"cohesionless_threshold\"\n");
}

TEST(SchemaTwoModel, TheBondsThresholdTermsGiveTheLawsOfLawsHppOnEveryPath) {
  const auto model = splash::Model::from_toml(bonds_threshold_model(), "bonds.toml");
  const splash::EjectaLaw law = model.ejecta_law();
  EXPECT_EQ(law.cohesive_threshold_angle_shift, 2.5);
  EXPECT_EQ(law.onset_scale, splash::OnsetScale::cohesionless_threshold);
  expect_every_path_gives(model, 300.0, 0.01, [&](const splash::CohesionFactors& f, double e, double fr) {
    return std::pair{splash::ejecta_mean_on_bed(law, f, e, fr), splash::threshold_on_bed(law, f, e)};
  });
}

TEST(SchemaTwoModel, TheBondsThresholdTermsAreCheckedWhereTheFileGivesThem) {
  const auto error_of = [](const std::string& text) {
    try {
      splash::Model::from_toml(text, "bad.toml");
    } catch (const splash::ModelFileError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const auto edited = [](std::string text, const std::string& from, const std::string& to) {
    return text.replace(text.find(from), from.size(), to);
  };
  const std::string good = bonds_threshold_model();
  EXPECT_NE(error_of(edited(good, "\"cohesionless_threshold\"", "\"dry\"")).find("unknown onset scale \"dry\""), std::string::npos);
  EXPECT_NE(error_of(edited(good, "shift = 2.5", "shift = 200.0")).find("in [-100, 100]"), std::string::npos);
  const std::string dry = good.substr(0, good.find("[cohesion]")) + good.substr(good.find("[range]"));
  EXPECT_NE(error_of(dry).find("ejecta.cohesive_threshold_angle_shift: the bonds' part of the threshold needs a [cohesion] table"),
            std::string::npos)
      << error_of(dry);
  EXPECT_NE(error_of(edited(good, "splash-model/2", "splash-model/1")).find("needs schema"), std::string::npos);
}

}  // namespace
