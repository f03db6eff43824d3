#include "world.hpp"

#include "contact.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

namespace dem {
namespace {

using std::numbers::pi;

std::string fmt(double x) {
  std::ostringstream os;
  os.precision(17);
  os << x;
  return os.str();
}

[[noreturn]] void bad_parameter(const char* name, double value, const std::string& rule) {
  throw Error(std::string("parameter ") + name + " = " + fmt(value) + " is invalid: " + rule);
}

}  // namespace

double contact_time(double k_n, double lightest_mass) { return pi * std::sqrt(lightest_mass / (2.0 * k_n)); }

World::World(const Parameters& parameters, const std::vector<Grain>& grains) : params_(parameters) {
  validate();
  zeta_ = damping_ratio(params_.e_n);
  rupture_ = std::cbrt(params_.bridge_volume);
  for (const Grain& g : grains) add_grain(g);
  validate();  // again, now that the lightest grain is known (dt against t_c)
}

void World::validate() const {
  const Parameters& p = params_;
  if (!(p.k_n > 0.0 && std::isfinite(p.k_n))) bad_parameter("k_n", p.k_n, "must be finite and > 0");
  if (!(p.e_n > 0.0 && p.e_n <= 1.0)) bad_parameter("e_n", p.e_n, "must be in (0, 1]");
  if (!(p.mu >= 0.0 && std::isfinite(p.mu))) bad_parameter("mu", p.mu, "must be finite and >= 0");
  if (!(p.gamma_t_ratio >= 0.0 && std::isfinite(p.gamma_t_ratio))) bad_parameter("gamma_t_ratio", p.gamma_t_ratio, "must be >= 0");
  if (!(p.dt > 0.0 && std::isfinite(p.dt))) bad_parameter("dt", p.dt, "must be finite and > 0");
  if (!std::isfinite(p.gravity)) bad_parameter("gravity", p.gravity, "must be finite");
  if (!(p.density > 0.0 && std::isfinite(p.density))) bad_parameter("density", p.density, "must be finite and > 0");
  if (!(p.surface_tension >= 0.0 && std::isfinite(p.surface_tension))) bad_parameter("surface_tension", p.surface_tension, "must be >= 0");
  if (!(p.bridge_volume >= 0.0 && std::isfinite(p.bridge_volume))) bad_parameter("bridge_volume", p.bridge_volume, "must be >= 0");
  if (!(p.skin > 0.0 && std::isfinite(p.skin))) bad_parameter("skin", p.skin, "must be finite and > 0");
  if (!(p.max_overlap > 0.0 && p.max_overlap <= 1.0)) bad_parameter("max_overlap", p.max_overlap, "must be in (0, 1]");
  double lightest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < mass_.size(); ++i) {
    if (inv_mass_[i] > 0.0) lightest = std::min(lightest, mass_[i]);
  }
  if (std::isfinite(lightest)) {
    const double t_c = contact_time(p.k_n, lightest);
    if (p.dt > t_c / 20.0) {
      throw Error("dt = " + fmt(p.dt) + " does not resolve a contact: it must be <= t_c/20 = " + fmt(t_c / 20.0) +
                  " (t_c = pi sqrt(m_min/(2 k_n)) = " + fmt(t_c) + " for k_n = " + fmt(p.k_n) +
                  " and the lightest grain, m = " + fmt(lightest) + ")");
    }
  }
}

