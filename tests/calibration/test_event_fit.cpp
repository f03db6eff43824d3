// The distribution fits (calibration/fit/event_fit.hpp) recover the families they are fitted to:
// impacts drawn by the runtime's own sampler from a known [distributions] are fitted, and every
// parameter must come back within 4 of its standard errors (about 30 parameters per fit: a 4-sigma
// miss by chance has odds of 1 in 500 per fit), the count family chosen right by AIC.
#include "fit/event_fit.hpp"
#include "fit/least_squares.hpp"  // FitError

#include <splash/model.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace {

constexpr double deg = std::numbers::pi / 180.0;

/// `rise` (d) is the ejecta's rise cut (none if 0).
std::string model_text(const std::string& count, double rise = 0.0) {
  const std::string rise_line = rise > 0.0 ? "\nrise = " + std::to_string(rise) : "";
  return R"(schema = "splash-model/1"
name = "fit-truth"
[source]
kind = "calibration"
citation = "test"
[rebound]
A = 0.8
B = 0.5
A_z = 0.35
B_z = 0.15
[ejecta]
Fr_c0 = 12.0
alpha = 0.6
[cohesion]
Co_c0 = 5.0
Omega0 = 0.01
beta_Frc = 0.2
beta_N0 = 0.2
delta_Frc = 0.0
delta_N0 = 0.0
[distributions.rebound]
probability_logit = [-1.0, 1.5, -2.0, -0.5]
e_cv = 0.3
angle_deg = [20.0, 4.0, 40.0, 3.0]
angle_sd_deg = 25.0
e_angle_correlation = -0.7
[distributions.ejecta]
)" + count + R"(
ln_speed = [0.8, 0.1, -0.2, 0.3]
ln_speed_sd = 0.45
angle_deg = [50.0, 5.0, 15.0, -4.0]
angle_sd_deg = 25.0
speed_angle_correlation = -0.3)" + rise_line + R"(
[range]
Fr = [5.0, 120.0]
theta_deg = [5.0, 90.0]
Co = [0.0, 1000.0]
Omega = [0.0, 0.1]
)";
}

/// Impacts on three beds over a grid of angles and Froude numbers, drawn from `model`.
std::vector<results::ImpactRecord> draw_impacts(const splash::Model& model, int repeats, std::uint64_t seed) {
  splash::Generator g(seed);
  std::vector<results::ImpactRecord> out;
  const std::pair<double, double> beds[] = {{0.0, 0.0}, {10.0, 0.01}, {100.0, 0.01}};
  for (const auto& [co, omega] : beds) {
    const splash::Bed bed = model.bed(co, omega);
    for (double theta : {10.0, 20.0, 40.0, 60.0, 90.0}) {
      for (double fr : {5.0, 10.0, 30.0, 60.0, 100.0}) {
        for (int i = 0; i < repeats; ++i) {
          results::ImpactRecord r = fit::record_of_event(bed.sample(fr, theta * deg, g), fr, theta, co, omega);
          r.id = static_cast<std::int64_t>(out.size());
          out.push_back(std::move(r));
        }
      }
    }
  }
  return out;
}

void expect_within(double fitted, double se, double truth, const char* what) {
  EXPECT_LT(std::abs(fitted - truth), 4.0 * se) << what << ": fitted " << fitted << " +- " << se << ", truth " << truth;
  EXPECT_GT(se, 0.0) << what;
}

void expect_predictor(const splash::LinearPredictor& p, const std::array<double, 4>& se,
                      const splash::LinearPredictor& truth, const char* what) {
  SCOPED_TRACE(what);
  expect_within(p.c0, se[0], truth.c0, "c0");
  expect_within(p.c_ln_fr, se[1], truth.c_ln_fr, "c_ln_fr");
  expect_within(p.c_sin, se[2], truth.c_sin, "c_sin");
  expect_within(p.c_cohesion, se[3], truth.c_cohesion, "c_cohesion");
}

void expect_recovers(const splash::Model& model, const fit::EventFit& f) {
  const splash::EventLaws& t = *model.event_laws();
  EXPECT_TRUE(f.cohesion_fitted);
  expect_predictor(f.laws.rebound_logit, f.rebound_logit_se, t.rebound_logit, "rebound probability");
  expect_within(f.laws.e_cv, f.e_cv_se, t.e_cv, "e_cv");
  expect_predictor(f.laws.rebound_angle_deg, f.rebound_angle_se, t.rebound_angle_deg, "rebound angle");
  expect_within(f.laws.rebound_angle_sd_deg, f.rebound_angle_sd_se, t.rebound_angle_sd_deg, "rebound angle sd");
  expect_within(f.laws.e_angle_correlation, f.e_angle_correlation_se, t.e_angle_correlation, "e-angle correlation");
  expect_predictor(f.laws.ln_speed, f.ln_speed_se, t.ln_speed, "ln speed");
  expect_within(f.laws.ln_speed_sd, f.ln_speed_sd_se, t.ln_speed_sd, "ln speed sd");
  expect_predictor(f.laws.ejection_angle_deg, f.ejection_angle_se, t.ejection_angle_deg, "ejection angle");
  expect_within(f.laws.ejection_angle_sd_deg, f.ejection_angle_sd_se, t.ejection_angle_sd_deg, "ejection angle sd");
  expect_within(f.laws.speed_angle_correlation, f.correlation_se, t.speed_angle_correlation, "correlation");
  for (const auto& g : f.goodness) {
    // Drawn from the very families: each probability transform is uniform, so KS passes at 0.1 %.
    EXPECT_LT(g.ks_distance, 1.95 / std::sqrt(static_cast<double>(g.n))) << g.quantity;
  }
}

