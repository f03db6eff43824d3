// Cross-validation of a calibration (calibration/fit/cross_validation.hpp): the skill it reports, and
// that leaving a packing out tells a law that holds for every packing from one that does not.
#include "fit/calibration.hpp"
#include "fit/cross_validation.hpp"
#include "fit/packing_spread.hpp"
#include "synthetic_run.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <random>

namespace {

/// How each packing departs from the law: its ejecta times `n_ej_factor`, its e plus `e_offset`.
struct PackingOffsets {
  std::vector<double> n_ej_factor, e_offset;  ///< one per packing (empty: none)
};

/// Dry impacts on `packings` packings, 40 a point at the paper's angles and Froude numbers, from Eqs.
/// 8-11 with the paper's constants (e noise sd 0.08, Poisson counts); packing `odd` ejects `factor`
/// times as many grains, and each packing departs from the law by `offsets`.
fit::Calibration synthetic(int packings, std::uint64_t odd = 0, double factor = 1.0, const PackingOffsets& offsets = {}) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 1.0);
  fit::Calibration c;
  std::vector<std::uint64_t> seeds;
  std::int64_t id = 0;
  for (int p = 1; p <= packings; ++p) {
    seeds.push_back(static_cast<std::uint64_t>(p));
    for (double theta : {10.0, 20.0, 40.0, 60.0, 90.0}) {
      const double s = std::sin(theta * std::numbers::pi / 180.0);
      const double e = 0.87 - 0.72 * s + (offsets.e_offset.empty() ? 0.0 : offsets.e_offset[p - 1]);
      for (double fr : {5.0, 10.0, 20.0, 30.0, 40.0, 60.0, 80.0}) {
        const double e_law = 0.87 - 0.72 * s;
        const double packing_factor = (p == static_cast<int>(odd) ? factor : 1.0) *
                                      (offsets.n_ej_factor.empty() ? 1.0 : offsets.n_ej_factor[p - 1]);
        const double mean = packing_factor * 0.61 * (1.0 - e_law * e_law) * std::max(0.0, fr - 12.0);
        std::poisson_distribution<int> count(mean > 0.0 ? mean : 1e-12);
        for (int r = 0; r < 40; ++r) {
          results::ImpactRecord rec;
          rec.id = id++;
          rec.bed = static_cast<std::size_t>(p - 1);
          rec.packing = static_cast<std::uint64_t>(p);
          rec.fr = fr;
          rec.theta_deg = theta;
          rec.outcome.rebound = true;
          rec.outcome.e = e + 0.08 * noise(rng);
          rec.outcome.e_z = 0.30 / s - 0.15 + 0.1 * noise(rng);
          rec.outcome.ejecta.resize(static_cast<std::size_t>(mean > 0.0 ? count(rng) : 0));
          c.records.push_back(rec);
        }
      }
    }
  }
  c.dry = fit::fit_dry(c.records, 0);
  c.runs = {fit::fitted_run("synthetic", synthetic_run(seeds), c.records)};
  return c;
}