std::size_t World::add_grain(const Grain& g) {
  if (!(g.diameter > 0.0 && std::isfinite(g.diameter))) bad_parameter("diameter", g.diameter, "must be finite and > 0");
  for (double v : {g.x, g.z, g.vx, g.vz, g.w}) {
    if (!std::isfinite(v)) throw Error("grain " + std::to_string(x_.size()) + " has a non-finite position or velocity");
  }
  const double r = 0.5 * g.diameter;
  const double m = params_.density * pi * g.diameter * g.diameter * g.diameter / 6.0;
  x_.push_back(g.x);
  z_.push_back(g.z);
  vx_.push_back(g.fixed ? 0.0 : g.vx);
  vz_.push_back(g.fixed ? 0.0 : g.vz);
  w_.push_back(g.fixed ? 0.0 : g.w);
  fx_.push_back(0.0);
  fz_.push_back(0.0);
  tq_.push_back(0.0);
  radius_.push_back(r);
  mass_.push_back(m);
  inv_mass_.push_back(g.fixed ? 0.0 : 1.0 / m);
  inv_inertia_.push_back(g.fixed ? 0.0 : 1.0 / (0.4 * m * r * r));  // sphere: I = m d^2 / 10
  x_built_.push_back(g.x);
  z_built_.push_back(g.z);
  rebuild_needed_ = true;
  if (!g.fixed && steps_ > 0) validate();
  return x_.size() - 1;
}

void World::set_velocity(std::size_t i, double vx, double vz, double w) {
  if (inv_mass_[i] == 0.0) return;  // walls do not move
  vx_[i] = vx;
  vz_[i] = vz;
  w_[i] = w;
}

void World::set_capillary(double surface_tension, double bridge_volume) {
  params_.surface_tension = surface_tension;
  params_.bridge_volume = bridge_volume;
  validate();
  rupture_ = std::cbrt(bridge_volume);
  rebuild_needed_ = true;  // cut-offs and f_max change
}

void World::set_bridges_forming(bool forming) { bridges_forming_ = forming; }

void World::restore_bridges(const std::vector<std::pair<std::size_t, std::size_t>>& pairs) {
  rebuild();
  for (const auto& [i, j] : pairs) {
    bool found = false;
    if (i < j && j < size()) {
      for (std::int32_t k = list_.start[i]; k < list_.start[i + 1]; ++k) {
        Pair& p = list_.entries[static_cast<std::size_t>(k)];
        if (static_cast<std::size_t>(p.j) != j) continue;
        const double gap = std::hypot(x_[j] - x_[i], z_[j] - z_[i]) - p.sum_r;
        found = gap <= rupture_;
        p.bonded = found ? 1 : 0;
      }
    }
    if (!found) {
      throw Error("cannot restore a bridge between grains " + std::to_string(i) + " and " + std::to_string(j) +
                  ": no such pair within the rupture distance " + fmt(rupture_));
    }
  }
  compute_forces();
}

double World::cutoff_extra() const { return (params_.surface_tension > 0.0 ? rupture_ : 0.0) + params_.skin; }

Grain World::grain(std::size_t i) const {
  return {x_[i], z_[i], vx_[i], vz_[i], w_[i], 2.0 * radius_[i], inv_mass_[i] == 0.0};
}

std::vector<Grain> World::grains() const {
  std::vector<Grain> out;
  out.reserve(size());
  for (std::size_t i = 0; i < size(); ++i) out.push_back(grain(i));
  return out;
}

// ---- neighbour list ---------------------------------------------------------------------------------

