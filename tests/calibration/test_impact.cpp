// The impact protocol on a small bed: the outcome of a strong impact, and the two ejection references
// (the grain's own height, PHYSICS.md; the bed surface, the paper's text).
#include "protocol/impact.hpp"
#include "protocol/impact_observer.hpp"
#include "protocol/packing.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace {

const dem::World& small_bed() {
  static const dem::World world = [] {
    protocol::PackingSpec spec;
    spec.width = 16.0;
    spec.fill_height = 8.0;
    spec.seed = 11;
    return protocol::load_world(protocol::build_packing(spec));
  }();
  return world;
}

std::set<std::size_t> ejected(const results::ImpactOutcome& o) {
  std::set<std::size_t> s;
  for (const auto& e : o.ejecta) s.insert(e.grain);
  return s;
}

TEST(Impact, StrongNormalImpactSplashesAndEndsEarly) {
  protocol::MeasureSpec m;
  const results::ImpactOutcome o = protocol::run_impact(small_bed(), {60.0, 90.0, 8.0, 1.0}, m);
  EXPECT_TRUE(o.ended_early);
  EXPECT_LT(o.end_time, m.max_time);
  EXPECT_GT(o.ejecta.size(), 5u);
  for (const auto& e : o.ejecta) {
    EXPECT_GT(e.vz, 0.0) << "an ejectum leaves upward";
    EXPECT_GE(e.launch_time, 0.0);
    EXPECT_NEAR(e.speed, std::hypot(e.vx, e.vz), 1e-12);
  }
}

TEST(Impact, AnActiveRegionDeeperThanTheBedHoldsNothingAndAShallowOneHoldsTheDeepBed) {
  const protocol::ImpactSpec impact{40.0, 40.0, 8.0, 1.0};
  protocol::MeasureSpec whole, deep, shallow;
  deep.active_depth = 100.0;  // deeper than the 8 d bed: the same impact to the bit
  const results::ImpactOutcome a = protocol::run_impact(small_bed(), impact, whole);
  const results::ImpactOutcome b = protocol::run_impact(small_bed(), impact, deep);
  EXPECT_EQ(a.rebound, b.rebound);
  EXPECT_EQ(a.e, b.e);
  EXPECT_EQ(a.end_time, b.end_time);
  EXPECT_EQ(ejected(a), ejected(b));
  // Held 2 d below the top, the grains beneath are walls: none of them is ever ejected, and the bed
  // still stops the impactor (an outcome, within the time bound).
  dem::World world = protocol::start_impact(small_bed(), impact);
  auto walls = [](const std::vector<dem::Grain>& gs) {
    return std::count_if(gs.begin(), gs.end(), [](const dem::Grain& g) { return g.fixed; });
  };
  const auto before = walls(world.grains());
  protocol::hold_deep_bed(world, 2.0);
  const auto grains = world.grains();
  const auto after = walls(grains);
  EXPECT_GT(after, before + 20);
  double top = 0.0;
  for (std::size_t i = 0; i + 1 < grains.size(); ++i) {
    if (!small_bed().grain(i).fixed) top = std::max(top, grains[i].z + 0.5 * grains[i].diameter);
  }
  for (std::size_t i = 0; i + 1 < grains.size(); ++i) {
    if (small_bed().grain(i).fixed) continue;
    EXPECT_EQ(grains[i].fixed, grains[i].z < top - 2.0) << "grain " << i;
  }
  shallow.active_depth = 2.0;
  const results::ImpactOutcome c = protocol::run_impact(small_bed(), impact, shallow);
  EXPECT_LT(c.end_time, shallow.max_time);
  for (const auto& e : c.ejecta) EXPECT_FALSE(grains[e.grain].fixed) << "a held grain was ejected";
}

TEST(Impact, SurfaceReferenceCountsASubsetOfTheGrainReference) {
  // The surface above a grain is at least its own top, so every grain counted against the surface is
  // also counted against its own height; grains lifted from below the surface make the difference.
  protocol::MeasureSpec grain, surface;
  surface.reference = protocol::EjectionReference::surface;
  std::size_t n_grain = 0, n_surface = 0;
  for (double x : {6.5, 8.0, 9.5}) {
    const auto a = ejected(protocol::run_impact(small_bed(), {60.0, 40.0, x, 1.0}, grain));
    const auto b = ejected(protocol::run_impact(small_bed(), {60.0, 40.0, x, 1.0}, surface));
    EXPECT_TRUE(std::includes(a.begin(), a.end(), b.begin(), b.end())) << "x = " << x;
    n_grain += a.size();
    n_surface += b.size();
  }
  EXPECT_GT(n_surface, 0u);
  EXPECT_LT(n_surface, n_grain);
}

TEST(Impact, RefusesImpossibleImpacts) {
  protocol::MeasureSpec m;
  EXPECT_THROW(protocol::run_impact(small_bed(), {-1.0, 40.0, 8.0, 1.0}, m), dem::Error);
  EXPECT_THROW(protocol::run_impact(small_bed(), {20.0, 95.0, 8.0, 1.0}, m), dem::Error);
}

}  // namespace
