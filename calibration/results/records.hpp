// The plain records of a campaign's results (docs/calibration.md, "Results files"): what one impact
// was and what came of it. No engine here: any DEM that writes these records can be fitted.
#ifndef RESULTS_RECORDS_HPP
#define RESULTS_RECORDS_HPP

#include <cstddef>
#include <cstdint>
#include <vector>

namespace results {

/// One ejected grain, with its velocity when it lost its last contact.
struct Ejectum {
  std::size_t grain = 0;     ///< the grain's index in its packing
  double vx = 0.0;           ///< sqrt(g d)
  double vz = 0.0;           ///< sqrt(g d)
  double speed = 0.0;        ///< sqrt(g d)
  double angle_deg = 0.0;    ///< from the horizontal
  double launch_time = 0.0;  ///< since the impact started, sqrt(d/g)
};

/// What one impact gave (PHYSICS.md, "Rebound" and "Ejected grain").
struct ImpactOutcome {
  bool rebound = false;          ///< the impactor left the bed upward and rose clear of it
  double e = 0.0;                ///< |v_out| / |v_in| (rebounds only)
  double e_z = 0.0;              ///< v_out,z / |v_in,z| (rebounds only)
  double rebound_angle_deg = 0.0;
  std::vector<Ejectum> ejecta;
  double end_time = 0.0;         ///< when the run stopped, sqrt(d/g)
  bool ended_early = false;      ///< the outcome was fixed before the run's time limit
};

/// One impact of a campaign: where it fell (bed and packing), its inputs with the seed that
/// reproduces it, and its outcome.
struct ImpactRecord {
  std::int64_t id = 0;
  std::size_t bed = 0;         ///< index of its bed in the run's [[bed]] list (run.toml)
  std::uint64_t packing = 0;   ///< seed of the poured packing its bed was settled from
  double fr = 0.0, theta_deg = 0.0, co = 0.0, omega = 0.0, x = 0.0;
  std::uint64_t seed = 0;
  ImpactOutcome outcome;
};

}  // namespace results

#endif
