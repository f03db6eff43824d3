// Statics: a grain resting on a wall grain sinks by m g / k_n (Eq. 1 at rest).
#include "dem/world.hpp"

#include <gtest/gtest.h>

namespace {

TEST(Statics, RestingOverlapIsWeightOverStiffness) {
  for (double k_n : {2e5, 2e6}) {
    for (double d : {0.8, 1.0, 1.2}) {
      dem::Parameters p;
      p.k_n = k_n;
      p.dt = dem::contact_time(k_n, d * d * d) / 40.0;
      dem::World world(p, {{0.0, 0.0, 0, 0, 0, 2.0, true}, {0.0, 1.0 + 0.5 * d, 0, 0, 0, d, false}});
      world.run(static_cast<std::int64_t>(20.0 / p.dt / 10.0));  // 2 time units: the ringing has decayed
      const double overlap = 1.0 + 0.5 * d - world.grain(1).z;
      const double expected = world.mass(1) / k_n;  // m g / k_n with g = 1
      EXPECT_NEAR(overlap, expected, 1e-3 * expected) << "k_n " << k_n << ", d " << d;
      EXPECT_EQ(world.grain(1).x, 0.0);  // centred: no tangential force ever arises
    }
  }
}

TEST(Statics, AHeldGrainStaysPutAndCarriesAGrainAsAWallWould) {
  // World::hold (the impact protocol's active region): grain 0, mobile until held, then a wall; the
  // grain resting on it comes to the same overlap m g / k_n as on a wall, and grain 0 never moves.
  dem::Parameters p;
  p.dt = dem::contact_time(p.k_n, 1.0) / 40.0;
  dem::World world(p, {{0.0, 0.0, 0.3, -0.2, 1.0, 2.0, false}, {0.0, 1.5, 0, 0, 0, 1.0, false}});
  world.hold(0);
  EXPECT_TRUE(world.grain(0).fixed);
  EXPECT_EQ(world.grain(0).vx, 0.0);
  world.run(static_cast<std::int64_t>(2.0 / p.dt));
  EXPECT_EQ(world.grain(0).x, 0.0);
  EXPECT_EQ(world.grain(0).z, 0.0);
  const double overlap = 1.5 - world.grain(1).z;
  EXPECT_NEAR(overlap, world.mass(1) / p.k_n, 1e-3 * world.mass(1) / p.k_n);
}

}  // namespace
