#include "world.hpp"

#include "contact.hpp"
#include "integration.hpp"
#include "pair_geometry.hpp"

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
  gravity_.push_back(g.fixed ? 0.0 : params_.gravity);               // walls feel no gravity
  x_built_.push_back(g.x);
  z_built_.push_back(g.z);
  allowance_.push_back(0.0);  // set at the rebuild this calls for
  trigger_.push_back(0.0);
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

void World::hold(std::size_t i) {
  vx_[i] = vz_[i] = w_[i] = 0.0;
  inv_mass_[i] = inv_inertia_[i] = gravity_[i] = 0.0;
  held_.resize(size(), 0);
  held_[i] = 1;
  rebuild_needed_ = true;  // its pairs with other held grains go, its dashpots see a wall
}

void World::set_held_contacts_absorb(bool absorb) {
  held_absorb_ = absorb;
  rebuild_needed_ = true;  // the dashpots are set at a rebuild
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
        const auto e = static_cast<std::size_t>(k);
        if (static_cast<std::size_t>(list_.j[e]) != j) continue;
        const double gap = std::hypot(x_[j] - x_[i], z_[j] - z_[i]) - list_.sum_r[e];
        found = gap <= rupture_;
        list_.bonded[e] = found ? 1 : 0;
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

void World::NeighbourList::clear() {
  start.clear();
  for (auto* v : {&i, &j}) v->clear();
  for (auto* v : {&bonded, &in_reach}) v->clear();
  for (auto* v : {&sum_r, &gamma_n, &f_max, &d_star, &overlap_limit, &nx, &nz, &overlap}) v->clear();
}

void World::NeighbourList::append(std::int32_t row, const PairConstants& pair, std::uint8_t bond) {
  i.push_back(row);
  j.push_back(pair.j);
  bonded.push_back(bond);
  sum_r.push_back(pair.sum_r);
  gamma_n.push_back(pair.gamma_n);
  f_max.push_back(pair.f_max);
  d_star.push_back(pair.d_star);
  overlap_limit.push_back(pair.overlap_limit);
}

void World::rebuild() {
  const std::size_t n = size();
  std::swap(list_, old_list_);
  list_.clear();
  list_.start.assign(n + 1, 0);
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

  assign_allowances();
  const double half_skin = 0.5 * params_.skin;
  const double rupture_part = params_.surface_tension > 0.0 ? rupture_ : 0.0;
  const double gamma_s = params_.surface_tension;
  // Pair (i, j) enters the list within r_i + r_j (+ rupture) + a_i + a_j: for two grains on half the
  // skin each, the cells' cut-off (cutoff_extra()) to the bit.
  auto consider = [&](std::size_t i, std::size_t j) {
    if (j <= i || (inv_mass_[i] == 0.0 && inv_mass_[j] == 0.0)) return;
    const double sum_r = radius_[i] + radius_[j];
    const double ddx = x_[j] - x_[i], ddz = z_[j] - z_[i];
    const double cut = sum_r + (rupture_part + (allowance_[i] + allowance_[j]));
    if (ddx * ddx + ddz * ddz >= cut * cut) return;
    const double m_eff = inv_mass_[i] == 0.0   ? mass_[j]
                         : inv_mass_[j] == 0.0 ? mass_[i]
                                               : mass_[i] * mass_[j] / (mass_[i] + mass_[j]);
    const double di = 2.0 * radius_[i], dj = 2.0 * radius_[j];
    const double d_star = 2.0 * di * dj / (di + dj);
    const bool absorbing = held_absorb_ && ((i < held_.size() && held_[i]) || (j < held_.size() && held_[j]));
    const double gamma_n = absorbing ? std::sqrt(params_.k_n * m_eff) : pair_damping(zeta_, m_eff, params_.k_n);
    row_.push_back({static_cast<std::int32_t>(j), sum_r, gamma_n, pi * d_star * gamma_s, d_star,
                    params_.max_overlap * std::min(di, dj)});
  };
  for (std::size_t i = 0; i < n; ++i) {
    list_.start[i] = static_cast<std::int32_t>(list_.size());
    row_.clear();
    if (allowance_[i] > half_skin) {
      // A fast grain's cut-off reaches beyond the cells around it: every grain is a candidate.
      for (std::size_t j = i + 1; j < n; ++j) consider(i, j);
    } else {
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
            if (allowance_[j] <= half_skin) consider(i, j);
          }
        }
      }
      for (const std::size_t f : fast_) consider(i, f);
    }
    // Rows sorted by partner, so that bridge states carry over from the previous list by a merge.
    std::sort(row_.begin(), row_.end(), [](const PairConstants& a, const PairConstants& b) { return a.j < b.j; });
    std::int32_t old = 0, old_end = 0;
    if (i + 1 < old_list_.start.size()) {
      old = old_list_.start[i];
      old_end = old_list_.start[i + 1];
    }
    for (const PairConstants& pair : row_) {
      while (old != old_end && old_list_.j[static_cast<std::size_t>(old)] < pair.j) ++old;
      const bool kept = old != old_end && old_list_.j[static_cast<std::size_t>(old)] == pair.j;
      list_.append(static_cast<std::int32_t>(i), pair, kept ? old_list_.bonded[static_cast<std::size_t>(old)] : 0);
    }
  }
  list_.start[n] = static_cast<std::int32_t>(list_.size());
  for (auto* v : {&list_.nx, &list_.nz, &list_.overlap}) v->resize(list_.size());
  list_.in_reach.resize(list_.size());
  for (std::size_t i = 0; i < n; ++i) {
    x_built_[i] = x_[i];
    z_built_[i] = z_[i];
  }
  rebuild_needed_ = false;
  ++rebuilds_;
}

