#include "packing.hpp"

#include "common/random.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

namespace protocol {
namespace {

using std::numbers::pi;

bool is_bed_grain(const dem::Grain& g) { return !g.fixed; }

/// Mean kinetic energy per mobile grain.
double mean_kinetic_energy(const dem::World& world, std::size_t mobile) {
  return mobile ? world.kinetic_energy() / static_cast<double>(mobile) : 0.0;
}

/// Runs until the mean kinetic energy per bed grain stays below `rest` (checked once per time unit,
/// and not before `min_time`), or throws once `max_time` has passed.
void relax(dem::World& world, std::size_t mobile, double rest, double min_time, double max_time,
           const Progress& progress, const char* stage) {
  const auto steps_per_unit = static_cast<std::int64_t>(std::ceil(1.0 / world.parameters().dt));
  const double start = world.time();
  for (;;) {
    world.run(steps_per_unit);
    const double elapsed = world.time() - start;
    const double ke = mean_kinetic_energy(world, mobile);
    if (progress) progress(world.time(), ke);
    if (elapsed >= min_time && ke < rest) return;
    if (elapsed > max_time) {
      std::ostringstream msg;
      msg << stage << ": the bed did not come to rest within " << max_time << " time units (mean kinetic energy "
          << ke << " m g d per grain, threshold " << rest << ")";
      throw dem::Error(msg.str());
    }
  }
}

void check_spec(const PackingSpec& s) {
  auto fail = [](const std::string& what) { throw dem::Error("packing: " + what); };
  if (!(s.width >= 4.0 * s.max_diameter)) fail("width must be at least 4 grain diameters");
  if (!(s.fill_height > 0.0)) fail("fill_height must be > 0");
  if (!(s.wall_diameter > 0.0)) fail("wall_diameter must be > 0");
  if (!(s.min_diameter > 0.0 && s.max_diameter >= s.min_diameter)) fail("need 0 < min_diameter <= max_diameter");
  if (!(s.rest_energy > 0.0)) fail("rest_energy must be > 0");
  if (!(s.max_time > 0.0)) fail("max_time must be > 0");
}

/// Fixed wall grains: a bottom row whose tops are at z = 0 and two side columns whose inner faces are
/// at x = 0 and x = width, up to `height`.
std::vector<dem::Grain> walls(double width, double d_wall, double height) {
  std::vector<dem::Grain> out;
  const double r = 0.5 * d_wall;
  const auto n_bottom = static_cast<int>(std::ceil(width / d_wall));
  const double pitch = width / n_bottom;  // touching or nearly: no gap a bed grain could fall through
  for (int k = -1; k <= n_bottom; ++k) out.push_back({(k + 0.5) * pitch, -r, 0, 0, 0, d_wall, true});
  for (double z = r; z - r < height; z += d_wall) {
    out.push_back({-r, z, 0, 0, 0, d_wall, true});
    out.push_back({width + r, z, 0, 0, 0, d_wall, true});
  }
  return out;
}

}  // namespace

double surface_tension(const Cohesion& c) { return c.co / pi; }

double bridge_volume(const Cohesion& c) {
  return c.omega * (pi / 6.0) * c.density_ratio / (0.5 * c.bridges_per_grain);
}

Packing build_packing(const PackingSpec& spec, const Progress& progress) {
  check_spec(spec);
  const double d_lo = spec.min_diameter, d_hi = spec.max_diameter;
  const double mean_sq = (d_lo * d_lo + d_lo * d_hi + d_hi * d_hi) / 3.0;  // <d^2> of a uniform diameter
  const std::size_t n = spec.grains ? spec.grains
                                    : static_cast<std::size_t>(std::lround(0.8 * spec.width * spec.fill_height /
                                                                           (pi * mean_sq / 4.0)));
  // The rain: a loose lattice of grains with random sizes, jitter and small velocities, released at
  // once above the box floor. Spacing leaves a gap around the largest grain.
  common::Random rng(spec.seed);
  const double pitch = 1.1 * d_hi;
  const auto per_row = static_cast<std::size_t>(std::floor(spec.width / pitch));
  const double dx = spec.width / static_cast<double>(per_row);
  const double jitter = 0.5 * (dx - 1.05 * d_hi);
  std::vector<dem::Grain> bed;
  for (std::size_t k = 0; k < n; ++k) {
    dem::Grain g;
    g.diameter = rng.uniform(d_lo, d_hi);
    g.x = (static_cast<double>(k % per_row) + 0.5) * dx + rng.uniform(-jitter, jitter);
    g.z = 0.5 * d_hi + 0.05 + static_cast<double>(k / per_row) * pitch;
    g.vx = rng.uniform(-0.1, 0.1);
    g.vz = rng.uniform(-0.1, 0.1);
    bed.push_back(g);
  }
  const double column_top = bed.back().z + d_hi;
  std::vector<dem::Grain> grains = walls(spec.width, spec.wall_diameter, column_top + spec.wall_diameter);
  const std::size_t n_walls = grains.size();
  grains.insert(grains.end(), bed.begin(), bed.end());

  dem::Parameters params = spec.dem;
  params.surface_tension = 0.0;
  params.bridge_volume = 0.0;
  dem::World world(params, grains);
  const double fall_time = std::sqrt(2.0 * column_top / params.gravity);
  relax(world, n, spec.rest_energy, 2.0 * fall_time, spec.max_time, progress, "pluviation");

  Packing out;
  out.spec = spec;
  out.dem = params;
  out.relax_time = world.time();
  // Keep the side walls only up to two wall grains above the bed: the rest held the rain in.
  std::vector<dem::Grain> settled = world.grains();
  double top = 0.0;
  for (std::size_t i = n_walls; i < settled.size(); ++i) top = std::max(top, settled[i].z + 0.5 * settled[i].diameter);
  for (std::size_t i = 0; i < settled.size(); ++i) {
    const dem::Grain& g = settled[i];
    if (i >= n_walls || g.z - 0.5 * g.diameter < top + spec.wall_diameter) out.grains.push_back(g);
  }
  return out;
}

Packing activate_cohesion(const Packing& dry, const Cohesion& cohesion, double k_n, double dt, double mu,
                          const Progress& progress) {
  Packing out = dry;
  out.cohesion = cohesion;
  out.dem.k_n = k_n;
  out.dem.dt = dt;
  out.dem.mu = mu;
  out.dem.surface_tension = surface_tension(cohesion);
  out.dem.bridge_volume = bridge_volume(cohesion);
  out.bridges.clear();
  dem::World world(out.dem, out.grains);
  world.set_bridges_forming(out.dem.surface_tension > 0.0);
  const auto mobile = static_cast<std::size_t>(std::count_if(out.grains.begin(), out.grains.end(), is_bed_grain));
  relax(world, mobile, dry.spec.rest_energy, 5.0, dry.spec.max_time, progress, "cohesion activation");
  out.grains = world.grains();
  out.bridges = world.bridges();
  out.relax_time = dry.relax_time + world.time();
  return out;
}

dem::World load_world(const Packing& packing) {
  dem::World world(packing.dem, packing.grains);
  if (packing.dem.surface_tension > 0.0) {
    world.set_bridges_forming(true);
    world.restore_bridges(packing.bridges);
  }
  return world;
}

PackingStats measure(const Packing& packing) {
  PackingStats s;
  const auto& grains = packing.grains;
  const double width = packing.spec.width;
  // Surface: the top of the highest grain in each 2 d wide column.
  const auto columns = static_cast<std::size_t>(std::max(1.0, std::floor(width / 2.0)));
  std::vector<double> tops(columns, 0.0);
  for (const auto& g : grains) {
    if (g.fixed) continue;
    // A grain wedged between wall grains may sit a little outside [0, width): it is in the edge column.
    const double x = std::clamp(g.x, 0.0, width);
    const auto c = std::min(columns - 1, static_cast<std::size_t>(x / (width / static_cast<double>(columns))));
    tops[c] = std::max(tops[c], g.z + 0.5 * g.diameter);
    ++s.bed_grains;
    s.overall_fraction += pi * g.diameter * g.diameter / 4.0;
  }
  double sum = 0.0;
  for (double t : tops) sum += t;
  s.surface_height = sum / static_cast<double>(columns);
  s.overall_fraction /= width * s.surface_height;
  // Bulk window: 3 d from the walls and the floor, 3 d below the surface.
  const double x0 = 3.0, x1 = width - 3.0, z0 = 3.0, z1 = s.surface_height - 3.0;
  double area = 0.0;
  std::size_t in_window = 0, contact_ends = 0;
  for (std::size_t i = 0; i < grains.size(); ++i) {
    const auto& g = grains[i];
    if (g.fixed || g.x < x0 || g.x > x1 || g.z < z0 || g.z > z1) continue;
    area += pi * g.diameter * g.diameter / 4.0;
    ++in_window;
    for (std::size_t j = 0; j < grains.size(); ++j) {
      if (j == i) continue;
      const double reach = 0.5 * (g.diameter + grains[j].diameter);
      const double ddx = grains[j].x - g.x, ddz = grains[j].z - g.z;
      if (ddx * ddx + ddz * ddz < reach * reach) ++contact_ends;
    }
  }
  s.volume_fraction = z1 > z0 ? area / ((x1 - x0) * (z1 - z0)) : 0.0;
  s.mean_coordination = in_window ? static_cast<double>(contact_ends) / static_cast<double>(in_window) : 0.0;
  return s;
}

}  // namespace protocol
