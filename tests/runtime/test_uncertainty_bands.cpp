// Model::uncertainty_bands (docs/theory.md, "Two bands"): the mean band's parameter part against the
// covariance by sampling (parameters drawn from it, the means' sd over the draws), its packing parts
// against their definitions, and the model file's [uncertainty.band] refused where it is not one.
#include <splash/splash.hpp>

#include "schema_two_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace {

using splash::radians;

// A wet model of schema 2 whose band's covariance couples the rebound's A and B and the ejecta's
// ln Fr_c0, ln alpha and the cohesion's ln beta_N0 (correlations -0.5, 0.6, -0.3); spreads as given.
std::string model_text(const std::string& spreads) {
  return schema_two_model(R"(
[uncertainty.band]
packings = 3
coordinates = ["rebound.A", "rebound.B", "ln ejecta.Fr_c0", "ln ejecta.alpha", "ln cohesion.beta_N0"]
covariance = [
  [1.0e-4, -0.5e-4, 0.0, 0.0, 0.0],
  [-0.5e-4, 1.0e-4, 0.0, 0.0, 0.0],
  [0.0, 0.0, 4.0e-4, 1.2e-4, 0.0],
  [0.0, 0.0, 1.2e-4, 1.0e-4, -0.3e-4],
  [0.0, 0.0, 0.0, -0.3e-4, 1.0e-4]]
)" + spreads);
}

const std::string no_spread = "n_ej_spread_relative = 0.0\nn_ej_spread_poisson = 0.0\ne_spread = 0.0\ne_z_spread = 0.0\n";

/// Cholesky factor of a small covariance (row-major n x n), lower triangle.
std::vector<double> cholesky(const std::vector<double>& c, std::size_t n) {
  std::vector<double> l(n * n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j <= i; ++j) {
      double s = c[i * n + j];
      for (std::size_t k = 0; k < j; ++k) s -= l[i * n + k] * l[j * n + k];
      l[i * n + j] = i == j ? std::sqrt(s) : s / l[j * n + j];
    }
  }
  return l;
}

TEST(UncertaintyBands, MeanBandIsTheCovarianceSampled) {
  const auto model = splash::Model::from_toml(model_text(no_spread), "banded.toml");
  ASSERT_TRUE(model.has_uncertainty_bands());
  const std::vector<double> cov{1.0e-4, -0.5e-4, 0, 0, 0, -0.5e-4, 1.0e-4, 0, 0, 0, 0, 0, 4.0e-4, 1.2e-4, 0,
                                0, 0, 1.2e-4, 1.0e-4, -0.3e-4, 0, 0, 0, -0.3e-4, 1.0e-4};
  const std::vector<double> l = cholesky(cov, 5);
  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal;
  const splash::ReboundLaw rebound0 = model.rebound_law();
  const splash::EjectaLaw ejecta0 = model.ejecta_law();
  const splash::CohesionLaw cohesion0 = *model.cohesion_law();
  struct Point {
    double fr, theta_deg, co, omega;
  };
  // Near the onset, far above it, steep, very cohesive, and without bridges (N0's beta does not enter).
  for (const Point& x : {Point{20, 10, 1, 0.01}, Point{100, 10, 10, 0.01}, Point{60, 50, 300, 0.05}, Point{40, 30, 0, 0}}) {
    const double theta = radians(x.theta_deg);
    constexpr int draws = 40000;
    double s_n = 0, ss_n = 0, s_e = 0, ss_e = 0;
    for (int k = 0; k < draws; ++k) {
      double u[5], d[5] = {0, 0, 0, 0, 0};
      for (double& ui : u) ui = normal(rng);
      for (int i = 0; i < 5; ++i) {
        for (int j = 0; j <= i; ++j) d[i] += l[i * 5 + j] * u[j];
      }
      splash::ReboundLaw rebound = rebound0;
      splash::EjectaLaw ejecta = ejecta0;
      splash::CohesionLaw cohesion = cohesion0;
      rebound.A += d[0];
      rebound.B += d[1];
      ejecta.fr_c0 *= std::exp(d[2]);
      ejecta.alpha *= std::exp(d[3]);
      cohesion.beta_n0 *= std::exp(d[4]);
      // The means through laws.hpp's functions, as a host would compose them.
      const double e = splash::restitution_mean(rebound, theta);
      const splash::CohesionFactors f = splash::cohesion_factors(cohesion, x.co, x.omega);
      const double fr_c = splash::threshold_at_restitution(ejecta, ejecta.fr_c0 * f.fr_c_factor, e);
      const double n = splash::ejecta_mean(ejecta, splash::ejecta_slope_cohesionless(ejecta, e) * f.n0_factor, x.fr, fr_c);
      s_n += n;
      ss_n += n * n;
      s_e += e;
      ss_e += e * e;
    }
    const double sd_n = std::sqrt(ss_n / draws - (s_n / draws) * (s_n / draws));
    const double sd_e = std::sqrt(ss_e / draws - (s_e / draws) * (s_e / draws));
    const splash::UncertaintyBands b = model.uncertainty_bands(x.fr, theta, x.co, x.omega);
    // 40,000 draws estimate an sd to 0.4 %; the law is near linear over the covariance's width.
    EXPECT_NEAR(b.n_ej_mean_sd / sd_n, 1.0, 0.02) << x.fr << " " << x.theta_deg << " " << x.co;
    EXPECT_NEAR(b.e_mean_sd / sd_e, 1.0, 0.02) << x.theta_deg;
    EXPECT_EQ(b.n_ej_bed_sd, b.n_ej_mean_sd);  // no spread: one bed is the mean
    EXPECT_DOUBLE_EQ(b.n_ej, model.ejecta(x.fr, theta, x.co, x.omega).n_ej);
    EXPECT_EQ(b.e_z_mean_sd, 0.0);  // A_z, B_z not in the covariance
  }
}

