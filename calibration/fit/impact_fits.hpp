// The fits every calibration shares, over impact records: the rebound means (Eqs. 8-9), the ejecta
// hinge (Eq. 10) and the bootstrap over impacts that gives their second standard error.
#ifndef FIT_IMPACT_FITS_HPP
#define FIT_IMPACT_FITS_HPP

#include "results/records.hpp"
#include "least_squares.hpp"

#include <cstdint>
#include <functional>
#include <vector>

namespace fit {

using Impacts = std::vector<const results::ImpactRecord*>;

/// sin(theta) for an impact angle in degrees, as the records give it.
double sin_deg(double deg);

Impacts all_of(const std::vector<results::ImpactRecord>& records);
Impacts rebounds_of(const Impacts& impacts);

/// Eq. 8, e = A - B sin(theta), over rebounds: parameters A, B.
Result fit_restitution(const Impacts& rebounds);
/// Eq. 9, e_z = A_z / sin(theta) - B_z, over rebounds: parameters A_z, B_z.
Result fit_vertical_restitution(const Impacts& rebounds);

/// Eq. 10 as a hinge, N_ej = N0(theta) max(0, Fr - Fr_c): the threshold free and shared by every angle,
/// one slope per angle. Parameters: Fr_c, then one N0 per entry of `angles` (sorted).
struct Hinge {
  std::vector<double> angles;
  Result result;
};
Hinge fit_hinge(const Impacts& impacts);

/// Standard deviation of each value of `statistic` over `refits` resamples of the impacts, drawn with
/// replacement within each (Co, Omega, theta, Fr) point so that every resample keeps the campaign's
/// design. Resamples on which the statistic throws FitError are skipped; `kept` receives how many were
/// used. Returns zeros (and kept = 0) when fewer than two succeed.
std::vector<double> bootstrap_spread(const Impacts& impacts, int refits, std::uint64_t seed,
                                     const std::function<std::vector<double>(const Impacts&)>& statistic,
                                     int* kept = nullptr);

}  // namespace fit

#endif
