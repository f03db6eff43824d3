// Campaign files (TOML, schema "splash-campaign/1", docs/calibration.md): what to simulate. Every value
// has a documented default; an unknown key or a bad value is an error naming the file, line and key.
#ifndef CAMPAIGN_SPEC_HPP
#define CAMPAIGN_SPEC_HPP

#include "common/input_error.hpp"
#include "protocol/impact.hpp"
#include "protocol/packing.hpp"

#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace campaign {

/// A campaign file that cannot be used: "FILE:LINE: KEY: problem".
class CampaignError : public common::InputError {
 public:
  using InputError::InputError;
};

/// One bed the impacts hit: the poured packing with this cohesion, settled at the impacts' stiffness.
struct BedSpec {
  std::uint64_t packing_seed = 1;  ///< which of the campaign's poured packings
  protocol::Cohesion cohesion;
  double k_n = 0.0;  ///< the impacts' normal stiffness, m g / d
  double dt = 0.0;   ///< the impacts' time step, sqrt(d/g)
  double mu = 0.5;   ///< the impacts' friction coefficient (when it differs from the pouring's, the bed is settled at it)
  bool has_bridges() const { return cohesion.co > 0.0 && cohesion.omega > 0.0; }
};

/// One series of impacts, run on every bed: the grid theta x Fr, `repeats` impacts a point.
struct ImpactSeries {
  std::vector<double> fr;         ///< impact Froude numbers
  std::vector<double> theta_deg;  ///< impact angles, degrees
  int repeats = 50;               ///< impacts per (Fr, theta)
  double spread = 5.0;            ///< impact points uniform in centre +- spread, d
  std::uint64_t seed = 1;         ///< each impact's own seed derives from this and its id
  double impactor_diameter = 1.0;
};

struct CampaignSpec {
  std::string name;
  std::string path;          ///< the file it was read from
  std::string text;          ///< its exact contents (copied into the results for provenance)
  std::uint64_t hash = 0;    ///< FNV-1a 64 of `text`
  protocol::PackingSpec packing;     ///< the dry bed as poured (its k_n and dt are the pouring's; seed the first)
  std::vector<std::uint64_t> packing_seeds;  ///< [packing] seed: one bed, or an ensemble poured alike
  std::vector<BedSpec> beds;         ///< seeds x Co x Omega, the seed varying slowest, then Co
  std::vector<ImpactSeries> series;  ///< [impacts], or each [[impacts]] table in order
  protocol::MeasureSpec measure;
  std::string output;             ///< results folder
  std::string packing_cache;      ///< folder of cached packings

  bool cohesive() const;                        ///< some bed has bridges
  std::pair<double, double> fr_range() const;   ///< over every series
  std::pair<double, double> theta_range() const;
};

/// Reads and validates a campaign file.
CampaignSpec load_campaign(const std::string& path);
/// The same from text; `path` names it in errors.
CampaignSpec parse_campaign(const std::string& text, const std::string& path);

/// Appendix A: keep K = k_n / Gamma >= 5e3 (Gamma = Co m g / (pi d)) so that the bridges do not compact
/// the bed.
inline constexpr double min_stiffness_ratio = 5e3;
/// The smallest k_n with K >= 5e3 at this cohesion number: 5e3 Co / pi.
double minimum_stiffness(double co);
/// K = k_n / Gamma of a bed (Gamma = Co / pi in m g / d units), Co > 0.
double stiffness_ratio(double k_n, double co);

/// Default step for a stiffness: t_c/25 for the lightest grain, rounded down to one significant digit
/// (k_n = 2e5 with grains down to 0.8 d gives 1e-4).
double default_dt(double k_n, double min_diameter, double density);

}  // namespace campaign

#endif
