// The packing protocol (Sec. II, Fig. 1, Appendix A): the 40 d bed, cohesion activation at high and
// low stiffness K = k_n / Gamma, determinism and the packing file round trip.
#include "protocol/packing.hpp"
#include "protocol/packing_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

namespace {

using std::numbers::pi;

/// The paper's box, built once for the tests that measure it.
const protocol::Packing& bed40() {
  static const protocol::Packing packing = [] {
    protocol::PackingSpec spec;
    spec.seed = 1;
    return protocol::build_packing(spec);
  }();
  return packing;
}

bool same_grains(const protocol::Packing& a, const protocol::Packing& b) {
  if (a.grains.size() != b.grains.size()) return false;
  for (std::size_t i = 0; i < a.grains.size(); ++i) {
    const auto &g = a.grains[i], &h = b.grains[i];
    if (g.x != h.x || g.z != h.z || g.vx != h.vx || g.vz != h.vz || g.w != h.w || g.diameter != h.diameter ||
        g.fixed != h.fixed) {
      return false;
    }
  }
  return a.bridges == b.bridges;
}

protocol::PackingSpec small_box(std::uint64_t seed) {
  protocol::PackingSpec spec;
  spec.width = 10.0;
  spec.fill_height = 8.0;
  spec.seed = seed;
  return spec;
}

TEST(Packing, Box40dHasAbout1600GrainsAtTheBulkFractionAndCoordinationOfTheBed) {
  const protocol::PackingStats s = protocol::measure(bed40());
  // N = 0.8 x 40 x 40 / (pi <d^2> / 4) with <d^2> = 1.0133 for d uniform in [0.8, 1.2].
  EXPECT_EQ(s.bed_grains, 1608u);
  EXPECT_NEAR(s.surface_height, 40.0, 2.0);
  // The paper reports 0.80 and "very close to 4". This engine's beds come out denser, about 0.84 in
  // the bulk (docs/dem.md discusses why: the friction law has no static branch, so slow creep during
  // relaxation drives the bed towards the frictionless random close packing of disks, 0.84, whose
  // isostatic coordination is 4). Bounds are wide enough for other seeds, tight enough to catch a
  // loose or crystallised bed.
  EXPECT_GT(s.volume_fraction, 0.78);
  EXPECT_LT(s.volume_fraction, 0.86);
  EXPECT_NEAR(s.mean_coordination, 4.0, 0.3);
  RecordProperty("volume_fraction", std::to_string(s.volume_fraction));
  RecordProperty("overall_fraction", std::to_string(s.overall_fraction));
  RecordProperty("coordination", std::to_string(s.mean_coordination));
}

TEST(Packing, CohesionAtHighStiffnessKeepsTheVolumeFraction) {
  // Appendix A: for K = k_n / Gamma >= 5e3 the packing keeps its volume fraction. Co = 10 at
  // k_n = 2e5: Gamma = Co / pi, K = 6.3e4.
  const protocol::Packing wet = protocol::activate_cohesion(bed40(), {10.0, 0.01}, 2e5, 1e-4, 0.5);
  const double before = protocol::measure(bed40()).volume_fraction;
  const double after = protocol::measure(wet).volume_fraction;
  EXPECT_LT(std::fabs(after - before) / before, 0.01);
  EXPECT_GT(wet.bridges.size(), 3000u) << "bridges on every contact: about 2 per grain";
}

TEST(Packing, CohesionAtLowStiffnessCompactsTheBed) {
  // K = 62.8 (Co = 1e4 at k_n = 2e5), the paper's Fig. 12b: the capillary pull compresses the soft
  // grains and the volume fraction rises measurably (by more than 0.5 %, ten times the change at high K).
  const protocol::Packing wet = protocol::activate_cohesion(bed40(), {1e4, 0.01}, 2e5, 1e-4, 0.5);
  const double before = protocol::measure(bed40()).volume_fraction;
  const double after = protocol::measure(wet).volume_fraction;
  EXPECT_GT((after - before) / before, 0.005);
}

TEST(Packing, SameSeedSamePackingBitForBit) {
  const protocol::Packing a = protocol::build_packing(small_box(7));
  const protocol::Packing b = protocol::build_packing(small_box(7));
  const protocol::Packing c = protocol::build_packing(small_box(8));
  EXPECT_TRUE(same_grains(a, b));
  EXPECT_FALSE(same_grains(a, c));
}

TEST(Packing, FileRoundTripIsExactAndRunsIdentically) {
  const protocol::Packing dry = protocol::build_packing(small_box(3));
  const protocol::Packing wet = protocol::activate_cohesion(dry, {20.0, 0.02}, 2e5, 1e-4, 0.5);
  ASSERT_FALSE(wet.bridges.empty());
  const std::string path = testing::TempDir() + "packing_roundtrip.pack";
  protocol::save_packing(wet, path);
  const protocol::Packing back = protocol::load_packing(path);
  EXPECT_TRUE(same_grains(wet, back));
  EXPECT_EQ(back.cohesion.co, 20.0);
  EXPECT_EQ(back.dem.surface_tension, wet.dem.surface_tension);
  EXPECT_EQ(back.spec.seed, 3u);
  // Two worlds loaded from the file evolve identically, bridges included.
  dem::World one = protocol::load_world(back), two = protocol::load_world(protocol::load_packing(path));
  EXPECT_EQ(one.bridges(), wet.bridges);
  one.run(2000);
  two.run(2000);
  EXPECT_EQ(one.grains().back().z, two.grains().back().z);
  EXPECT_EQ(one.bridges(), two.bridges());
  std::remove(path.c_str());
}

TEST(Packing, BrokenFileNamesTheLine) {
  const std::string path = testing::TempDir() + "broken.pack";
  {
    std::FILE* f = std::fopen(path.c_str(), "w");
    std::fputs("splash-dem-packing 1\nseed 1 0\ndem.k_n banana\n", f);
    std::fclose(f);
  }
  try {
    protocol::load_packing(path);
    FAIL();
  } catch (const dem::Error& e) {
    EXPECT_NE(std::string(e.what()).find("broken.pack:3: 'banana' is not a number"), std::string::npos) << e.what();
  }
  std::remove(path.c_str());
}

TEST(Packing, CohesionUnitsFollowEqs4To7) {
  // F_c^max = pi d Gamma = Co m g, and Omega = 1 % gives V_l = 6.5e-3 d^3, xi = 0.187 d (PHYSICS.md).
  EXPECT_NEAR(pi * protocol::surface_tension({10.0, 0.0}), 10.0, 1e-12);
  EXPECT_NEAR(protocol::bridge_volume({0.0, 0.01}), 6.545e-3, 1e-6);
  EXPECT_NEAR(std::cbrt(protocol::bridge_volume({0.0, 0.01})), 0.187, 1e-3);
}

}  // namespace
