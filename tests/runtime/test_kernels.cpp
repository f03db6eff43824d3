// Internal elementary functions (src/internal/elementary.hpp) whose accuracy the public laws rely on.
#include "elementary.hpp"
#include "validate.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

TEST(Kernels, ImpactAngleSineWithinOneUlpOfLibm) {
  // The vectorisable sine replaces std::sin in every law; over (0, pi/2] it must agree with glibc's
  // (correctly rounded in practice) to 1 ulp, and exactly at the ends.
  const int n = 1'000'000;
  int worst = 0;
  for (int i = 1; i <= n; ++i) {
    const double theta = splash::detail::half_pi * i / n;
    const double mine = splash::detail::sin_impact_angle(theta);
    const double ref = std::sin(theta);
    const double ulp = std::nextafter(ref, 2.0) - ref;
    const int off = static_cast<int>(std::lround(std::fabs(mine - ref) / ulp));
    worst = std::max(worst, off);
    ASSERT_LE(off, 1) << "theta = " << theta;
  }
  EXPECT_EQ(splash::detail::sin_impact_angle(splash::detail::half_pi), 1.0);
  EXPECT_EQ(splash::detail::sin_impact_angle(1e-300), 1e-300);
  RecordProperty("worst_ulps", worst);
}

/// Distance in ulps of `mine` from `ref` (the ulp of ref; for ref near 0, of the value's scale `scale`).
int ulps(double mine, double ref, double scale) {
  const double unit = std::nextafter(std::fabs(ref) > scale ? std::fabs(ref) : scale, 2.0) -
                      (std::fabs(ref) > scale ? std::fabs(ref) : scale);
  return static_cast<int>(std::lround(std::fabs(mine - ref) / unit));
}

TEST(Kernels, DirectionSineAndCosineWithinThreeUlpsOfLibm) {
  // The sampler's directions (a rebound, an ejectum) over [0, pi], by the table's nodes and the
  // angle-addition formulas: sin and cos within 3 ulp of glibc (relative, down to values of 1e-3;
  // below, 3 ulp of 1e-3). The worst is where a node's value lies a binade above the result.
  const int n = 1'000'000;
  int worst = 0;
  for (int i = 0; i <= n; ++i) {
    const double angle = 2.0 * splash::detail::half_pi * i / n;
    const splash::detail::SinCos sc = splash::detail::sincos_half_turn(angle);
    const int off = std::max(ulps(sc.sin, std::sin(angle), 1e-3), ulps(sc.cos, std::cos(angle), 1e-3));
    worst = std::max(worst, off);
    ASSERT_LE(off, 3) << "angle = " << angle;
  }
  RecordProperty("worst_ulps", worst);
  EXPECT_EQ(splash::detail::sincos_half_turn(0.0).cos, 1.0);
  EXPECT_EQ(splash::detail::sincos_half_turn(0.0).sin, 0.0);
  EXPECT_EQ(splash::detail::sincos_half_turn(2.0 * splash::detail::half_pi).cos, -1.0);
}

TEST(Kernels, ExponentialWithinTwoUlpsOfLibm) {
  // The ejecta's speeds e^(ln v) (ejecta_draws.cpp) by 2^m 2^(j/64) and a fifth-degree series: within
  // 2 ulp of glibc's exp (correctly rounded in practice) over the sampler's range (ln speeds within
  // +-20) and out to the documented +-700, and exact at 0.
  const splash::detail::ExpTable& table = splash::detail::exp_table();
  int worst = 0;
  const auto check = [&](double x) {
    const int off = ulps(splash::detail::exp_branch_free(table, x), std::exp(x), 0.0);
    worst = std::max(worst, off);
    return off;
  };
  const int n = 1'000'000;
  for (int i = -n; i <= n; ++i) ASSERT_LE(check(20.0 * i / n), 2) << "x = " << 20.0 * i / n;
  for (int i = -n / 10; i <= n / 10; ++i) ASSERT_LE(check(700.0 * i / (n / 10)), 2) << "x = " << 700.0 * i / (n / 10);
  RecordProperty("worst_ulps", worst);
  EXPECT_EQ(splash::detail::exp_branch_free(table, 0.0), 1.0);
}

}  // namespace
