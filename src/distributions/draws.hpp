// The library's unchecked draws, shared by the public samplers (sampling.cpp) and the splash-event
// sampler (event.cpp), which check their parameters once per model or per impact instead of per draw.
// The common paths of the normal draws are inline: a splash event takes some eight of them, and the
// call was a tenth of its cost (docs/performance.md); the rare paths stay in sampling.cpp.
#ifndef SPLASH_SRC_DRAWS_HPP
#define SPLASH_SRC_DRAWS_HPP

#include <splash/sampling.hpp>

#include <bit>
#include <cstdint>

namespace splash::detail {

/// The ziggurat of Marsaglia and Tsang (2000) for the standard normal, 256 layers of equal area under
/// f(x) = exp(-x^2 / 2): layer i spans [0, x[i]] (x[0] for the base with its tail, x[1] = r, x[256] = 0).
struct Ziggurat {
  static constexpr int layers = 256;
  static constexpr double r = 3.6541528853610088;  // where the base layer's tail begins
  static constexpr double v = 0.00492867323399;    // the area of each layer
  double x[layers + 1];
  double f[layers + 1];  // exp(-x^2 / 2) at each x
  Ziggurat();
};
extern const Ziggurat ziggurat;

/// The draws that fall outside layer i's rectangle: the wedge under the curve or the base's tail, and
/// a fresh draw when the wedge rejects. `z` is the draw's magnitude, `sign` its sign.
double standard_normal_outside(Generator& g, int i, double sign, double z);

/// The ziggurat's uniform in [0, 1) from the 52 bits of a draw above its layer (bits 0-7) and sign
/// (bit 8), exactly, by the exponent bits of 1 instead of an integer conversion: AVX2 has none from 64
/// bits, and the ejecta's draws (ejecta_draws.cpp) take the same path side by side.
inline double ziggurat_unit(std::uint64_t bits) {
  return std::bit_cast<double>(0x3FF0000000000000ull | (bits >> 12)) - 1.0;
}

/// Standard normal by the ziggurat: 99 % of draws cost one 64-bit draw and a compare.
inline double standard_normal(Generator& g) {
  const std::uint64_t bits = g.next();
  const int i = static_cast<int>(bits & 0xFF);
  const double sign = (bits & 0x100) ? -1.0 : 1.0;
  const double z = ziggurat_unit(bits) * ziggurat.x[i];
  if (z < ziggurat.x[i + 1]) return sign * z;  // inside the rectangle below the next layer
  return standard_normal_outside(g, i, sign, z);
}

/// Marsaglia and Tsang's constants for Gamma(shape, 1): d = shape - 1/3 and c = 1 / sqrt(9 d) (of
/// shape + 1 below 1), computed once per model for the count's gamma instead of at every event.
struct GammaShape {
  double shape, d, c;
};
GammaShape gamma_shape(double shape);

/// Gamma(shape, 1), shape > 0.
double standard_gamma(const GammaShape& s, Generator& g);
inline double standard_gamma(double shape, Generator& g) { return standard_gamma(gamma_shape(shape), g); }
/// Poisson of mean mu >= 0.
double poisson(double mu, Generator& g);

/// Normal(mu, sigma) truncated to [lo, hi] by the inverse cdf: where rejection has missed eight times.
double truncated_normal_by_inversion(double mu, double sigma, double lo, double hi, Generator& g);

/// Normal(mu, sigma) truncated to [lo, hi], lo < hi. Draws of the parent normal, kept when inside:
/// cheap when the truncation keeps much of the mass (a restitution coefficient in [0, 1], an angle in
/// [0, 180]). After eight misses the mass is small, and the inverse cdf takes over (exact at any mass).
inline double truncated_normal(double mu, double sigma, double lo, double hi, Generator& g) {
  for (int attempt = 0; attempt < 8; ++attempt) {
    const double x = mu + sigma * standard_normal(g);
    if (x >= lo && x <= hi) return x;
  }
  return truncated_normal_by_inversion(mu, sigma, lo, hi, g);
}

}  // namespace splash::detail

#endif
