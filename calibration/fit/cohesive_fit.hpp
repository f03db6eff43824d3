// The paper's Section IV fitted to impacts on wet beds: per bed, the ejecta line at one angle (Fr_c and
// N0, Eq. 10); per series (beds varying in Co at one Omega, or in Omega at one Co), the broken power
// laws of Eqs. 13-14 and 20-21; and the combined law (Eqs. 22-24 or their smooth form, WetLaw) as the
// runtime library evaluates it, fitted to every impact at once, with its covariance and the packings'
// spread. The rebound (Eqs. 8-9) is fitted over every rebound: the paper finds it does not depend on
// the cohesion (Fig. 4), and the report shows whether ours does.
#ifndef FIT_COHESIVE_FIT_HPP
#define FIT_COHESIVE_FIT_HPP

#include "broken_power_law.hpp"
#include "packing_spread.hpp"
#include "results/records.hpp"
#include "estimate.hpp"

#include <Eigen/Dense>

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace fit {

/// The law fitted to wet beds (docs/theory.md): the paper's (Eqs. 22-24, clipped, with the hinge of
/// Eq. 10) or the smooth form of schema splash-model/2 (a smooth onset, a threshold on the energy the
/// bed takes, smooth power laws), which predicts beds left out of the fit far better
/// (docs/reproduction/sec4/ejecta-law-candidates.md).
enum class WetLaw { paper, smooth };
const char* wet_law_name(WetLaw law);  ///< "paper", "smooth"

/// Eq. 10 on one bed at the reference angle.
struct BedLine {
  double co = 0.0, omega = 0.0;
  std::size_t impacts = 0;
  bool resolved = false;  ///< false when no impact ejected a grain (the threshold is above every Fr)
  Estimate fr_c, n0;
};

/// Fr_c and N0 across the beds of one series, each as a broken power law (Eqs. 13-14 or 20-21).
struct SeriesFit {
  std::string variable;  ///< "Co" or "Omega": what varies
  double fixed = 0.0;    ///< the value of the other one
  std::vector<std::size_t> lines;  ///< indices into CohesiveFit::lines, by increasing variable
  std::optional<BrokenPowerLaw> fr_c, n0;
  std::string problem;   ///< why a law could not be fitted, if so
};

struct CohesiveFit {
  WetLaw law = WetLaw::smooth;
  double theta_ref = 10.0;  ///< the angle of the per-bed lines: the smallest angle of the campaigns
  std::vector<BedLine> lines;
  std::vector<SeriesFit> series;
  Estimate A, B, A_z, B_z;  ///< Eqs. 8-9 over every rebound
  /// The rebound's bond energy (splash::ReboundLaw::bond_energy), fitted with A and B; 0 where the
  /// rebounds do not fall with cohesion. The ejecta law keeps Eq. 8's e (N0 = alpha (1 - e^2)).
  Estimate bond_energy;
  Estimate e_floor;  ///< the least mean e the bonds' loss leaves a rebound (ReboundLaw::e_floor); 0 where it does not bind
  /// Eqs. 22-24 (with N0^(0) = alpha (1 - e^2), Eq. 11) over every impact; Omega0 fixed.
  Estimate fr_c0, alpha, co_c0, beta_frc, beta_n0, delta_frc, delta_n0;
  Estimate co_c0_n0;  ///< N0's own break (CohesionLaw::co_c0_n0); 0 where the law has one break
  Estimate onset_width, gamma;  ///< the smooth law's onset and threshold angle exponent (EjectaLaw); 0 for the paper's
  Estimate kappa;               ///< the smooth law's shift of the bonds' threshold angle exponent (EjectaLaw); 0 for the paper's
  double omega0 = 0.01;
  bool co_fitted = false;     ///< beds at several Co: beta and Co_c0 fitted (else kept at the paper's)
  bool omega_fitted = false;  ///< beds at several Omega > 0: the deltas fitted (else kept at the paper's)
  /// Exponents the fit drove below 0 (N0 rising with cohesion, Fr_c falling with it), held at 0 and the
  /// rest refitted: (name, the value the free fit preferred).
  std::vector<std::pair<std::string, double>> at_bound;
  /// Breaks the fit drove below the smallest Co of the campaigns' wet beds, where no bed resolves them
  /// (the law is then one power law over every bed, and only Fr_c0 Co_c0^-beta is fitted): held at that
  /// Co (`co_floor`), so that Fr_c0 stays the threshold below the break; (name, what the free fit preferred).
  std::vector<std::pair<std::string, double>> breaks_held;
  double co_floor = 0.0;
  std::size_t impacts = 0, rebounds = 0;
  int bootstrap_samples = 0;
  /// The covariance of the fitted parameters in the fit's own coordinates (src/internal/
  /// band_coordinates.hpp: "rebound.A", "ln ejecta.Fr_c0", ...): the rebound's from its least squares,
  /// the combined law's by the sandwich estimator over impacts, the two uncorrelated. A model's mean
  /// band propagates it (Model::uncertainty_bands).
  std::vector<std::string> coordinates;
  Eigen::MatrixXd covariance;
  std::size_t packings = 1;  ///< of the impacts
  PackingSpread spread;      ///< over them, the bed band's part beyond the mean band
  PackingSpread misfit;      ///< the law's misfit to the points pooled over packings (law_misfit), in the mean band
};

/// Fits the Section IV laws, the combined one in the form `law`. `bootstrap` refits resample the impacts
/// within each (Co, Omega, theta, Fr) point; throws FitError without enough data.
CohesiveFit fit_cohesive(const std::vector<results::ImpactRecord>& impacts, int bootstrap = 200, std::uint64_t seed = 1,
                         WetLaw law = WetLaw::smooth);

}  // namespace fit

#endif
