// The paper's Section III laws fitted to a campaign's impacts: the rebound means (Eqs. 8-9), the
// ejecta hinge N_ej = N0(theta) max(0, Fr - Fr_c) with one threshold across angles (Eq. 10), and
// alpha of N0 = alpha (1 - e^2) (Eq. 11). Each value with its standard error from the fit's
// covariance and from a bootstrap over impacts.
#ifndef FIT_DRY_FIT_HPP
#define FIT_DRY_FIT_HPP

#include "results/records.hpp"
#include "estimate.hpp"

#include <cstdint>
#include <vector>

namespace fit {

struct AngleSlope {
  double theta_deg = 0.0;
  Estimate n0;  ///< slope dN_ej/dFr at this angle
};

struct DryFit {
  Estimate A, B, A_z, B_z;   ///< Eqs. 8-9
  Estimate fr_c;             ///< Eq. 10, one threshold for every angle
  std::vector<AngleSlope> slopes;
  Estimate alpha;            ///< Eq. 11
  std::size_t impacts = 0;
  std::size_t rebounds = 0;
  int bootstrap_samples = 0;
};

/// Fits the laws to dry-bed impacts. `bootstrap` resamples the impacts with replacement within each
/// (theta, Fr) point that many times (0: none), from `seed`. Throws FitError without enough data.
DryFit fit_dry(const std::vector<results::ImpactRecord>& impacts, int bootstrap = 200, std::uint64_t seed = 1);

}  // namespace fit

#endif
