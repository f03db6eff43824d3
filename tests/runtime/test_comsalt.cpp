// The COMSALT set (models/kok2009.toml; ComsaltLaws in event.hpp): Kok and Renno (2009)'s splash,
// checked against the closed forms and integrals of its published families, computed here
// independently of the library (tanh-sinh quadrature over the clipped families, point masses at the
// clips included). The sampler against the moments is Event.SampleMeansConvergeToTheMoments...
#include <splash/model.hpp>

#include "family_checks.hpp"
#include "refused_edits.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

namespace {

constexpr double deg = std::numbers::pi / 180.0;

splash::Model comsalt() { return splash::Model::builtin("kok2009").with_range_policy(splash::RangePolicy::extrapolate); }

/// E[f(sqrt(X))] of X ~ normal(0.45, 0.22) clipped to [0.01, 0.999]: COMSALT's alpha_R.
double alpha_r_expectation(double (*f)(double)) {
  const double mu = 0.45, sd = 0.22, lo = 0.01, hi = 0.999;
  auto cdf = [&](double x) { return 0.5 * std::erfc(-(x - mu) / (sd * std::sqrt(2.0))); };
  const double inside = family_checks::integrate(
      [&](double x) { return f(std::sqrt(x)) * std::exp(-0.5 * (x - mu) * (x - mu) / (sd * sd)) / (sd * std::sqrt(2.0 * family_checks::pi)); },
      lo, hi);
  return cdf(lo) * f(std::sqrt(lo)) + (1.0 - cdf(hi)) * f(std::sqrt(hi)) + inside;
}

/// E[f(angle)] of an exponential angle of mean mean_deg clipped to [1, 179] deg, angles in radians.
template <typename F>
double angle_expectation(double mean_deg, F&& f) {
  const double m = mean_deg * deg, lo = 1.0 * deg, hi = 179.0 * deg;
  return -std::expm1(-lo / m) * f(lo) + std::exp(-hi / m) * f(hi) +
         family_checks::integrate([&](double a) { return f(a) * std::exp(-a / m) / m; }, lo, hi);
}

double identity(double x) { return x; }
double square(double x) { return x * x; }

/// COMSALT's bound (docs/distributions.md) in units of an ejectum's mean speed, from its rule alone:
/// with l the speed left, a draw fits with probability 1 - exp(-l), so the ejectum launched, the
/// first of at most 17 draws that fits, has the density w(l) exp(-x) on [0, l], w(l) = sum over
/// j <= 16 of exp(-j l) (j missed first); the event starts with `budget` = Fr / 20 left.
struct Bound {
  double budget;
  static double w(double l) {
    double sum = 0.0;
    for (int j = 0; j <= 16; ++j) sum += std::exp(-j * l);
    return sum;
  }
  /// E[x^j] of the ejectum launched with l left, launching or not counting 0.
  double m(int j, double l) const {
    return w(l) * family_checks::integrate([j](double x) { return std::pow(x, j) * std::exp(-x); }, 0.0, l);
  }
  /// The integral of w(budget - s) over s in [0, u].
  double w_integral(double u) const {
    double sum = u;
    for (int j = 1; j <= 16; ++j) sum += (std::exp(-j * (budget - u)) - std::exp(-j * budget)) / j;
    return sum;
  }
};

TEST(Comsalt, ItsMeansLawsAreThoseOfItsFamilies) {
  // Kok and Renno (2009): N_ej = a v / sqrt(g_eff d) = 0.02 Fr sqrt(g / g_eff), no threshold, at any
  // impact angle, and g_eff = g (1 + Co) (Kok 2010's 6 beta / (pi rho_p d^2) = Co g); the mean
  // restitution is E[alpha_R] and the vertical one E[alpha_R] E[sin(rebound angle)] / sin(theta).
  const splash::Model model = comsalt();
  const double e = alpha_r_expectation(identity);
  const double sin_angle = angle_expectation(40.0, [](double a) { return std::sin(a); });
  EXPECT_NEAR(model.rebound_law().A, e, 1e-12);
  EXPECT_EQ(model.rebound_law().B, 0.0);
  EXPECT_NEAR(model.rebound_law().A_z, e * sin_angle, 1e-12);
  for (double co : {0.0, 0.18, 3.0}) {
    const splash::Bed bed = model.bed(co, 0.0);
    EXPECT_EQ(bed.fr_c(), 0.0);
    for (double fr : {5.0, 40.0, 110.0}) {
      for (double theta : {5.0 * deg, 30.0 * deg, 90.0 * deg}) {
        EXPECT_NEAR(bed.ejecta(fr, theta).n_ej, 0.02 * fr / std::sqrt(1.0 + co), 1e-12 * fr) << "Co " << co;
      }
    }
  }
  EXPECT_EQ(model.bed(3.0, 0.0).regime(), splash::Regime::cohesive);  // no bridges needed: g_eff
  EXPECT_EQ(splash::critical_cohesion_number(*model.cohesion_law(), 0.01), 0.0);
  // The rebound probability 0.96 (1 - exp(-gamma v)), gamma = 1 s/m: at v = 1 m/s, 0.96 (1 - 1/e).
  const double fr_one_metre_per_second = 1.0 / std::sqrt(9.8 * 250e-6);
  EXPECT_NEAR(model.bed(0.0, 0.0).comsalt_families(fr_one_metre_per_second, 0.3).rebound_probability,
              0.96 * (1.0 - std::exp(-1.0)), 1e-6);
}

TEST(Comsalt, MomentsAreTheIntegralsOfTheClippedFamilies) {
  const splash::Bed bed = comsalt().bed(0.0, 0.0);
  const double fr = 37.3, theta = 25.0 * deg;
  const splash::EventMoments m = bed.moments(fr, theta);
  const double p = bed.comsalt_families(fr, theta).rebound_probability;
  const double e1 = alpha_r_expectation(identity), e2 = alpha_r_expectation(square);
  EXPECT_NEAR(m.e.mean, e1, 1e-12);
  EXPECT_NEAR(m.e.variance, e2 - e1 * e1, 1e-12);
  // The clipped exponentials' means: 39.557 and 48.616 deg (not 40 and 50).
  for (const auto& [mean_deg, moment] : {std::pair{40.0, m.rebound_angle}, std::pair{50.0, m.ejection_angle}}) {
    const double a1 = angle_expectation(mean_deg, [](double a) { return a; });
    const double a2 = angle_expectation(mean_deg, [](double a) { return a * a; });
    EXPECT_NEAR(moment.mean, a1, 1e-12) << mean_deg;
    EXPECT_NEAR(moment.variance, a2 - a1 * a1, 1e-12) << mean_deg;
  }
  EXPECT_NEAR(m.rebound_angle.mean / deg, 39.5568, 1e-4);
  EXPECT_NEAR(m.ejection_angle.mean / deg, 48.6161, 1e-4);
  // The count 0.746 is 0 or 1, and the one ejectum launches unless all 17 draws exceed the speed
  // left: E[K] = E[K^2] = f m_0. Its speed over 20 (1 - e) has the moments m_1 / m_0, m_2 / m_0, and
  // 20 (1 - e) is independent of them, e = 0 without a rebound.
  const double n = 0.02 * fr, f = n - std::floor(n);
  const Bound bound{fr / 20.0};
  const double launched = f * bound.m(0, bound.budget);
  EXPECT_NEAR(m.ejecta_count.mean, launched, 1e-12);
  EXPECT_NEAR(m.ejecta_count.variance, launched * (1.0 - launched), 1e-12);
  const double x1 = bound.m(1, bound.budget) / bound.m(0, bound.budget), x2 = bound.m(2, bound.budget) / bound.m(0, bound.budget);
  const double v1 = 20.0 * (1.0 - p * e1) * x1, v2 = 400.0 * (p * (1.0 - 2.0 * e1 + e2) + (1.0 - p)) * x2;
  EXPECT_NEAR(m.ejection_speed.mean, v1, 1e-10);
  EXPECT_NEAR(m.ejection_speed.variance, v2 - v1 * v1, 1e-9);
  EXPECT_LT(m.ejection_speed.mean, 0.7 * 20.0 * (1.0 - p * e1)) << "the bound must lower the speed here";
  const double cos1 = angle_expectation(50.0, [](double a) { return std::cos(a); });
  EXPECT_NEAR(m.ejection_vx.mean, v1 * cos1, 1e-10);
  EXPECT_NEAR(m.ejecta_vz_flux, launched * m.ejection_vz.mean, 1e-12);
  EXPECT_NEAR(m.energy_ratio, (p * fr * fr * e2 + launched * v2) / (fr * fr), 1e-12);
}

TEST(Comsalt, MomentsFollowTheBoundOverSeveralEjecta) {
  // At Fr = 125 the count is 2 or 3 (N = 2.5) and the budget 6.25 mean speeds: the ejecta's sums over
  // the states after one and two launches, p_1(u) = w(b) exp(-u) and p_2(u) = w(b) exp(-u) W(u),
  // W(u) = integral_0^u w(b - s) ds (Bound).
  const double fr = 125.0;
  const Bound bound{fr / 20.0};
  const double b = bound.budget;
  double sums[3][3];  // [k-th ejectum][E[1], E[x], E[x^2] of it, with K >= k]
  for (int j = 0; j < 3; ++j) {
    sums[0][j] = bound.m(j, b);
    sums[1][j] = family_checks::integrate([&](double u) { return Bound::w(b) * std::exp(-u) * bound.m(j, b - u); }, 0.0, b);
    sums[2][j] = family_checks::integrate([&](double u) { return Bound::w(b) * std::exp(-u) * bound.w_integral(u) * bound.m(j, b - u); }, 0.0, b);
  }
  auto upto = [&](int n, int j) { return sums[0][j] + sums[1][j] + (n == 3 ? sums[2][j] : 0.0); };
  auto squares = [&](int n) { return sums[0][0] + 3.0 * sums[1][0] + (n == 3 ? 5.0 * sums[2][0] : 0.0); };
  const double count = 0.5 * (upto(2, 0) + upto(3, 0)), count2 = 0.5 * (squares(2) + squares(3));
  const double x1 = 0.5 * (upto(2, 1) + upto(3, 1)) / count, x2 = 0.5 * (upto(2, 2) + upto(3, 2)) / count;

  const splash::Bed bed = comsalt().bed(0.0, 0.0);
  const splash::EventMoments m = bed.moments(fr, 40.0 * deg);
  const double p = bed.comsalt_families(fr, 0.3).rebound_probability;
  const double e1 = alpha_r_expectation(identity), e2 = alpha_r_expectation(square);
  const double v1 = 20.0 * (1.0 - p * e1) * x1, v2 = 400.0 * (p * (1.0 - 2.0 * e1 + e2) + (1.0 - p)) * x2;
  EXPECT_NEAR(m.ejecta_count.mean, count, 1e-10);
  EXPECT_NEAR(m.ejecta_count.variance, count2 - count * count, 1e-10);
  EXPECT_LT(m.ejecta_count.mean, 2.5) << "some events must stop before their count";
  EXPECT_NEAR(m.ejection_speed.mean, v1, 1e-9);
  EXPECT_NEAR(m.ejection_speed.variance, v2 - v1 * v1, 1e-8);
  EXPECT_NEAR(m.energy_ratio, (p * fr * fr * e2 + count * v2) / (fr * fr), 1e-12);
}

TEST(Comsalt, SampledEventsFollowItsRules) {
  const splash::Bed bed = comsalt().bed(0.0, 0.0);
  splash::Generator g(2009);
  // At Fr = 40 the count is 0 or 1 (0.8 on average), e^2 within its clip (the clip at 0.01 holds
  // Phi(-2) = 2.3 % of the rebounds), every angle within [1, 179] deg, and the speeds of the rebound
  // and the ejecta sum to at most the impact's.
  const double fr = 40.0;
  int rebounds = 0, at_floor = 0, limited = 0;
  for (int i = 0; i < 100000; ++i) {
    const splash::SplashEvent ev = bed.sample(fr, 30.0 * deg, g);
    ASSERT_LE(ev.ejecta.size(), 1u);
    double speeds = ev.e * fr;
    if (ev.rebound) {
      ++rebounds;
      ASSERT_GE(ev.e, 0.1 - 1e-15);
      ASSERT_LE(ev.e, std::sqrt(0.999) + 1e-15);
      at_floor += ev.e == 0.1;
      const double angle = std::atan2(ev.rebound_velocity.z, ev.rebound_velocity.x);
      ASSERT_GE(angle, 1.0 * deg - 1e-9);
      ASSERT_LE(angle, 179.0 * deg + 1e-9);
    }
    for (const auto& v : ev.ejecta) {
      speeds += std::hypot(v.x, v.z);
      const double angle = std::atan2(v.z, v.x);
      ASSERT_GE(angle, 1.0 * deg - 1e-9);
      ASSERT_LE(angle, 179.0 * deg + 1e-9);
    }
    ASSERT_LE(speeds, fr * (1.0 + 1e-12)) << "event " << i;
    limited += ev.energy_limited;
  }
  const double floor_share = 0.5 * std::erfc(2.0 / std::sqrt(2.0));
  EXPECT_NEAR(static_cast<double>(at_floor) / rebounds, floor_share,
              5.0 * std::sqrt(floor_share * (1 - floor_share) / rebounds));
  EXPECT_GT(limited, 1000) << "the bound must bind here (P(v > 40 (1 - e)) = exp(-2) for an ejectum)";
  // Far above the bound's reach, each ejectum's speed over 20 (1 - e) of its own event is a unit
  // exponential: the speeds follow the event's rebound, not only its mean.
  double sum = 0.0, sum2 = 0.0;
  int n = 0;
  for (int i = 0; i < 20000; ++i) {
    const splash::SplashEvent ev = bed.sample(600.0, 30.0 * deg, g);
    for (const auto& v : ev.ejecta) {
      const double x = std::hypot(v.x, v.z) / (20.0 * (1.0 - ev.e));
      sum += x;
      sum2 += x * x;
      ++n;
    }
  }
  EXPECT_NEAR(sum / n, 1.0, 5.0 / std::sqrt(n));
  EXPECT_NEAR(sum2 / n, 2.0, 5.0 * std::sqrt(20.0 / n));  // E[x^2] = 2, Var[x^2] = 20
}

TEST(Comsalt, EachFamilyKindAnswersForItselfOnly) {
  const splash::Bed kok = comsalt().bed(0.0, 0.0);
  try {
    kok.families(40.0, 0.3);
    FAIL() << "EventFamilies of a COMSALT model";
  } catch (const splash::Error& e) {
    EXPECT_NE(std::string(e.what()).find("comsalt_families"), std::string::npos) << e.what();
  }
  EXPECT_THROW(splash::Model::builtin("dem2d-dry").bed(0.0, 0.0).comsalt_families(40.0, 0.3), splash::Error);
  EXPECT_TRUE(comsalt().has_distributions());
  EXPECT_EQ(comsalt().event_laws(), nullptr);
  EXPECT_FALSE(splash::Model::builtin("beladjine2007").has_distributions());
}

std::string kok2009_text() {
  std::ifstream in(std::string(SPLASH_MODELS_DIR) + "/kok2009.toml");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

TEST(Comsalt, TheNoReboundRuleEjectsNothingWithoutAReboundBelowOneEjectum) {
  // COMSALT's published code: an impact that does not rebound ejects nothing while N_ej < 1. At Fr = 10
  // (N_ej = 0.2) the sampler never ejects without a rebound, the mean count is p N_ej, and the moments
  // follow the sampler; the ejecta then come from rebounds only, whose speed left is Fr (1 - e), so
  // their mean speed falls. At Fr = 60 (N_ej = 1.2) the rule changes nothing.
  std::string text = kok2009_text();
  ASSERT_FALSE(text.empty());
  text.replace(text.find("angle_mean_deg = 50.0"), 21, "angle_mean_deg = 50.0\nno_rebound_rule = true");
  const splash::Model ruled = splash::Model::from_toml(text, "kok2009-rule.toml").with_range_policy(splash::RangePolicy::extrapolate);
  ASSERT_TRUE(ruled.comsalt_laws()->no_rebound_rule);
  EXPECT_FALSE(comsalt().comsalt_laws()->no_rebound_rule);  // the shipped set: off
  const splash::Bed bed = ruled.bed(0.0, 0.0), plain = comsalt().bed(0.0, 0.0);
  const double fr = 10.0, theta = 30.0 * deg;
  const double p = bed.comsalt_families(fr, theta).rebound_probability, n_ej = bed.ejecta(fr, theta).n_ej;
  const splash::EventMoments m = bed.moments(fr, theta), off = plain.moments(fr, theta);
  EXPECT_NEAR(m.ejecta_count.mean, p * off.ejecta_count.mean, 1e-12);
  EXPECT_NEAR(off.ejecta_count.mean, n_ej, 0.02 * n_ej);  // the bound rarely stops the count at Fr = 10
  splash::Generator g(99);
  constexpr int events = 200000;
  double count = 0.0, speed_sum = 0.0, speed_square_sum = 0.0, ejected = 0.0;
  int without_rebound = 0;
  for (int i = 0; i < events; ++i) {
    const splash::SplashEvent ev = bed.sample(fr, theta, g);
    if (!ev.rebound && !ev.ejecta.empty()) ++without_rebound;
    count += static_cast<double>(ev.ejecta.size());
    for (const auto& v : ev.ejecta) {
      const double speed = std::hypot(v.x, v.z);
      speed_sum += speed;
      speed_square_sum += speed * speed;
      ejected += 1.0;
    }
  }
  EXPECT_EQ(without_rebound, 0);
  const double count_se = std::sqrt(m.ejecta_count.variance / events);
  EXPECT_NEAR(count / events, m.ejecta_count.mean, 5.0 * count_se);
  const double speed_mean = speed_sum / ejected;
  const double speed_se = std::sqrt((speed_square_sum / ejected - speed_mean * speed_mean) / ejected);
  EXPECT_NEAR(speed_mean, m.ejection_speed.mean, 5.0 * speed_se);
  EXPECT_LT(m.ejection_speed.mean, 0.8 * off.ejection_speed.mean) << "the rebounds' ejecta are slower";
  const splash::EventMoments above = bed.moments(60.0, theta), above_off = plain.moments(60.0, theta);
  EXPECT_EQ(above.ejecta_count.mean, above_off.ejecta_count.mean);
  EXPECT_EQ(above.ejection_speed.mean, above_off.ejection_speed.mean);
}

TEST(Comsalt, BrokenFilesAreRefused) {
  std::ifstream in(std::string(SPLASH_MODELS_DIR) + "/kok2009.toml");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string file = buffer.str();
  ASSERT_FALSE(file.empty());
  expect_each_edit_refused(
      file, {
                {"family = \"kok-renno-2009\"", "family = \"kok\"", "unknown distribution family"},
                {"probability_max = 0.96", "probability_max = 1.5", "in (0, 1]"},
                {"e_squared_clip = [0.01, 0.999]", "e_squared_clip = [0.5, 0.5]", "low < high"},
                {"angle_clip_deg = [1.0, 179.0]", "angle_clip_deg = [1.0, 190.0]", "in [0, 180]"},
                {"speed_scale = 20.0", "", "speed_scale"},
                {"angle_mean_deg = 50.0", "angle_mean_deg = 50.0\nangle_sd_deg = 3.0", "unknown key"},
                {"angle_mean_deg = 50.0", "angle_mean_deg = 50.0\nno_rebound_rule = 1", "expected true or false"},
                {"form = \"effective_gravity\"", "form = \"gravity\"", "unknown cohesion form"},
                {"form = \"effective_gravity\"", "form = \"effective_gravity\"\nCo_c0 = 5.0", "unknown key"},
            });
}

}  // namespace
