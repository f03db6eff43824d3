// Parsing of `splash moments --fr-distribution`: a family of impact Froude numbers and its parameters,
// "lognormal:MU:SIGMA", "truncated_normal:MU:SIGMA" or "exponential:MEAN", each parameter a number or a
// comma list (every combination is a row).
#ifndef SPLASH_INTERNAL_SPEED_DISTRIBUTION_HPP
#define SPLASH_INTERNAL_SPEED_DISTRIBUTION_HPP

#include <splash/event.hpp>

#include <string>
#include <vector>

namespace splash::cli {

/// A distribution of impact Froude numbers and its label for the table's first column.
struct LabelledSpeeds {
  std::string label;
  ImpactSpeeds speeds;
};

/// The distributions `text` names (lognormal: MU, SIGMA of ln Fr; truncated_normal: MU, SIGMA on
/// Fr >= 0; exponential: MEAN). Throws splash::Error naming the flag and what is wrong; the families'
/// own parameter checks come when they are used.
std::vector<LabelledSpeeds> parse_speeds(const std::string& text);

}  // namespace splash::cli

#endif