TEST(CrossValidation, SkillCountsTheShareOfPointsWithinOneAndTwo) {
  std::vector<fit::PointCheck> points(4);
  points[0].n_ej_z = 0.5;
  points[1].n_ej_z = -1.5;
  points[2].n_ej_z = 3.0;
  points[3].n_ej_z = std::nan("");  // a point without a standard error is not scored
  const fit::Skill s = fit::skill(points, &fit::PointCheck::n_ej_z);
  EXPECT_EQ(s.points, 3u);
  EXPECT_DOUBLE_EQ(s.within_1, 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(s.within_2, 2.0 / 3.0);
  EXPECT_EQ(s.worst, 3.0);
}

TEST(CrossValidation, ALawThatHoldsOnEveryPackingPredictsTheOneLeftOut) {
  const fit::CrossValidation v = fit::cross_validate(synthetic(3));
  ASSERT_EQ(v.leave_packing_out.size(), 3u * 35u);  // 35 points a packing
  EXPECT_TRUE(v.leave_bed_out.empty());             // a dry calibration has one bed
  // z is a standard normal where the law is right (Eqs. 8-11 drawn with Poisson counts): about 95 %
  // within 2; the refit on two packings and the count's skew allow somewhat fewer.
  const fit::Skill n = fit::skill(v.leave_packing_out, &fit::PointCheck::n_ej_z);
  EXPECT_GE(n.within_2, 0.85);
  EXPECT_LT(n.worst, 4.5);
  const fit::Skill e = fit::skill(v.leave_packing_out, &fit::PointCheck::e_z);
  EXPECT_GE(e.within_2, 0.85);
  EXPECT_LT(e.worst, 4.5);
}

TEST(CrossValidation, APackingThatEjectsMoreIsMissedWhenLeftOut) {
  // Packing 2 ejects 1.6 times as many grains: the law fitted on 1 and 3 cannot predict it.
  const fit::CrossValidation v = fit::cross_validate(synthetic(3, 2, 1.6));
  std::vector<fit::PointCheck> odd;
  for (const auto& p : v.leave_packing_out) {
    if (p.packing == 2 && p.fr >= 30.0) odd.push_back(p);
  }
  const fit::Skill s = fit::skill(odd, &fit::PointCheck::n_ej_z);
  EXPECT_GT(s.worst, 5.0);
  EXPECT_LT(s.within_2, 0.5);
}

TEST(CrossValidation, TheLawsMisfitIsRecovered) {
  // One packing, 35 points whose means stray from the law by factors of sd 0.2 (one per point) and
  // whose e strays by offsets of sd 0.04: the misfit (method of moments over the pooled points, beyond
  // their standard errors) recovers both within the scatter of 35 samples (about 25 %, two sigma);
  // for points drawn from the law itself it finds next to none.
  std::mt19937_64 rng(17);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<results::ImpactRecord> strays, exact;
  const auto law = [](double, double, double theta_deg, double fr) {
    const double e = 0.87 - 0.72 * std::sin(theta_deg * std::numbers::pi / 180.0);
    return std::array<double, 3>{0.61 * (1.0 - e * e) * std::max(0.0, fr - 12.0), e, 0.0};
  };
  std::int64_t id = 0;
  for (double theta : {10.0, 20.0, 40.0, 60.0, 90.0}) {
    for (double fr : {20.0, 30.0, 40.0, 50.0, 60.0, 70.0, 80.0}) {
      const double factor = 1.0 + 0.2 * noise(rng), shift = 0.04 * noise(rng);
      const auto means = law(0.0, 0.0, theta, fr);
      for (auto* out : {&strays, &exact}) {
        const bool stray = out == &strays;
        std::poisson_distribution<int> count(means[0] * (stray ? std::max(0.05, factor) : 1.0));
        for (int r = 0; r < 100; ++r) {
          results::ImpactRecord rec;
          rec.id = id++;
          rec.packing = 1;
          rec.fr = fr;
          rec.theta_deg = theta;
          rec.outcome.rebound = true;
          rec.outcome.e = means[1] + (stray ? shift : 0.0) + 0.08 * noise(rng);
          rec.outcome.ejecta.resize(static_cast<std::size_t>(count(rng)));
          out->push_back(rec);
        }
      }
    }
  }
  const fit::PackingSpread misfit = fit::law_misfit(strays, fit::PackingSpread{}, law);
  EXPECT_EQ(misfit.points, 35u);
  EXPECT_NEAR(misfit.n_ej_relative, 0.2, 0.05);
  EXPECT_NEAR(misfit.e, 0.04, 0.01);
  const fit::PackingSpread none = fit::law_misfit(exact, fit::PackingSpread{}, law);
  EXPECT_LT(none.n_ej_relative, 0.04);
  EXPECT_LT(none.e, 0.01);
}

TEST(CrossValidation, ThePackingsSpreadIsRecovered) {
  // Six packings whose ejecta are scaled by factors of sd 0.118 and whose e is shifted by offsets of
  // sd 0.037 (both about zero mean): the method of moments over 35 points recovers them to within the
  // scatter of six samples (a sd from six values is within about 30 % of the truth, two sigma).
  const PackingOffsets offsets{{0.85, 0.9, 1.0, 1.0, 1.1, 1.15}, {-0.05, -0.02, 0.0, 0.01, 0.02, 0.04}};
  const fit::Calibration c = synthetic(6, 0, 1.0, offsets);
  const fit::PackingSpread spread = fit::packing_spread(c.records);
  EXPECT_EQ(spread.points, 35u);
  EXPECT_NEAR(spread.n_ej_relative, 0.118, 0.035);
  EXPECT_NEAR(spread.e, 0.037, 0.011);
  // With one law for every packing there is no spread beyond the impacts' own (the estimate's noise).
  const fit::PackingSpread none = fit::packing_spread(synthetic(6).records);
  EXPECT_LT(none.n_ej_relative, 0.03);
  EXPECT_LT(none.e, 0.01);
  // The band makes the left-out packings' z nearly honest where the plain z is not: about 95 % within
  // 2 for a band known exactly; estimated from five packings it is known to some 30 %, and the
  // packings at the ends of the offsets (1.35 sd out) are left out against a narrower one: 84 % here.
  const fit::CrossValidation v = fit::cross_validate(c);
  const fit::Skill plain = fit::skill(v.leave_packing_out, &fit::PointCheck::e_z);
  const fit::Skill band = fit::skill(v.leave_packing_out, &fit::PointCheck::e_band_z);
  EXPECT_LT(plain.within_2, 0.7);
  EXPECT_GE(band.within_2, 0.8);
}

}  // namespace
