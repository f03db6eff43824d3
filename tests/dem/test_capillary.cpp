// Capillary bridges (Eqs. 3-5): the force against Eq. 3 across the gap range, rupture exactly past
// xi = V_l^(1/3), no re-formation without a new contact, and a pull-off that needs F_c^max.
#include "dem/contact.hpp"
#include "dem/world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace {

using std::numbers::pi;
constexpr double v_l = 6.5e-3;  // Omega = 1 % (PHYSICS.md): V_l = 6.5e-3 d^3, xi = 0.187 d

/// Eq. 3 for two grains of diameter 1 (d* = 1) with F_c^max = pi Gamma.
double eq3(double gamma, double gap) {
  const double f_max = pi * gamma;
  if (gap <= 0.0) return f_max;
  if (gap > std::cbrt(v_l)) return 0.0;
  return f_max * (1.0 - 1.0 / std::sqrt(1.0 + v_l / (pi * gap * gap)));
}

TEST(Capillary, SubModelIsEq3) {
  const double xi = std::cbrt(v_l);
  EXPECT_NEAR(xi, 0.18663, 1e-4);
  for (double gap : {-0.01, 0.0, 1e-4, 0.01, 0.05, 0.1, 0.18, xi, xi * 1.0000001}) {
    EXPECT_DOUBLE_EQ(dem::capillary_force(pi * 2.0, v_l, 1.0, xi, gap), eq3(2.0, gap)) << "gap " << gap;
  }
  // The force decreases monotonically with the gap (Eq. 3).
  EXPECT_GT(dem::capillary_force(1.0, v_l, 1.0, xi, 0.01), dem::capillary_force(1.0, v_l, 1.0, xi, 0.1));
}

/// Two grains in contact, a bridge formed, then grain 1 moved apart along x at `speed`.
struct Pair {
  dem::World world;
  explicit Pair(double gamma, double speed)
      : world(params(gamma), {{0.0, 0.0, 0, 0, 0, 1.0, true}, {0.9999, 0.0, 0, 0, 0, 1.0, false}}) {
    world.set_bridges_forming(true);
    world.step();  // the contact forms the bridge
    world.set_bridges_forming(false);
    world.set_velocity(1, speed, 0.0, 0.0);
  }
  static dem::Parameters params(double gamma) {
    dem::Parameters p;
    p.gravity = 0.0;
    p.surface_tension = gamma;
    p.bridge_volume = v_l;
    p.dt = 1e-5;
    return p;
  }
  double gap() const { return world.grain(1).x - world.grain(0).x - 1.0; }
};

TEST(Capillary, WorldForceFollowsEq3AcrossTheGapRange) {
  const double gamma = 0.01 / pi;  // Co = 0.01: the pull barely slows the separation
  Pair pair(gamma, 0.2);
  ASSERT_EQ(pair.world.bridges().size(), 1u);
  int checked = 0;
  while (pair.gap() < std::cbrt(v_l)) {
    pair.world.step();
    const double gap = pair.gap();
    if (gap <= 0.0 || gap > std::cbrt(v_l)) continue;
    // The force on grain 1 is along -x (towards grain 0), with the magnitude of Eq. 3 at this gap.
    EXPECT_NEAR(-pair.world.force(1).first, eq3(gamma, gap), 1e-12) << "gap " << gap;
    ++checked;
  }
  EXPECT_GT(checked, 500);
}

TEST(Capillary, RuptureExactlyPastXiAndNoReformationWithoutContact) {
  const double xi = std::cbrt(v_l);
  Pair pair(0.01 / pi, 0.2);
  double last_bonded_gap = 0.0;
  while (pair.gap() <= xi + 0.01) {
    pair.world.step();
    if (!pair.world.bridges().empty()) {
      last_bonded_gap = pair.gap();
      EXPECT_LE(last_bonded_gap, xi) << "the bridge outlived its rupture distance";
    }
  }
  EXPECT_TRUE(pair.world.bridges().empty());
  EXPECT_GT(last_bonded_gap, xi - 0.2 * 1e-5 * 2) << "the bridge broke before xi";  // within one step of xi
  EXPECT_EQ(pair.world.force(1).first, 0.0);

  // Back within the rupture distance without touching: no bridge, no force (it forms only at contact).
  pair.world.set_bridges_forming(true);
  pair.world.set_velocity(1, -0.2, 0.0, 0.0);
  while (pair.gap() > 0.5 * xi) {
    pair.world.step();
    EXPECT_TRUE(pair.world.bridges().empty());
    if (pair.gap() > 0.0) {
      EXPECT_EQ(pair.world.force(1).first, 0.0);
    }
  }
  // A new contact forms a new bridge.
  while (pair.gap() > -1e-4) pair.world.step();
  EXPECT_EQ(pair.world.bridges().size(), 1u);
}

/// A grain hanging under a fixed one, held by its bridge against gravity; true if still held after 5 t.
bool holds(double co) {
  dem::Parameters p;
  p.surface_tension = co / pi;  // F_c^max = pi d* Gamma = Co m g for d* = 1
  p.bridge_volume = v_l;
  p.dt = 1e-5;
  dem::World world(p, {{0.0, 0.0, 0, 0, 0, 1.0, true}, {0.0, -0.99999, 0, 0, 0, 1.0, false}});
  world.set_bridges_forming(true);
  world.run(500'000);
  return !world.bridges().empty() && world.grain(1).z > -1.0 - std::cbrt(v_l);
}

TEST(Capillary, PullOffNeedsTheMaximumCapillaryForce) {
  // Weight m g = 1 against F_c^max = Co: 5 % either side of the threshold decides.
  EXPECT_TRUE(holds(1.05));
  EXPECT_FALSE(holds(0.95));
}

}  // namespace
