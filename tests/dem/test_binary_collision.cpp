// Binary collisions against the analytical damped oscillator of Eq. 1 as implemented: the dashpot is
// clipped so the force never pulls, which ends the contact when k h + gamma dh/dt = 0, a little before
// the overlap closes, and raises the restitution from e_n = 0.88 to about 0.883 (PHYSICS.md).
#include "dem/contact.hpp"
#include "dem/world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace {

using std::numbers::pi;

/// The clipped linear spring-dashpot: h(t) = A exp(-b t) sin(w t), force zero at
/// tan(w t_end) = -2 b w / (w0^2 - 2 b^2); returns {restitution, contact duration} for reduced mass m.
struct Analytic {
  double restitution;
  double duration;
};
Analytic clipped_collision_of_ratio(double zeta, double k_n, double m) {
  const double w0 = std::sqrt(k_n / m);
  const double b = zeta * w0;
  const double w = w0 * std::sqrt(1.0 - zeta * zeta);
  const double t_end = (pi - std::atan2(2.0 * b * w, w0 * w0 - 2.0 * b * b)) / w;
  const double e = std::exp(-b * t_end) * (b * std::sin(w * t_end) - w * std::cos(w * t_end)) / w;
  return {e, t_end};
}
Analytic clipped_collision(double e_n, double k_n, double m) { return clipped_collision_of_ratio(dem::damping_ratio(e_n), k_n, m); }

struct Measured {
  double restitution;
  double duration;
};

/// Head-on collision of two free grains (no gravity), approach speed 2, at step dt = t_c / resolution.
Measured collide(double k_n, double d1, double d2, double resolution) {
  dem::Parameters p;
  p.k_n = k_n;
  p.gravity = 0.0;
  p.mu = 0.5;
  const double m_min = std::min(d1, d2) * std::min(d1, d2) * std::min(d1, d2);
  p.dt = dem::contact_time(k_n, m_min) / resolution;
  const double gap = 1e-3;
  dem::World world(p, {{0.0, 0.0, 1.0, 0.0, 0.0, d1, false}, {0.5 * (d1 + d2) + gap, 0.0, -1.0, 0.0, 0.0, d2, false}});
  std::int64_t first = -1, last = -1;
  for (std::int64_t s = 0; s < 2'000'000; ++s) {
    const double before = world.grain(0).vx;
    world.step();
    if (world.grain(0).vx != before) {
      if (first < 0) first = s;
      last = s;
    } else if (first >= 0) {
      break;  // the force is back to zero: the collision is over
    }
  }
  const double v_rel = world.grain(1).vx - world.grain(0).vx;
  // A step in which the force acted for part of the step counts whole: the duration is known to +-1 dt.
  return {v_rel / 2.0, static_cast<double>(last - first) * p.dt};
}

TEST(BinaryCollision, AnalyticClippedRestitutionIsAbout0883) {
  const Analytic a = clipped_collision(0.88, 2e5, 0.5);
  EXPECT_NEAR(a.restitution, 0.883, 0.001);
  // The unclipped oscillator (contact until h = 0) gives e_n exactly: check the formula's ingredients.
  const double zeta = dem::damping_ratio(0.88);
  EXPECT_NEAR(std::exp(-zeta * pi / std::sqrt(1 - zeta * zeta)), 0.88, 1e-12);
}

/// The restitution of a grain (d = 1) arriving at speed 1 on grain 0 (d = 1), a wall: held by
/// World::hold (its contacts absorbing or not) or given as fixed.
double rebound_on_wall(bool held, bool absorb) {
  dem::Parameters p;
  p.gravity = 0.0;
  p.dt = dem::contact_time(p.k_n, 1.0) / 200.0;
  dem::World world(p, {{0.0, 0.0, 0.0, 0.0, 0.0, 1.0, !held}, {1.001, 0.0, -1.0, 0.0, 0.0, 1.0, false}});
  if (held) world.hold(0);
  world.set_held_contacts_absorb(absorb);
  world.run(static_cast<std::int64_t>(0.01 / p.dt) + 2000);  // the gap, then ten contact times
  return world.grain(1).vx;
}