void World::assign_allowances() {
  const std::size_t n = size();
  const double half_skin = 0.5 * params_.skin;
  const double lookahead = static_cast<double>(fast_grain_lookahead_steps) * params_.dt;
  fast_.clear();
  for (std::size_t g = 0; g < n; ++g) {
    const double room = std::hypot(vx_[g], vz_[g]) * lookahead;
    allowance_[g] = room > half_skin ? std::min(room, max_allowance) : half_skin;
    if (room > half_skin) fast_.push_back(g);
  }
  if (fast_.size() > max_fast_grains) {  // a violent event: the whole bed on half the skin
    for (const std::size_t g : fast_) allowance_[g] = half_skin;
    fast_.clear();
  }
  for (std::size_t g = 0; g < n; ++g) trigger_[g] = allowance_[g] * allowance_[g];
}

// ---- forces -----------------------------------------------------------------------------------------

void World::compute_forces() {
  PairGeometryPass geometry{};
  geometry.x = x_.data();
  geometry.z = z_.data();
  geometry.count = list_.size();
  geometry.i = list_.i.data();
  geometry.j = list_.j.data();
  geometry.sum_r = list_.sum_r.data();
  geometry.bonded = list_.bonded.data();
  geometry.rupture = rupture_;
  geometry.nx = list_.nx.data();
  geometry.nz = list_.nz.data();
  geometry.overlap = list_.overlap.data();
  geometry.in_reach = list_.in_reach.data();
  compute_pair_geometry(geometry);

  // Raw pointers: the stores of bridge states (bytes, which may alias anything) would otherwise make
  // the compiler reload every array's address after each one.
  const std::size_t n = size();
  const double* __restrict vx = vx_.data();
  const double* __restrict vz = vz_.data();
  const double* __restrict w = w_.data();
  const double* __restrict radius = radius_.data();
  double* __restrict fx_sum = fx_.data();
  double* __restrict fz_sum = fz_.data();
  double* __restrict tq_sum = tq_.data();
  const std::int32_t* __restrict start = list_.start.data();
  const std::int32_t* __restrict partner = list_.j.data();
  const std::uint8_t* __restrict in_reach = list_.in_reach.data();
  std::uint8_t* __restrict bonded = list_.bonded.data();
  const double* __restrict normal_x = list_.nx.data();
  const double* __restrict normal_z = list_.nz.data();
  const double* __restrict overlaps = list_.overlap.data();
  const double* __restrict gamma_ns = list_.gamma_n.data();
  const double* __restrict f_maxs = list_.f_max.data();
  const double* __restrict d_stars = list_.d_star.data();
  const double* __restrict limits = list_.overlap_limit.data();
  std::fill(fx_sum, fx_sum + n, 0.0);
  std::fill(fz_sum, fz_sum + n, 0.0);
  std::fill(tq_sum, tq_sum + n, 0.0);
  const double k_n = params_.k_n, mu = params_.mu, gt_ratio = params_.gamma_t_ratio;
  const double v_l = params_.bridge_volume, rupture = rupture_;
  const bool capillary = params_.surface_tension > 0.0;
  const bool forming = capillary && bridges_forming_;
  double worst = 0.0;  // largest overlap beyond its limit, and where
  std::size_t worst_i = 0, worst_j = 0;
  double worst_overlap = 0.0;

  for (std::size_t i = 0; i < n; ++i) {
    const double vxi = vx[i], vzi = vz[i], ri = radius[i], wri = w[i] * ri;
    double fxi = 0.0, fzi = 0.0, tqi = 0.0;
    for (auto k = static_cast<std::size_t>(start[i]); k < static_cast<std::size_t>(start[i + 1]); ++k) {
      if (!in_reach[k]) {
        bonded[k] = 0;  // a bridge stretched past its rupture distance breaks (Eq. 5)
        continue;
      }
      const auto j = static_cast<std::size_t>(partner[k]);
      const double nx = normal_x[k], nz = normal_z[k], overlap = overlaps[k];
      double f_normal = 0.0;  // on j along n: > 0 pushes apart
      double f_tangent = 0.0; // on j along t
      if (overlap > 0.0) {
        const double dvx = vx[j] - vxi, dvz = vz[j] - vzi;
        const double v_n = dvx * nx + dvz * nz;
        const double v_t = -dvx * nz + dvz * nx - (wri + w[j] * radius[j]);
        const double f_n = normal_force(k_n, gamma_ns[k], overlap, v_n);
        f_tangent = tangential_force(gt_ratio * gamma_ns[k], mu, f_n, v_t);
        f_normal = f_n;
        if (forming) bonded[k] = 1;
        if (overlap - limits[k] > worst) {  // beyond the bound, and the worst so far
          worst = overlap - limits[k];
          worst_i = i;
          worst_j = j;
          worst_overlap = overlap;
        }
      }
      if (bonded[k] && capillary) f_normal -= capillary_force(f_maxs[k], v_l, d_stars[k], rupture, -overlap);
      // On j: f_normal n + f_tangent t, with t = (-nz, nx); i gets the opposite. Both torques are
      // -r f_tangent (contact.hpp conventions).
      const double fx = f_normal * nx - f_tangent * nz;
      const double fz = f_normal * nz + f_tangent * nx;
      fx_sum[j] += fx;
      fz_sum[j] += fz;
      tq_sum[j] -= radius[j] * f_tangent;
      fxi -= fx;
      fzi -= fz;
      tqi -= ri * f_tangent;
    }
    fx_sum[i] += fxi;
    fz_sum[i] += fzi;
    tq_sum[i] += tqi;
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
  half_kick();
  const DriftCheck check = drift(n, dt, trigger_.data(), vx_.data(), vz_.data(), w_.data(), x_built_.data(), z_built_.data(),
                                 x_.data(), z_.data());
  ++steps_;
  if (check.broken) check_state();
  if (check.moved_far) rebuild();
  compute_forces();
  half_kick();
}

void World::half_kick() {
  dem::half_kick(size(), 0.5 * params_.dt, fx_.data(), fz_.data(), tq_.data(), inv_mass_.data(), inv_inertia_.data(),
                 gravity_.data(), vx_.data(), vz_.data(), w_.data());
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
  for (std::size_t k = 0; k < list_.size(); ++k) {
    if (keep(k)) out.emplace_back(static_cast<std::size_t>(list_.i[k]), static_cast<std::size_t>(list_.j[k]));
  }
  return out;
}

std::vector<std::pair<std::size_t, std::size_t>> World::contacts() const {
  return pairs_where([this](std::size_t k) {
    const auto i = static_cast<std::size_t>(list_.i[k]), j = static_cast<std::size_t>(list_.j[k]);
    const double dx = x_[j] - x_[i], dz = z_[j] - z_[i];
    return dx * dx + dz * dz < list_.sum_r[k] * list_.sum_r[k];
  });
}

std::vector<std::pair<std::size_t, std::size_t>> World::bridges() const {
  return pairs_where([this](std::size_t k) { return list_.bonded[k] != 0; });
}

}  // namespace dem
