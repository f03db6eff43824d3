// The library's unchecked draws (sampling.cpp), shared by the public samplers and the splash-event
// sampler (event.cpp), which check their parameters once per model or per impact instead of per draw.
#ifndef SPLASH_SRC_DRAWS_HPP
#define SPLASH_SRC_DRAWS_HPP

#include <splash/sampling.hpp>

namespace splash::detail {

/// Standard normal by the ziggurat.
double standard_normal(Generator& g);
/// Gamma(shape, 1), shape > 0.
double standard_gamma(double shape, Generator& g);
/// Poisson of mean mu >= 0.
double poisson(double mu, Generator& g);
/// Normal(mu, sigma) truncated to [lo, hi], lo < hi.
double truncated_normal(double mu, double sigma, double lo, double hi, Generator& g);

}  // namespace splash::detail

#endif