TEST(EventFit, RecoversPoissonFamiliesDrawnByTheRuntime) {
  const splash::Model model = splash::Model::from_toml(model_text("count = \"poisson\""), "truth.toml");
  const auto records = draw_impacts(model, 40, 3);
  const fit::EventFit f = fit::fit_events(records, model.rebound_law(), splash::CohesionLaw{}.omega0, 0.0);
  expect_recovers(model, f);
  EXPECT_EQ(f.laws.count, splash::CountFamily::poisson) << "AIC Poisson " << f.aic_poisson << ", NB " << f.aic_negative_binomial;
  // The energy conditioning of the counts is in the truth, so it must win over the point means.
  EXPECT_LT(f.aic_poisson, f.aic_poisson_point_mean);
  // The speeds are log-normal at every point: the per-point comparison must say so nearly everywhere.
  int points = 0;
  for (const auto& [name, n] : f.speed_family_best) points += n;
  EXPECT_GT(points, 20);
  EXPECT_GE(f.speed_family_best.count("lognormal") ? f.speed_family_best.at("lognormal") : 0, points - 2);
}

TEST(EventFit, RecoversAnOverDispersedCount) {
  const splash::Model model =
      splash::Model::from_toml(model_text("count = \"negative_binomial\"\ncount_shape = 3.0"), "truth.toml");
  const auto records = draw_impacts(model, 40, 4);
  const fit::EventFit f = fit::fit_events(records, model.rebound_law(), splash::CohesionLaw{}.omega0, 0.0);
  ASSERT_EQ(f.laws.count, splash::CountFamily::negative_binomial);
  expect_within(f.laws.count_shape, f.count_shape_se, 3.0, "count shape");
}

TEST(EventFit, EveryGrainReboundingStillGivesAFiniteLaw) {
  // Complete separation: the unpenalised logistic maximum is at infinity. The ridge keeps it finite,
  // with a rebound probability near, not at, 1 (a small campaign of grazing impacts does this).
  const splash::Model model = splash::Model::from_toml(model_text("count = \"poisson\""), "truth.toml");
  auto records = draw_impacts(model, 10, 6);
  for (auto& r : records) {
    if (!r.outcome.rebound) {
      r.outcome.rebound = true;
      r.outcome.e = 0.5;
      r.outcome.rebound_angle_deg = 40.0;
    }
  }
  const fit::EventFit f = fit::fit_events(records, model.rebound_law(), splash::CohesionLaw{}.omega0, 0.0);
  const splash::LinearPredictor& b = f.laws.rebound_logit;
  const double logit = b.c0 + b.c_ln_fr * std::log(30.0) + b.c_sin * std::sin(20.0 * deg);
  EXPECT_GT(logit, std::log(9.0)) << "P(rebound) above 0.9";
  EXPECT_LT(logit, 20.0) << "and finite";
  for (double se : f.rebound_logit_se) EXPECT_TRUE(std::isfinite(se));
}

TEST(EventFit, RecoversTheFamiliesUnderTheRiseCut) {
  // Drawn with ejecta_rise = 1 d (ejecta with v_z >= sqrt(2)): the joint fit of (ln speed, angle)
  // divided by the share that rises must recover the families before the cut; none of the drawn
  // ejecta lies outside the cut.
  const splash::Model model =
      splash::Model::from_toml(model_text("count = \"poisson\"", 1.0), "truth.toml");
  ASSERT_EQ(model.event_laws()->ejecta_rise, 1.0);
  const auto records = draw_impacts(model, 25, 8);
  const fit::EventFit f = fit::fit_events(records, model.rebound_law(), splash::CohesionLaw{}.omega0, 1.0);
  EXPECT_EQ(f.laws.ejecta_rise, 1.0);
  EXPECT_EQ(f.ejecta_outside_rise, 0u);
  expect_recovers(model, f);
  EXPECT_THROW(fit::fit_events(records, model.rebound_law(), splash::CohesionLaw{}.omega0, -1.0), fit::FitError);
}

TEST(EventFit, TheRiseCutIsLeftOffAFamilyWhoseRecordsDoNotObeyIt) {
  // Where more than 10 % of the counted ejecta were recorded too slow to rise (on wet beds, grains still
  // held by a bridge as they cross 1 d are recorded there), a launch cut would remove what the DEM
  // counts: the ejecta get none.
  const splash::Model model = splash::Model::from_toml(model_text("count = \"poisson\"", 1.0), "truth.toml");
  auto records = draw_impacts(model, 8, 9);
  std::size_t slowed = 0, ejecta = 0;
  for (auto& r : records) {
    for (auto& ej : r.outcome.ejecta) {
      if (ejecta++ % 5 == 0) {  // one in five
        ej.vz = 0.5;
        ++slowed;
      }
    }
  }
  const fit::EventFit f = fit::fit_events(records, model.rebound_law(), splash::CohesionLaw{}.omega0, 1.0);
  EXPECT_EQ(f.ejecta_outside_rise, slowed);
  EXPECT_EQ(f.laws.ejecta_rise, 0.0);
}

TEST(EventFit, TooFewRecordsAreRefused) {
  const splash::Model model = splash::Model::from_toml(model_text("count = \"poisson\""), "truth.toml");
  auto records = draw_impacts(model, 1, 5);
  records.resize(20);
  EXPECT_THROW(fit::fit_events(records, model.rebound_law(), splash::CohesionLaw{}.omega0, 0.0), fit::FitError);
}

}  // namespace
