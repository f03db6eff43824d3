// The fits every calibration shares, over impact records: the rebound means (Eqs. 8-9), the ejecta
// hinge (Eq. 10) and the bootstrap over impacts that gives their second standard error.
#ifndef FIT_IMPACT_FITS_HPP
#define FIT_IMPACT_FITS_HPP

#include "results/records.hpp"
#include "least_squares.hpp"

#include <splash/laws.hpp>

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

/// The bond covariate X = Co (Omega / Omega0)^(1/3) of an impact's bed (splash::bond_covariate).
double bond_covariate_of(const results::ImpactRecord& r, double omega0);

/// The rebound on wet beds (splash::ReboundLaw::bond_energy) as the runtime evaluates it, over
/// rebounds: e^2 = (A - B sin(theta))^2 - c X / Fr^2 with parameters A, B, bond_energy, and the floor
/// e_floor where at least min_rebounds_at_floor rebounds lie where the loss would take e below it; then
/// Eq. 9 scaled like e (parameters A_z, B_z) with that rebound. Where the rebounds give c < 0 (cohesion
/// does not lower e), c is held at 0: Eqs. 8-9 alone, two parameters each.
inline constexpr std::size_t min_rebounds_at_floor = 30;
struct WetRebound {
  Result e;    ///< A, B and, where it is > 0, bond_energy, then e_floor where it binds
  Result e_z;  ///< A_z, B_z
  splash::ReboundLaw law() const;
};
WetRebound fit_wet_rebound(const Impacts& rebounds, double omega0);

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
