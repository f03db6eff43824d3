// run.toml (schema "splash-run/1", docs/calibration.md, "Results files"): what a fit needs to know of
// a run beside its tables: the campaign that ran, the beds as they were simulated and how ejecta were
// counted. The campaign runner writes it; the fit reads it and nothing of the engine. Another DEM
// engine that writes it with the two tables can be fitted as this one is.
#ifndef RESULTS_RUN_MANIFEST_HPP
#define RESULTS_RUN_MANIFEST_HPP

#include <cstdint>
#include <string>
#include <vector>

namespace results {

/// One bed the impacts hit, as simulated.
struct BedRecord {
  std::uint64_t packing = 1;  ///< seed of the poured packing it was settled from
  double co = 0.0;            ///< cohesion number of its bridges (Eq. 6)
  double omega = 0.0;         ///< liquid content, a mass fraction (Eq. 7)
  double k_n = 0.0;           ///< normal stiffness of the impacts, m g / d
  double dt = 0.0;            ///< time step of the impacts, sqrt(d/g)
  double mu = 0.5;            ///< friction coefficient of the impacts
  /// A bed without bridges is the dry limit, whatever its nominal Co.
  bool has_bridges() const { return co > 0.0 && omega > 0.0; }
};

struct RunManifest {
  std::string campaign;            ///< the campaign's name
  std::string campaign_path;       ///< the campaign file that ran, as given to the runner
  std::uint64_t campaign_hash = 0; ///< FNV-1a 64 of that file's text
  std::string engine;              ///< what simulated it, e.g. "splash-dem 0.1.0 (2D)"
  std::uint64_t seed = 1;          ///< the campaign's first impact seed: fits draw their bootstrap from it
  double rise = 1.0;               ///< an ejectum's centre rose more than this above its reference, d
  std::string reference;           ///< "surface" or "grain" (PHYSICS.md, "Ejected grain")
  double active_depth = 0.0;       ///< bed grains deeper than this were held during each impact, d; 0: none
  bool absorbing_boundary = false; ///< the held layer's contacts absorbed (MeasureSpec::absorbing_boundary)
  // The packing as poured.
  double box_width = 0.0, fill_height = 0.0;     ///< d
  double min_diameter = 0.0, max_diameter = 0.0; ///< bed grains, d
  double e_n = 0.0;                              ///< binary restitution of the contact law
  std::vector<BedRecord> beds;                   ///< in the order of the tables' bed column
};

/// Whether some bed of the run has bridges (a wet run, fitted by Sec. IV's laws).
bool has_wet_beds(const RunManifest& run);

/// Writes FOLDER/run.toml (atomically). Throws common::WriteError if it cannot.
void write_manifest(const std::string& folder, const RunManifest& run);
/// Reads FOLDER/run.toml. Throws ResultsError naming the file, line and key of a bad entry.
RunManifest read_manifest(const std::string& folder);

}  // namespace results

#endif
