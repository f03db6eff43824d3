#include "impact.hpp"

#include "impact_observer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace protocol {
namespace {

using std::numbers::pi;

/// Height of the bed surface at abscissa x: the highest point of any mobile grain above x.
double surface_at(const dem::World& world, double x, std::size_t grains) {
  double top = -1e300;
  for (std::size_t i = 0; i < grains; ++i) {
    const dem::Grain g = world.grain(i);
    const double r = 0.5 * g.diameter, dx = x - g.x;
    if (g.fixed || std::fabs(dx) >= r) continue;
    top = std::max(top, g.z + std::sqrt(r * r - dx * dx));
  }
  return top;
}

bool overlaps_any(const dem::World& world, double x, double z, double r, double clearance) {
  for (std::size_t i = 0; i < world.size(); ++i) {
    const dem::Grain g = world.grain(i);
    const double reach = r + 0.5 * g.diameter + clearance;
    if ((g.x - x) * (g.x - x) + (g.z - z) * (g.z - z) < reach * reach) return true;
  }
  return false;
}

}  // namespace

GrainState grain_state(const dem::World& world, std::size_t i) {
  const dem::Grain g = world.grain(i);
  const auto [fx, fz] = world.force(i);
  return {g.x, g.z, g.vx, g.vz, fx != 0.0 || fz != 0.0};
}

void hold_deep_bed(dem::World& world, double depth) {
  const std::size_t n_bed = world.size() - 1;  // the impactor is the last grain
  double top = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n_bed; ++i) {
    const dem::Grain g = world.grain(i);
    if (!g.fixed) top = std::max(top, g.z + 0.5 * g.diameter);
  }
  for (std::size_t i = 0; i < n_bed; ++i) {
    const dem::Grain g = world.grain(i);
    if (!g.fixed && g.z < top - depth) world.hold(i);
  }
}

dem::World start_impact(const dem::World& bed, const ImpactSpec& spec) {
  if (!(spec.fr > 0.0 && spec.theta_deg > 0.0 && spec.theta_deg <= 90.0 && spec.diameter > 0.0)) {
    throw dem::Error("impact: need Fr > 0, theta in (0, 90] degrees and a positive impactor diameter");
  }
  dem::World world = bed;
  // Start clear of every grain, on the line that meets the surface at x with the impact angle.
  const double theta = spec.theta_deg * pi / 180.0;
  const double ux = std::cos(theta), uz = -std::sin(theta);
  const double r = 0.5 * spec.diameter;
  const double aim_z = surface_at(world, spec.x, world.size()) + r;
  double back = 1.0;
  while (overlaps_any(world, spec.x - back * ux, aim_z - back * uz, r, 0.05)) back += 0.05;
  const double speed = spec.fr * std::sqrt(world.parameters().gravity);
  world.add_grain({spec.x - back * ux, aim_z - back * uz, speed * ux, speed * uz, 0.0, spec.diameter, false});
  return world;
}

ImpactObserver::ImpactObserver(const dem::World& start, const ImpactSpec& spec, const MeasureSpec& m)
    : m_(m), tracks_(start.size() - 1) {
  g_ = start.parameters().gravity;
  r_ = 0.5 * spec.diameter;
  v_in_ = spec.fr * std::sqrt(g_);
  v_in_z_ = v_in_ * std::sin(spec.theta_deg * pi / 180.0);
  // The box and the bed before the impact (the impactor, the last grain, is not part of it).
  const std::size_t n_bed = tracks_.size();
  for (std::size_t i = 0; i < n_bed; ++i) {
    const dem::Grain gr = start.grain(i);
    Track& tr = tracks_[i];
    tr.fixed = gr.fixed;
    tr.level = m.reference == EjectionReference::grain || gr.fixed ? gr.z : surface_at(start, gr.x, n_bed);
    if (gr.fixed) {
      box_x0_ = std::min(box_x0_, gr.x);
      box_x1_ = std::max(box_x1_, gr.x);
      floor_ = std::min(floor_, gr.z);
    } else {
      top_ = std::max(top_, gr.z + 0.5 * gr.diameter);
    }
  }
}

