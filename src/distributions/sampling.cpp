#include <splash/sampling.hpp>

#include "distribution_checks.hpp"
#include "draws.hpp"

#include <cmath>

namespace splash {
namespace {

std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

/// 1 / k for the Poisson search (k < size covers a mean below 30 but in rare draws).
struct Reciprocals {
  static constexpr int size = 128;
  double of[size];
  Reciprocals() {
    of[0] = 0.0;
    for (int k = 1; k < size; ++k) of[k] = 1.0 / k;
  }
};

const Reciprocals reciprocals;

}  // namespace

namespace detail {

// Built once from r and v.
Ziggurat::Ziggurat() {
  x[0] = v / std::exp(-0.5 * r * r);
  x[1] = r;
  for (int i = 1; i < layers - 1; ++i) x[i + 1] = std::sqrt(-2.0 * std::log(v / x[i] + std::exp(-0.5 * x[i] * x[i])));
  x[layers] = 0.0;
  for (int i = 0; i <= layers; ++i) f[i] = std::exp(-0.5 * x[i] * x[i]);
}

const Ziggurat ziggurat;

double standard_normal_outside(Generator& g, int i, double sign, double z) {
  if (i == 0) {
    // The tail beyond r (Marsaglia 1964): r + a with a exponential, accepted with exp(-a^2 / 2).
    for (;;) {
      const double a = -std::log(g.uniform()) / Ziggurat::r, b = -std::log(g.uniform());
      if (b + b > a * a) return sign * (Ziggurat::r + a);
    }
  }
  // The wedge between the layer's rectangle and the curve.
  const double y = ziggurat.f[i + 1] + g.uniform() * (ziggurat.f[i] - ziggurat.f[i + 1]);
  if (y < std::exp(-0.5 * z * z)) return sign * z;
  return standard_normal(g);
}

GammaShape gamma_shape(double shape) {
  const double d = (shape < 1.0 ? shape + 1.0 : shape) - 1.0 / 3.0;
  return {shape, d, 1.0 / std::sqrt(9.0 * d)};
}

/// Gamma(shape, 1) by Marsaglia and Tsang (2000); shape < 1 through Gamma(shape + 1) U^(1/shape).
double standard_gamma(const GammaShape& s, Generator& g) {
  const double d = s.d, c = s.c;
  for (;;) {
    const double x = standard_normal(g);
    double v = 1.0 + c * x;
    if (v <= 0.0) continue;
    v = v * v * v;
    const double u = g.uniform();
    // Their squeeze first: inside the acceptance region, and it spares the two logarithms in 98 % of
    // the draws (the same draws are kept, so the same values come out).
    const double x2 = x * x;
    if (u < 1.0 - 0.0331 * x2 * x2 || std::log(u) < 0.5 * x2 + d - d * v + d * std::log(v)) {
      return s.shape < 1.0 ? d * v * std::pow(g.uniform(), 1.0 / s.shape) : d * v;
    }
  }
}

/// Poisson of mean mu >= 0: inversion below 30, Hoermann's transformed rejection with squeeze (PTRS,
/// 1993) above, where inversion's expected mu steps would cost too much.
double poisson(double mu, Generator& g) {
  if (mu == 0.0) return 0.0;
  if (mu < 30.0) {
    // The search's steps multiply by mu / k: by the reciprocals' table, since a division per step
    // would be the longest chain of a splash event's draw.
    double p = std::exp(-mu), cumulative = p;
    const double u = g.uniform();
    int k = 0;
    while (u > cumulative && p > 0.0) {
      ++k;
      p *= k < reciprocals.size ? mu * reciprocals.of[k] : mu / k;
      cumulative += p;
    }
    return k;
  }
  const double root = std::sqrt(mu), log_mu = std::log(mu);
  const double b = 0.931 + 2.53 * root, a = -0.059 + 0.02483 * b;
  const double inv_alpha = 1.1239 + 1.1328 / (b - 3.4), v_r = 0.9277 - 3.6224 / (b - 2.0);
  for (;;) {
    const double u = g.uniform() - 0.5, v = g.uniform();
    const double us = 0.5 - std::fabs(u);
    const double k = std::floor((2.0 * a / us + b) * u + mu + 0.43);
    if (us >= 0.07 && v <= v_r) return k;
    if (k < 0.0 || (us < 0.013 && v > us)) continue;
    if (std::log(v) + std::log(inv_alpha) - std::log(a / (us * us) + b) <= -mu + k * log_mu - std::lgamma(k + 1.0)) {
      return k;
    }
  }
}

double truncated_normal_by_inversion(double mu, double sigma, double lo, double hi, Generator& g) {
  return quantile(TruncatedNormal{mu, sigma, lo, hi}, g.uniform());
}

}  // namespace detail

using detail::poisson;
using detail::standard_gamma;
using detail::standard_normal;

Generator::Generator(std::uint64_t seed) noexcept {
  for (auto& word : s_) word = splitmix64(seed);
}

Generator Generator::split() noexcept { return Generator(next()); }

double sample(const Normal& d, Generator& g) {
  detail::check(d);
  return d.mean + d.sd * standard_normal(g);
}

double sample(const TruncatedNormal& d, Generator& g) {
  detail::check(d);
  return detail::truncated_normal(d.mu, d.sigma, d.lo, d.hi, g);
}

double sample(const LogNormal& d, Generator& g) {
  detail::check(d);
  return std::exp(d.mu + d.sigma * standard_normal(g));
}

double sample(const Exponential& d, Generator& g) {
  detail::check(d);
  return -d.mean * std::log(g.uniform());
}

double sample(const Poisson& d, Generator& g) {
  detail::check(d);
  return poisson(d.mean, g);
}

double sample(const NegativeBinomial& d, Generator& g) {
  detail::check(d);
  return d.mean == 0.0 ? 0.0 : poisson(standard_gamma(d.shape, g) * (d.mean / d.shape), g);
}

}  // namespace splash