TEST(UncertaintyBands, PackingSpreadEntersBothBands) {
  const std::string spreads = "n_ej_spread_relative = 0.1\nn_ej_spread_poisson = 0.05\ne_spread = 0.04\ne_z_spread = 0.12\n";
  const auto with = splash::Model::from_toml(model_text(spreads), "spread.toml");
  const auto without = splash::Model::from_toml(model_text(no_spread), "none.toml");
  const double theta = radians(20.0);
  const splash::UncertaintyBands a = with.uncertainty_bands(50.0, theta, 10.0, 0.01);
  const splash::UncertaintyBands p = without.uncertainty_bands(50.0, theta, 10.0, 0.01);
  const double spread_n = 0.05 * a.n_ej + 0.01 * a.n_ej * a.n_ej;
  // The mean band: the parameters', and the spread over the root of the 3 packings; the bed band adds
  // the spread itself.
  EXPECT_NEAR(a.n_ej_mean_sd * a.n_ej_mean_sd, p.n_ej_mean_sd * p.n_ej_mean_sd + spread_n / 3.0, 1e-12);
  EXPECT_NEAR(a.n_ej_bed_sd * a.n_ej_bed_sd, a.n_ej_mean_sd * a.n_ej_mean_sd + spread_n, 1e-12);
  EXPECT_NEAR(a.e_bed_sd * a.e_bed_sd, p.e_mean_sd * p.e_mean_sd + 0.04 * 0.04 * (1.0 + 1.0 / 3.0), 1e-14);
  EXPECT_NEAR(a.e_z_bed_sd, 0.12 * std::sqrt(1.0 + 1.0 / 3.0), 1e-14);
  // A model without a band says so.
  try {
    splash::Model::builtin("ralaiarisoa2022").uncertainty_bands(50.0, theta, 10.0, 0.01);
    FAIL();
  } catch (const splash::Error& e) {
    EXPECT_NE(std::string(e.what()).find("states no uncertainty bands"), std::string::npos) << e.what();
  }
}

std::string load_error(const std::string& text) {
  try {
    splash::Model::from_toml(text, "band.toml");
  } catch (const splash::ModelFileError& e) {
    return e.what();
  }
  return "";
}

std::string edited(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(UncertaintyBands, TheLawsMisfitEntersTheMeanBand) {
  // docs/theory.md, "Two bands": the misfit (how far the mean over packings strays from the law) adds
  // its variance to the mean band, and through it to the bed band, with nothing divided by K.
  const std::string misfit = "n_ej_misfit_relative = 0.2\nn_ej_misfit_poisson = 0.03\ne_misfit = 0.05\ne_z_misfit = 0.1\n";
  const auto with = splash::Model::from_toml(model_text(no_spread + misfit), "misfit.toml");
  const auto without = splash::Model::from_toml(model_text(no_spread), "none.toml");
  const double theta = radians(20.0);
  const splash::UncertaintyBands a = with.uncertainty_bands(50.0, theta, 10.0, 0.01);
  const splash::UncertaintyBands p = without.uncertainty_bands(50.0, theta, 10.0, 0.01);
  const double misfit_n = 0.03 * a.n_ej + 0.04 * a.n_ej * a.n_ej;
  EXPECT_NEAR(a.n_ej_mean_sd * a.n_ej_mean_sd, p.n_ej_mean_sd * p.n_ej_mean_sd + misfit_n, 1e-12);
  EXPECT_NEAR(a.n_ej_bed_sd * a.n_ej_bed_sd, a.n_ej_mean_sd * a.n_ej_mean_sd + (p.n_ej_bed_sd * p.n_ej_bed_sd - p.n_ej_mean_sd * p.n_ej_mean_sd), 1e-12);
  EXPECT_NEAR(a.e_mean_sd * a.e_mean_sd, p.e_mean_sd * p.e_mean_sd + 0.05 * 0.05, 1e-14);
  EXPECT_NEAR(a.e_z_mean_sd * a.e_z_mean_sd, p.e_z_mean_sd * p.e_z_mean_sd + 0.01, 1e-14);
  EXPECT_NE(load_error(model_text(no_spread + "e_misfit = -0.1\n")).find("in [0, 1000]"), std::string::npos);
}

TEST(UncertaintyBands, ABandThatIsNotOneIsRefused) {
  const std::string good = model_text(no_spread);
  EXPECT_EQ(load_error(good), "");
  EXPECT_NE(load_error(edited(good, "[-0.5e-4, 1.0e-4", "[-0.4e-4, 1.0e-4")).find("are not symmetric"), std::string::npos);
  EXPECT_NE(load_error(edited(good, "\"ln cohesion.beta_N0\"", "\"ln cohesion.beta\"")).find("not a parameter of this model's laws: \"ln cohesion.beta\""),
            std::string::npos);
  EXPECT_NE(load_error(edited(good, "[1.0e-4, -0.5e-4", "[-1.0e-4, -0.5e-4")).find("a variance is < 0"), std::string::npos);
  EXPECT_NE(load_error(edited(good, "packings = 3", "packings = 2.5")).find("a whole number >= 1"), std::string::npos);
  // A band is a term of schema 2: in a version-1 file of the paper's laws it is refused.
  std::string v1 = edited(edited(edited(good, "splash-model/2", "splash-model/1"), "onset_width = 0.58\nthreshold_angle_exponent = 1.0\n", ""),
                          "form = \"smooth_power_laws\"\n", "");
  EXPECT_NE(load_error(v1).find("uncertainty.band: needs schema = \"splash-model/2\""), std::string::npos) << load_error(v1);
}

}  // namespace