void World::rebuild() {
  const std::size_t n = size();
  std::swap(list_, old_list_);
  list_.start.assign(n + 1, 0);
  list_.entries.clear();
  if (n == 0) return;

  double max_r = 0.0, x0 = x_[0], x1 = x_[0], z0 = z_[0], z1 = z_[0];
  for (std::size_t i = 0; i < n; ++i) {
    max_r = std::max(max_r, radius_[i]);
    x0 = std::min(x0, x_[i]);
    x1 = std::max(x1, x_[i]);
    z0 = std::min(z0, z_[i]);
    z1 = std::max(z1, z_[i]);
  }
  // Cells at least one cut-off wide, so every partner lies in the 3x3 block around a grain. A grain far
  // away (an ejectum in flight) would blow up the grid: cap the cell count by widening the cells.
  double cell = 2.0 * max_r + cutoff_extra();
  constexpr double max_cells = 4.0e6;
  while (((x1 - x0) / cell + 1.0) * ((z1 - z0) / cell + 1.0) > max_cells) cell *= 2.0;
  const auto nx = static_cast<std::int32_t>((x1 - x0) / cell) + 1;
  const auto nz = static_cast<std::int32_t>((z1 - z0) / cell) + 1;
  const std::size_t ncells = static_cast<std::size_t>(nx) * static_cast<std::size_t>(nz);

  cell_of_.resize(n);
  cell_start_.assign(ncells + 1, 0);
  cell_items_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto cx = std::min(nx - 1, static_cast<std::int32_t>((x_[i] - x0) / cell));
    const auto cz = std::min(nz - 1, static_cast<std::int32_t>((z_[i] - z0) / cell));
    cell_of_[i] = cz * nx + cx;
    ++cell_start_[static_cast<std::size_t>(cell_of_[i]) + 1];
  }
  for (std::size_t c = 0; c < ncells; ++c) cell_start_[c + 1] += cell_start_[c];
  cell_cursor_.assign(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) {
    cell_items_[static_cast<std::size_t>(cell_cursor_[static_cast<std::size_t>(cell_of_[i])]++)] = static_cast<std::int32_t>(i);
  }

  const double extra = cutoff_extra();
  const double gamma_s = params_.surface_tension;
  for (std::size_t i = 0; i < n; ++i) {
    list_.start[i] = static_cast<std::int32_t>(list_.entries.size());
    const std::int32_t cx = cell_of_[i] % nx;
    const std::int32_t cz = cell_of_[i] / nx;
    for (std::int32_t dz = -1; dz <= 1; ++dz) {
      const std::int32_t zz = cz + dz;
      if (zz < 0 || zz >= nz) continue;
      for (std::int32_t dx = -1; dx <= 1; ++dx) {
        const std::int32_t xx = cx + dx;
        if (xx < 0 || xx >= nx) continue;
        const std::size_t c = static_cast<std::size_t>(zz * nx + xx);
        for (std::int32_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
          const auto j = static_cast<std::size_t>(cell_items_[static_cast<std::size_t>(k)]);
          if (j <= i || (inv_mass_[i] == 0.0 && inv_mass_[j] == 0.0)) continue;
          const double sum_r = radius_[i] + radius_[j];
          const double ddx = x_[j] - x_[i], ddz = z_[j] - z_[i];
          const double cut = sum_r + extra;
          if (ddx * ddx + ddz * ddz >= cut * cut) continue;
          const double m_eff = inv_mass_[i] == 0.0   ? mass_[j]
                               : inv_mass_[j] == 0.0 ? mass_[i]
                                                     : mass_[i] * mass_[j] / (mass_[i] + mass_[j]);
          const double di = 2.0 * radius_[i], dj = 2.0 * radius_[j];
          const double d_star = 2.0 * di * dj / (di + dj);
          list_.entries.push_back({static_cast<std::int32_t>(j), 0, sum_r, pair_damping(zeta_, m_eff, params_.k_n),
                                   pi * d_star * gamma_s, d_star, params_.max_overlap * std::min(di, dj)});
        }
      }
    }
    // Rows sorted by partner, so that bridge states carry over from the previous list by a merge.
    const auto row = list_.entries.begin() + list_.start[i];
    std::sort(row, list_.entries.end(), [](const Pair& a, const Pair& b) { return a.j < b.j; });
    if (i + 1 < old_list_.start.size()) {
      auto old = old_list_.entries.begin() + old_list_.start[i];
      const auto old_end = old_list_.entries.begin() + old_list_.start[i + 1];
      for (auto it = row; it != list_.entries.end() && old != old_end; ++it) {
        while (old != old_end && old->j < it->j) ++old;
        if (old != old_end && old->j == it->j) it->bonded = old->bonded;
      }
    }
  }
  list_.start[n] = static_cast<std::int32_t>(list_.entries.size());
  for (std::size_t i = 0; i < n; ++i) {
    x_built_[i] = x_[i];
    z_built_[i] = z_[i];
  }
  rebuild_needed_ = false;
  ++rebuilds_;
}

// ---- forces -----------------------------------------------------------------------------------------

