// The coordinates of an uncertainty band's covariance ([uncertainty.band], docs/model-format.md): a
// law parameter by its key path ("rebound.A", "ejecta.Fr_c0", "cohesion.beta_N0"), or its logarithm
// ("ln ejecta.Fr_c0"), as the fit that produced the covariance moved it. Shared by the model file's
// reader, the band's evaluation and the calibration that writes it.
#ifndef SPLASH_INTERNAL_BAND_COORDINATES_HPP
#define SPLASH_INTERNAL_BAND_COORDINATES_HPP

#include <splash/laws.hpp>

#include <optional>
#include <string_view>

namespace splash::detail {

/// The laws a band perturbs.
struct LawSet {
  ReboundLaw rebound;
  EjectaLaw ejecta;
  std::optional<CohesionLaw> cohesion;
};

/// A coordinate: which parameter, and whether the covariance is of its logarithm.
struct BandCoordinate {
  double* field = nullptr;  ///< into a LawSet; nullptr for a name that is not a law parameter
  bool logarithm = false;
};

/// The parameter `name` names in `laws` (a cohesion parameter only where the laws have cohesion).
inline BandCoordinate band_coordinate(LawSet& laws, std::string_view name) {
  BandCoordinate c;
  constexpr std::string_view ln = "ln ";
  if (name.substr(0, ln.size()) == ln) {
    c.logarithm = true;
    name.remove_prefix(ln.size());
  }
  struct Entry {
    std::string_view key;
    double* field;
  };
  CohesionLaw* k = laws.cohesion ? &*laws.cohesion : nullptr;
  const Entry entries[] = {
      {"rebound.A", &laws.rebound.A},
      {"rebound.B", &laws.rebound.B},
      {"rebound.A_z", &laws.rebound.A_z},
      {"rebound.B_z", &laws.rebound.B_z},
      {"rebound.bond_energy", &laws.rebound.bond_energy},
      {"rebound.e_floor", &laws.rebound.e_floor},
      {"ejecta.Fr_c0", &laws.ejecta.fr_c0},
      {"ejecta.alpha", &laws.ejecta.alpha},
      {"ejecta.onset_width", &laws.ejecta.onset_width},
      {"ejecta.threshold_angle_exponent", &laws.ejecta.threshold_angle_exponent},
      {"ejecta.cohesive_threshold_angle_shift", &laws.ejecta.cohesive_threshold_angle_shift},
      {"cohesion.Co_c0", k ? &k->co_c0 : nullptr},
      {"cohesion.Co_c0_N0", k ? &k->co_c0_n0 : nullptr},
      {"cohesion.beta_Frc", k ? &k->beta_frc : nullptr},
      {"cohesion.beta_N0", k ? &k->beta_n0 : nullptr},
      {"cohesion.delta_Frc", k ? &k->delta_frc : nullptr},
      {"cohesion.delta_N0", k ? &k->delta_n0 : nullptr},
  };
  for (const Entry& e : entries) {
    if (e.key == name) c.field = e.field;
  }
  return c;
}

}  // namespace splash::detail

#endif
