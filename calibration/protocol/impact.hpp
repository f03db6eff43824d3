// The impact protocol (PHYSICS.md, "Impact", "Ejected grain", "Rebound"): one grain shot onto a relaxed
// packing, run until its outcome is fixed, and measured.
#ifndef PROTOCOL_IMPACT_HPP
#define PROTOCOL_IMPACT_HPP

#include "dem/world.hpp"
#include "results/records.hpp"

#include <cstddef>
#include <vector>

namespace protocol {

struct ImpactSpec {
  double fr = 40.0;         ///< impact speed / sqrt(g d)
  double theta_deg = 40.0;  ///< impact angle below the horizontal, degrees, (0, 90]
  double x = 20.0;          ///< where the straight path would meet the bed surface, d
  double diameter = 1.0;    ///< of the impactor, d
};

/// Above what an ejectum must rise. PHYSICS.md: its own height before the impact. The paper's text:
/// "a vertical position greater than a particle diameter above the bed surface". The two agree for
/// surface grains and differ for grains lifted from below (docs/reproduction/sec3.md).
enum class EjectionReference {
  grain,   ///< the grain's own centre height before the impact
  surface  ///< the pre-impact bed surface at the grain's abscissa
};

struct MeasureSpec {
  double rise = 1.0;        ///< an ejectum's centre rises more than this above its reference height, d
  EjectionReference reference = EjectionReference::grain;
  double max_time = 20.0;   ///< backstop: the longest an impact runs, sqrt(d/g)
  bool end_early = true;    ///< stop as soon as the outcome is fixed (see run_impact)
  int check_every = 10;     ///< steps between checks of contacts and outcome
  /// A grain in contact is settled once even all its kinetic energy could not lift it to the ejection
  /// height: z + v^2 / (2 g) <= reference + rise - margin.
  double margin = 0.2;
  /// The active region, d: > 0 holds every bed grain whose centre lies deeper than this below the
  /// bed's top (World::hold) for the impact, so that the deep bed costs no pair forces; 0, the whole
  /// bed moves. docs/calibration.md gives what it changes.
  double active_depth = 0.0;
  /// What the held layer does to what reaches it: false, a rigid wall (reflects); true, its contacts
  /// absorb (World::set_held_contacts_absorb).
  bool absorbing_boundary = false;
};

/// Shoots the impactor onto a copy of `bed` (a relaxed packing, at rest) and measures the outcome.
/// The impactor starts clear of every grain on the straight line through (x, local surface) at the
/// impact angle. The run ends once the outcome is fixed: the impactor either in free flight upward
/// above the highest bed grain (its rebound velocity taken when it lost its last contact) or settled;
/// and every bed grain either counted as ejected (in free flight upward with a peak above its
/// reference height + rise),
/// or settled (energy bound above), or out of the box; or at max_time.
results::ImpactOutcome run_impact(const dem::World& bed, const ImpactSpec& impact, const MeasureSpec& measure);

}  // namespace protocol

#endif