void World::compute_forces() {
  const std::size_t n = size();
  std::fill(fx_.begin(), fx_.end(), 0.0);
  std::fill(fz_.begin(), fz_.end(), 0.0);
  std::fill(tq_.begin(), tq_.end(), 0.0);
  const double k_n = params_.k_n, mu = params_.mu, gt_ratio = params_.gamma_t_ratio;
  const double v_l = params_.bridge_volume, rupture = rupture_;
  const bool capillary = params_.surface_tension > 0.0;
  const bool forming = capillary && bridges_forming_;
  double worst = 0.0;  // largest overlap beyond its limit, and where
  std::size_t worst_i = 0, worst_j = 0;
  double worst_overlap = 0.0;

  for (std::size_t i = 0; i < n; ++i) {
    const double xi = x_[i], zi = z_[i], vxi = vx_[i], vzi = vz_[i], ri = radius_[i], wri = w_[i] * ri;
    double fxi = 0.0, fzi = 0.0, tqi = 0.0;
    for (std::int32_t k = list_.start[i]; k < list_.start[i + 1]; ++k) {
      Pair& p = list_.entries[static_cast<std::size_t>(k)];
      const auto j = static_cast<std::size_t>(p.j);
      const double dx = x_[j] - xi, dz = z_[j] - zi;
      const double r2 = dx * dx + dz * dz;
      const double reach = p.bonded ? p.sum_r + rupture : p.sum_r;
      if (r2 >= reach * reach) {
        p.bonded = 0;  // a bridge stretched past its rupture distance breaks (Eq. 5)
        continue;
      }
      const double r = std::sqrt(r2);
      const double inv_r = 1.0 / r;
      const double nx = dx * inv_r, nz = dz * inv_r;
      const double overlap = p.sum_r - r;
      double f_normal = 0.0;  // on j along n: > 0 pushes apart
      double f_tangent = 0.0; // on j along t
      if (overlap > 0.0) {
        const double dvx = vx_[j] - vxi, dvz = vz_[j] - vzi;
        const double v_n = dvx * nx + dvz * nz;
        const double v_t = -dvx * nz + dvz * nx - (wri + w_[j] * radius_[j]);
        const double f_n = normal_force(k_n, p.gamma_n, overlap, v_n);
        f_tangent = tangential_force(gt_ratio * p.gamma_n, mu, f_n, v_t);
        f_normal = f_n;
        if (forming) p.bonded = 1;
        if (overlap > p.overlap_limit && overlap - p.overlap_limit > worst) {
          worst = overlap - p.overlap_limit;
          worst_i = i;
          worst_j = j;
          worst_overlap = overlap;
        }
      }
      if (p.bonded && capillary) f_normal -= capillary_force(p.f_max, v_l, p.d_star, rupture, -overlap);
      // On j: f_normal n + f_tangent t, with t = (-nz, nx); i gets the opposite. Both torques are
      // -r f_tangent (contact.hpp conventions).
      const double fx = f_normal * nx - f_tangent * nz;
      const double fz = f_normal * nz + f_tangent * nx;
      fx_[j] += fx;
      fz_[j] += fz;
      tq_[j] -= radius_[j] * f_tangent;
      fxi -= fx;
      fzi -= fz;
      tqi -= ri * f_tangent;
    }
    fx_[i] += fxi;
    fz_[i] += fzi;
    tq_[i] += tqi;
  }
  if (worst > 0.0) {
    throw Error("step " + std::to_string(steps_) + ": grains " + std::to_string(worst_i) + " and " +
                std::to_string(worst_j) + " overlap by " + fmt(worst_overlap) + " d, beyond the bound of " +
                fmt(params_.max_overlap) + " of the smaller diameter (stiffen k_n or check the inputs)");
  }
}

// ---- integration ------------------------------------------------------------------------------------

