// A fitted value with its standard errors.
#ifndef FIT_ESTIMATE_HPP
#define FIT_ESTIMATE_HPP

#include <cmath>
#include <initializer_list>
#include <vector>

namespace fit {

struct Estimate {
  double value = 0.0;
  double se_fit = 0.0;        ///< from the covariance of the least-squares fit
  double se_bootstrap = 0.0;  ///< standard deviation over bootstrap refits (0 if none were made)
  /// For an ensemble of packings: the spread of the packings' own fits over the square root of their
  /// number (0 for one packing). Impacts on one bed share its surface, so the bootstrap over impacts
  /// misses the bed-to-bed part of the error; this is it.
  double se_packings = 0.0;
  /// The largest: what the model file records as the uncertainty.
  double uncertainty() const { return std::fmax(se_fit, std::fmax(se_bootstrap, se_packings)); }
};

/// Sets se_packings of each listed estimate of `ensemble` (the fit of every packing's impacts pooled)
/// to the spread of the packings' own fits: their sample standard deviation over sqrt(n). Fewer than
/// three fits give no usable spread: nothing is set and the result is false.
template <class Fit>
bool add_packing_spread(Fit& ensemble, const std::vector<Fit>& packings, std::initializer_list<Estimate Fit::*> members) {
  const std::size_t n = packings.size();
  if (n < 3) return false;
  for (Estimate Fit::*member : members) {
    double mean = 0.0, ss = 0.0;
    for (const Fit& p : packings) mean += (p.*member).value;
    mean /= static_cast<double>(n);
    for (const Fit& p : packings) ss += ((p.*member).value - mean) * ((p.*member).value - mean);
    (ensemble.*member).se_packings = std::sqrt(ss / static_cast<double>(n - 1) / static_cast<double>(n));
  }
  return true;
}

}  // namespace fit

#endif
