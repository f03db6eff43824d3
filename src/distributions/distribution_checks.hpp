// Parameter checks of the distribution families, shared by their functions (distributions.cpp) and
// their samplers (sampling.cpp): "Family.parameter = value is invalid: rule".
#ifndef SPLASH_SRC_DISTRIBUTION_CHECKS_HPP
#define SPLASH_SRC_DISTRIBUTION_CHECKS_HPP

#include <splash/distributions.hpp>

#include "validate.hpp"

#include <cmath>
#include <string>

namespace splash::detail {

inline void require(bool ok, const char* family, const char* parameter, double value, const char* rule) {
  if (!ok) throw_invalid(std::string(family) + "." + parameter, -1, value, rule);
}

inline void check_x(double x) {
  if (std::isnan(x)) throw_invalid("x", -1, x, "must not be NaN");
}

inline void check_p(double p) {
  if (!(p >= 0.0 && p <= 1.0)) throw_invalid("p", -1, p, "a probability must be in [0, 1]");
}

inline bool finite_positive(double v) { return std::isfinite(v) && v > 0.0; }

inline void check(const Normal& d) {
  require(std::isfinite(d.mean), "Normal", "mean", d.mean, "must be finite");
  require(finite_positive(d.sd), "Normal", "sd", d.sd, "must be finite and > 0");
}
inline void check(const TruncatedNormal& d) {
  require(std::isfinite(d.mu), "TruncatedNormal", "mu", d.mu, "must be finite");
  require(finite_positive(d.sigma), "TruncatedNormal", "sigma", d.sigma, "must be finite and > 0");
  require(!std::isnan(d.lo) && d.lo < d.hi, "TruncatedNormal", "lo", d.lo, "must be below hi");
  require(!std::isnan(d.hi), "TruncatedNormal", "hi", d.hi, "must not be NaN");
}
inline void check(const LogNormal& d) {
  require(std::isfinite(d.mu), "LogNormal", "mu", d.mu, "must be finite");
  require(finite_positive(d.sigma), "LogNormal", "sigma", d.sigma, "must be finite and > 0");
}
inline void check(const Exponential& d) { require(finite_positive(d.mean), "Exponential", "mean", d.mean, "must be finite and > 0"); }
inline void check(const Poisson& d) {
  require(std::isfinite(d.mean) && d.mean >= 0.0, "Poisson", "mean", d.mean, "must be finite and >= 0");
}
inline void check(const NegativeBinomial& d) {
  require(std::isfinite(d.mean) && d.mean >= 0.0, "NegativeBinomial", "mean", d.mean, "must be finite and >= 0");
  require(finite_positive(d.shape), "NegativeBinomial", "shape", d.shape, "must be finite and > 0");
}

}  // namespace splash::detail

#endif