void World::check_state() const {
  for (std::size_t i = 0; i < size(); ++i) {
    const double v[] = {x_[i], z_[i], vx_[i], vz_[i], w_[i]};
    for (double value : v) {
      if (!std::isfinite(value)) {
        throw Error("step " + std::to_string(steps_) + ": grain " + std::to_string(i) +
                    " has a non-finite state (x = " + fmt(x_[i]) + ", z = " + fmt(z_[i]) + ", vx = " + fmt(vx_[i]) +
                    ", vz = " + fmt(vz_[i]) + ", w = " + fmt(w_[i]) + ")");
      }
    }
  }
}

void World::step() {
  const std::size_t n = size();
  if (rebuild_needed_) {
    rebuild();
    compute_forces();
  }
  const double dt = params_.dt;
  const double trigger = 0.25 * params_.skin * params_.skin;  // rebuild once a grain moved skin/2
  double moved = 0.0;
  double sum = 0.0;  // NaN or infinity anywhere makes it non-finite
  half_kick();
  for (std::size_t i = 0; i < n; ++i) {
    x_[i] += dt * vx_[i];
    z_[i] += dt * vz_[i];
    const double ddx = x_[i] - x_built_[i], ddz = z_[i] - z_built_[i];
    moved = std::max(moved, ddx * ddx + ddz * ddz);
    sum += x_[i] + z_[i] + w_[i];
  }
  ++steps_;
  if (!std::isfinite(sum) || !std::isfinite(moved)) check_state();
  if (moved > trigger) rebuild();
  compute_forces();
  half_kick();
}

void World::half_kick() {
  const double half = 0.5 * params_.dt, g = params_.gravity;
  for (std::size_t i = 0; i < size(); ++i) {
    const double im = inv_mass_[i];
    const double mobile = im > 0.0 ? 1.0 : 0.0;  // walls feel no gravity
    vx_[i] += half * fx_[i] * im;
    vz_[i] += half * (fz_[i] * im - g * mobile);
    w_[i] += half * tq_[i] * inv_inertia_[i];
  }
}

void World::run(std::int64_t n) {
  for (std::int64_t s = 0; s < n; ++s) step();
}

// ---- measurements -----------------------------------------------------------------------------------

double World::kinetic_energy() const {
  double e = 0.0;
  for (std::size_t i = 0; i < size(); ++i) {
    if (inv_mass_[i] == 0.0) continue;
    e += 0.5 * mass_[i] * (vx_[i] * vx_[i] + vz_[i] * vz_[i]) + 0.5 * w_[i] * w_[i] / inv_inertia_[i];
  }
  return e;
}

double World::potential_energy() const {
  double e = 0.0;
  for (std::size_t i = 0; i < size(); ++i) {
    if (inv_mass_[i] > 0.0) e += mass_[i] * params_.gravity * z_[i];
  }
  for (const auto& [i, j] : contacts()) {
    const double overlap = radius_[i] + radius_[j] - std::hypot(x_[j] - x_[i], z_[j] - z_[i]);
    e += 0.5 * params_.k_n * overlap * overlap;
  }
  return e;
}

template <typename Predicate>
std::vector<std::pair<std::size_t, std::size_t>> World::pairs_where(Predicate keep) const {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (std::size_t i = 0; i + 1 < list_.start.size(); ++i) {
    for (std::int32_t k = list_.start[i]; k < list_.start[i + 1]; ++k) {
      const Pair& p = list_.entries[static_cast<std::size_t>(k)];
      if (keep(i, p)) out.emplace_back(i, static_cast<std::size_t>(p.j));
    }
  }
  return out;
}

std::vector<std::pair<std::size_t, std::size_t>> World::contacts() const {
  return pairs_where([this](std::size_t i, const Pair& p) {
    const auto j = static_cast<std::size_t>(p.j);
    const double dx = x_[j] - x_[i], dz = z_[j] - z_[i];
    return dx * dx + dz * dz < p.sum_r * p.sum_r;
  });
}

std::vector<std::pair<std::size_t, std::size_t>> World::bridges() const {
  return pairs_where([](std::size_t, const Pair& p) { return p.bonded != 0; });
}

}  // namespace dem