bool ImpactObserver::observe_frame(double t) {
  const std::size_t n_bed = tracks_.size();
  // The impactor: its rebound velocity is the one it had when it last lost contact. It is decided
  // once rebounded, or while trapped (in contact, unable to rise clear even with all its energy).
  bool impactor_decided = rebounded_;
  if (!rebounded_) {
    const GrainState& gk = frame_[n_bed];
    if (gk.touching) {
      impactor_touched_ = true;
    } else if (impactor_touched_) {
      out_vx_ = gk.vx;
      out_vz_ = gk.vz;
      impactor_touched_ = false;
    }
    if (!gk.touching && out_vz_ > 0.0 && gk.vz > 0.0 && gk.z - r_ > top_) {
      impactor_decided = rebounded_ = true;
      out_.rebound = true;
      out_.e = std::hypot(out_vx_, out_vz_) / v_in_;
      out_.e_z = out_vz_ / v_in_z_;
      out_.rebound_angle_deg = std::atan2(out_vz_, out_vx_) * 180.0 / pi;
    } else {
      impactor_decided = gk.touching && gk.z + (gk.vx * gk.vx + gk.vz * gk.vz) / (2.0 * g_) <= top_;
    }
  }

  // Bed grains: count ejecta, and see whether every grain's fate is fixed.
  bool all_decided = impactor_decided;
  for (std::size_t i = 0; i < n_bed; ++i) {
    Track& tr = tracks_[i];
    if (tr.counted || tr.fixed) continue;
    const GrainState& gi = frame_[i];
    if (!gi.touching && tr.touching) {
      tr.vx = gi.vx;
      tr.vz = gi.vz;
      tr.t = t;
    }
    tr.touching = gi.touching;
    const double peak = gi.vz > 0.0 ? gi.z + gi.vz * gi.vz / (2.0 * g_) : gi.z;
    const bool rising = gi.vz > 0.0 && (gi.z > tr.level + m_.rise || (!gi.touching && peak > tr.level + m_.rise));
    if (rising) {
      tr.counted = true;
      const double vx = gi.touching ? gi.vx : tr.vx, vz = gi.touching ? gi.vz : tr.vz;
      out_.ejecta.push_back({i, vx, vz, std::hypot(vx, vz), std::atan2(vz, vx) * 180.0 / pi, gi.touching ? t : tr.t});
      continue;
    }
    const double energy_height = gi.z + (gi.vx * gi.vx + gi.vz * gi.vz) / (2.0 * g_);
    const bool settled = energy_height <= tr.level + m_.rise - m_.margin;
    const bool lost = gi.z < floor_ - 5.0 || gi.x < box_x0_ - 5.0 || gi.x > box_x1_ + 5.0;
    all_decided = all_decided && (settled || lost);
  }
  out_.end_time = t;
  return all_decided;
}

results::ImpactOutcome run_impact(const dem::World& bed, const ImpactSpec& spec, const MeasureSpec& m) {
  dem::World world = start_impact(bed, spec);
  ImpactObserver observer(world, spec, m);  // before holding: it takes the box from the walls
  if (m.active_depth > 0.0) {
    hold_deep_bed(world, m.active_depth);
    world.set_held_contacts_absorb(m.absorbing_boundary);
  }
  const double t_start = world.time();
  const auto steps_max = static_cast<std::int64_t>(std::ceil(m.max_time / world.parameters().dt));
  for (std::int64_t done = 0; done < steps_max;) {
    world.run(m.check_every);
    done += m.check_every;
    const bool decided = observer.observe(world.time() - t_start, [&](std::size_t i) { return grain_state(world, i); });
    if (m.end_early && decided) {
      results::ImpactOutcome out = observer.outcome();
      out.ended_early = true;
      return out;
    }
  }
  return observer.outcome();
}

}  // namespace protocol
