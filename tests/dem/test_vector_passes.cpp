// The engine's vectorised passes (pair_geometry.hpp, integration.hpp) give the bits of the plain
// scalar formulas they replace, on the clone this processor runs, including a tail shorter than a
// vector: no fused multiply-add, no approximate square root or reciprocal crept in. Campaign results
// then do not depend on which processor ran them. (This file is compiled without FMA contraction, so
// that the references below are the plain formulas too.) Runs with FP traps on (main.cpp): the
// passes raise nothing on the entries out of reach.
#include "dem/integration.hpp"
#include "dem/pair_geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

namespace {

TEST(VectorPasses, PairGeometryIsTheScalarFormulaBitForBit) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> position(0.0, 12.0), size(0.8, 1.2);
  const int grains = 400;
  std::vector<double> x(grains), z(grains);
  for (int g = 0; g < grains; ++g) x[g] = position(rng), z[g] = position(rng);
  std::vector<std::int32_t> pi, pj;
  std::vector<double> sum_r;
  std::vector<std::uint8_t> bonded;
  for (int i = 0; i < grains; ++i) {
    for (int j = i + 1; j < grains; ++j) {
      if (std::hypot(x[j] - x[i], z[j] - z[i]) > 1.6) continue;  // a neighbour list's worth
      pi.push_back(i);
      pj.push_back(j);
      sum_r.push_back(size(rng));
      bonded.push_back(rng() % 3 == 0 ? 1 : 0);
    }
  }
  const std::size_t count = pi.size() - pi.size() % 8 - 3;  // a tail of 5, shorter than any vector
  ASSERT_LE(count, pi.size());
  ASSERT_GT(count, 500u);
  std::vector<double> nx(count), nz(count), overlap(count);
  std::vector<std::uint8_t> in_reach(count);
  const double rupture = 0.19;
  dem::PairGeometryPass pass{x.data(), z.data(), count, pi.data(), pj.data(), sum_r.data(), bonded.data(), rupture,
                             nx.data(), nz.data(), overlap.data(), in_reach.data()};
  dem::compute_pair_geometry(pass);

  std::size_t reached = 0, touching = 0;
  for (std::size_t k = 0; k < count; ++k) {
    const double dx = x[pj[k]] - x[pi[k]], dz = z[pj[k]] - z[pi[k]];
    const double r2 = dx * dx + dz * dz;
    const double reach = bonded[k] ? sum_r[k] + rupture : sum_r[k];
    const double r = std::sqrt(r2);
    ASSERT_EQ(in_reach[k] != 0, r2 < reach * reach) << "entry " << k;
    ASSERT_EQ(overlap[k], sum_r[k] - r) << "entry " << k;
    ASSERT_EQ(nx[k], dx * (1.0 / r)) << "entry " << k;
    ASSERT_EQ(nz[k], dz * (1.0 / r)) << "entry " << k;
    reached += in_reach[k];
    touching += overlap[k] > 0.0;
  }
  // The draw holds every kind of entry: touching, bridged beyond contact, out of reach.
  EXPECT_GT(touching, 0u);
  EXPECT_GT(reached, touching);
  EXPECT_LT(reached, count);
}

TEST(VectorPasses, HalfKickAndDriftAreTheScalarFormulasBitForBit) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> normal(0.0, 1.0);
  const std::size_t n = 1003;
  std::vector<double> fx(n), fz(n), tq(n), inv_m(n), inv_i(n), gravity(n), vx(n), vz(n), w(n), x(n), z(n);
  for (std::size_t i = 0; i < n; ++i) {
    fx[i] = 50 * normal(rng), fz[i] = 50 * normal(rng), tq[i] = 5 * normal(rng);
    const bool wall = i % 17 == 0;
    inv_m[i] = wall ? 0.0 : 1.0 + 0.1 * normal(rng);
    inv_i[i] = wall ? 0.0 : 10.0 + normal(rng);
    gravity[i] = wall ? 0.0 : 1.0;
    vx[i] = 3 * normal(rng), vz[i] = 3 * normal(rng), w[i] = normal(rng);
    x[i] = 40 * normal(rng), z[i] = 40 * normal(rng);
  }
  const double half_dt = 0.5e-4, dt = 1e-4;
  std::vector<double> kvx = vx, kvz = vz, kw = w;
  dem::half_kick(n, half_dt, fx.data(), fz.data(), tq.data(), inv_m.data(), inv_i.data(), gravity.data(), kvx.data(),
                 kvz.data(), kw.data());
  for (std::size_t i = 0; i < n; ++i) {
    ASSERT_EQ(kvx[i], vx[i] + half_dt * fx[i] * inv_m[i]) << i;
    ASSERT_EQ(kvz[i], vz[i] + half_dt * (fz[i] * inv_m[i] - gravity[i])) << i;
    ASSERT_EQ(kw[i], w[i] + half_dt * tq[i] * inv_i[i]) << i;
  }

  // Built where they stand: one step moves none beyond a trigger of 1e-4 d^2 (|v| dt < 0.01 d), ...
  std::vector<double> trigger(n, 1e-4);
  std::vector<double> dx_ = x, dz_ = z;
  const std::vector<double> x_built = x, z_built = z;
  dem::DriftCheck check = dem::drift(n, dt, trigger.data(), kvx.data(), kvz.data(), kw.data(), x_built.data(), z_built.data(),
                                     dx_.data(), dz_.data());
  for (std::size_t i = 0; i < n; ++i) {
    ASSERT_EQ(dx_[i], x[i] + dt * kvx[i]) << i;
    ASSERT_EQ(dz_[i], z[i] + dt * kvz[i]) << i;
  }
  EXPECT_FALSE(check.moved_far);
  EXPECT_FALSE(check.broken);
  // ... the last grain alone built 0.02 d away is beyond it, and the last grain's rotation alone made
  // infinite breaks the step: both found in the tail.
  std::vector<double> moved_built = x_built;
  moved_built[n - 1] -= 0.02;
  std::vector<double> again_x = x, again_z = z;
  check = dem::drift(n, dt, trigger.data(), kvx.data(), kvz.data(), kw.data(), moved_built.data(), z_built.data(),
                     again_x.data(), again_z.data());
  EXPECT_TRUE(check.moved_far);
  EXPECT_FALSE(check.broken);
  // Each grain has its own trigger: with room for 0.03 d, that grain has not moved far.
  trigger[n - 1] = 9e-4;
  again_x = x, again_z = z;
  check = dem::drift(n, dt, trigger.data(), kvx.data(), kvz.data(), kw.data(), moved_built.data(), z_built.data(),
                     again_x.data(), again_z.data());
  EXPECT_FALSE(check.moved_far);
  kw[n - 1] = std::numeric_limits<double>::infinity();
  check = dem::drift(n, dt, trigger.data(), kvx.data(), kvz.data(), kw.data(), x_built.data(), z_built.data(), x.data(),
                     z.data());
  EXPECT_TRUE(check.broken);
}

}  // namespace
