#include "impact.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace protocol {
namespace {

using std::numbers::pi;

/// Height of the bed surface at abscissa x: the highest point of any mobile grain above x.
double surface_at(const dem::World& world, double x) {
  double top = -1e300;
  for (std::size_t i = 0; i < world.size(); ++i) {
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

bool in_contact(const dem::World& world, std::size_t i) {
  const auto [fx, fz] = world.force(i);
  return fx != 0.0 || fz != 0.0;
}

/// Per-grain bookkeeping between checks.
struct Track {
  double level = 0.0;       ///< the height an ejectum must rise `rise` above (MeasureSpec::reference)
  bool touching = true;     ///< in contact at the last check
  double vx = 0.0, vz = 0.0, t = 0.0;  ///< velocity and time when it last lost contact
  bool counted = false;
};

}  // namespace

results::ImpactOutcome run_impact(const dem::World& bed, const ImpactSpec& spec, const MeasureSpec& m) {
  if (!(spec.fr > 0.0 && spec.theta_deg > 0.0 && spec.theta_deg <= 90.0 && spec.diameter > 0.0)) {
    throw dem::Error("impact: need Fr > 0, theta in (0, 90] degrees and a positive impactor diameter");
  }
  dem::World world = bed;
  const std::size_t n_bed = world.size();
  const double g = world.parameters().gravity;

  // The box and the bed before the impact.
  double box_x0 = 1e300, box_x1 = -1e300, floor = 1e300, top = -1e300;
  std::vector<Track> track(n_bed);
  for (std::size_t i = 0; i < n_bed; ++i) {
    const dem::Grain gr = world.grain(i);
    track[i].level = m.reference == EjectionReference::grain || gr.fixed ? gr.z : surface_at(world, gr.x);
    if (gr.fixed) {
      box_x0 = std::min(box_x0, gr.x);
      box_x1 = std::max(box_x1, gr.x);
      floor = std::min(floor, gr.z);
    } else {
      top = std::max(top, gr.z + 0.5 * gr.diameter);
    }
  }

  // Start clear of every grain, on the line that meets the surface at x with the impact angle.
  const double theta = spec.theta_deg * pi / 180.0;
  const double ux = std::cos(theta), uz = -std::sin(theta);
  const double r = 0.5 * spec.diameter;
  const double aim_z = surface_at(world, spec.x) + r;
  double back = 1.0;
  while (overlaps_any(world, spec.x - back * ux, aim_z - back * uz, r, 0.05)) back += 0.05;
  const double speed = spec.fr * std::sqrt(g);
  const std::size_t k = world.add_grain({spec.x - back * ux, aim_z - back * uz, speed * ux, speed * uz, 0.0,
                                         spec.diameter, false});

  results::ImpactOutcome out;
  const double v_in = speed, v_in_z = speed * std::sin(theta);
  bool rebounded = false, impactor_touched = false;
  double out_vx = 0.0, out_vz = 0.0;
  const double t_start = world.time();
  const auto steps_max = static_cast<std::int64_t>(std::ceil(m.max_time / world.parameters().dt));

  for (std::int64_t done = 0; done < steps_max;) {
    world.run(m.check_every);
    done += m.check_every;
    const double t = world.time() - t_start;

    // The impactor: its rebound velocity is the one it had when it last lost contact. It is decided
    // once rebounded, or while trapped (in contact, unable to rise clear even with all its energy).
    bool impactor_decided = rebounded;
    if (!rebounded) {
      const dem::Grain gk = world.grain(k);
      const bool touching = in_contact(world, k);
      if (touching) {
        impactor_touched = true;
      } else if (impactor_touched) {
        out_vx = gk.vx;
        out_vz = gk.vz;
        impactor_touched = false;
      }
      if (!touching && out_vz > 0.0 && gk.vz > 0.0 && gk.z - r > top) {
        impactor_decided = rebounded = true;
        out.rebound = true;
        out.e = std::hypot(out_vx, out_vz) / v_in;
        out.e_z = out_vz / v_in_z;
        out.rebound_angle_deg = std::atan2(out_vz, out_vx) * 180.0 / pi;
      } else {
        impactor_decided = touching && gk.z + (gk.vx * gk.vx + gk.vz * gk.vz) / (2.0 * g) <= top;
      }
    }

    // Bed grains: count ejecta, and see whether every grain's fate is fixed.
    bool all_decided = impactor_decided;
    for (std::size_t i = 0; i < n_bed; ++i) {
      Track& tr = track[i];
      if (tr.counted) continue;
      const dem::Grain gi = world.grain(i);
      if (gi.fixed) continue;
      const bool touching = in_contact(world, i);
      if (!touching && tr.touching) {
        tr.vx = gi.vx;
        tr.vz = gi.vz;
        tr.t = t;
      }
      tr.touching = touching;
      const double peak = gi.vz > 0.0 ? gi.z + gi.vz * gi.vz / (2.0 * g) : gi.z;
      const bool rising = gi.vz > 0.0 && (gi.z > tr.level + m.rise || (!touching && peak > tr.level + m.rise));
      if (rising) {
        tr.counted = true;
        const double vx = touching ? gi.vx : tr.vx, vz = touching ? gi.vz : tr.vz;
        out.ejecta.push_back({i, vx, vz, std::hypot(vx, vz), std::atan2(vz, vx) * 180.0 / pi, touching ? t : tr.t});
        continue;
      }
      const double energy_height = gi.z + (gi.vx * gi.vx + gi.vz * gi.vz) / (2.0 * g);
      const bool settled = energy_height <= tr.level + m.rise - m.margin;
      const bool lost = gi.z < floor - 5.0 || gi.x < box_x0 - 5.0 || gi.x > box_x1 + 5.0;
      all_decided = all_decided && (settled || lost);
    }
    out.end_time = t;
    if (m.end_early && all_decided) {
      out.ended_early = true;
      break;
    }
  }
  return out;
}

}  // namespace protocol