TEST(BinaryCollision, AHeldLayerAbsorbsWithTheImpedanceDashpotAndAWallDoesNot) {
  // World::set_held_contacts_absorb: a contact with a held grain takes gamma = sqrt(k_n m), damping
  // ratio 1/2 against the wall (reduced mass m), whose clipped restitution is the oscillator's
  // (clipped_collision_of_ratio); a held grain otherwise, and a fixed wall either way, keep e_n's.
  const dem::Parameters p;
  EXPECT_NEAR(rebound_on_wall(true, true), clipped_collision_of_ratio(0.5, p.k_n, 1.0).restitution, 0.005);
  EXPECT_LT(rebound_on_wall(true, true), 0.3);
  EXPECT_NEAR(rebound_on_wall(true, false), clipped_collision(0.88, p.k_n, 1.0).restitution, 0.005);
  EXPECT_NEAR(rebound_on_wall(false, true), clipped_collision(0.88, p.k_n, 1.0).restitution, 0.005);
}

struct Case {
  double k_n;
  double d1;
  double d2;
};

class Collision : public testing::TestWithParam<Case> {};

TEST_P(Collision, RestitutionWithinHalfAPercentOfTheLawAsImplemented) {
  const Case c = GetParam();
  const double m1 = c.d1 * c.d1 * c.d1, m2 = c.d2 * c.d2 * c.d2;
  const Analytic a = clipped_collision(0.88, c.k_n, m1 * m2 / (m1 + m2));
  // At dt = t_c/50 the velocity-Verlet error on e is well below the 0.5 % bound.
  const Measured m = collide(c.k_n, c.d1, c.d2, 50.0);
  EXPECT_NEAR(m.restitution, a.restitution, 0.005 * a.restitution);
  EXPECT_GT(m.restitution, 0.88);  // the clipping raises it above e_n
}

TEST_P(Collision, ContactDurationMatchesTheDampedOscillator) {
  const Case c = GetParam();
  const double m1 = c.d1 * c.d1 * c.d1, m2 = c.d2 * c.d2 * c.d2;
  const Analytic a = clipped_collision(0.88, c.k_n, m1 * m2 / (m1 + m2));
  const double resolution = 400.0;
  const Measured m = collide(c.k_n, c.d1, c.d2, resolution);
  const double dt = dem::contact_time(c.k_n, std::min(m1, m2)) / resolution;
  EXPECT_NEAR(m.duration, a.duration, 2.0 * dt);  // the step count is exact to +-1 step at each end
}

TEST(BinaryCollision, AFastGrainFromAfarCollidesAsTheLawSaysWithFewListRebuilds) {
  // At Fr = 80 from 10 d away, then apart: on half the 0.3 d skin the list is rebuilt every 19 steps
  // (162 times over these 3,257 steps); with each fast grain's own allowance (world.hpp,
  // assign_allowances) at most a tenth of that, and the collision must still be the law's, not a
  // missed contact (e would be -1).
  dem::Parameters p;
  p.gravity = 0.0;
  p.dt = dem::contact_time(p.k_n, 1.0) / 50.0;
  const double speed = 80.0;
  dem::World world(p, {{0.0, 0.0, 0.0, 0.0, 0.0, 1.0, false}, {11.0, 0.0, -speed, 0.0, 0.0, 1.0, false}});
  const auto flight_steps = static_cast<std::int64_t>(10.0 / speed / p.dt);
  world.run(flight_steps + 2000);  // the collision lasts some 50 steps
  const Analytic a = clipped_collision(0.88, p.k_n, 0.5);
  const double e = (world.grain(1).vx - world.grain(0).vx) / speed;  // separating over approaching
  EXPECT_NEAR(e, a.restitution, 0.005 * a.restitution);
  EXPECT_LT(world.rebuild_count(), 15);
}

INSTANTIATE_TEST_SUITE_P(StiffnessesAndSizes, Collision,
                         testing::Values(Case{2e5, 1.0, 1.0}, Case{2e7, 1.0, 1.0}, Case{2e5, 1.2, 0.8},
                                         Case{2e7, 0.8, 1.2}));

}  // namespace
