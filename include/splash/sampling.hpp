// Drawing from the distribution families of distributions.hpp, reproducibly. A Lagrangian saltation
// code draws, at every impact, from these families; the same seed must give the same draws on every
// platform and compiler, which the standard library's distributions do not promise. So the library
// brings its generator (xoshiro256**, seeded through splitmix64: the same bits everywhere) and its own
// transformations, whose elementary functions are libm's (the same draws wherever libm gives the same
// values: docs/distributions.md).
//
// A Generator is a small value: give each thread its own (seeded differently, or split() from one),
// and the draws of a run depend on the seeds alone, not on the number of threads.
#ifndef SPLASH_SAMPLING_HPP
#define SPLASH_SAMPLING_HPP

#include <splash/distributions.hpp>
#include <splash/export.hpp>

#include <cstdint>

namespace splash {

/// xoshiro256** (Blackman and Vigna), 2^256 - 1 period, seeded from one 64-bit value by splitmix64.
class SPLASH_API Generator {
 public:
  explicit Generator(std::uint64_t seed = 1) noexcept;
  /// The next 64 random bits. (Inline: the event sampler draws some twenty per event.)
  std::uint64_t next() noexcept {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }
  /// Uniform in (0, 1): 53 random bits, never exactly 0 or 1 (so logarithms and quantiles stay finite).
  double uniform() noexcept { return (static_cast<double>(next() >> 11) + 0.5) * 0x1.0p-53; }
  /// A generator for another stream, seeded from this one's next draw: for a thread or a task.
  Generator split() noexcept;

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) noexcept { return (x << k) | (x >> (64 - k)); }
  std::uint64_t s_[4];
};

/// One draw from each family (parameters checked as by pdf(); throws splash::Error on a bad one).
/// Normal and log-normal: the ziggurat (Marsaglia and Tsang 2000); truncated normal: the parent normal's draws inside the
/// bounds, or (after eight outside) the inverse cdf of a uniform draw; exponential: -mean log U; Poisson: inversion by sequential search below a mean of 30,
/// the transformed rejection of Hoermann (PTRS) above; negative binomial: Poisson of a gamma-distributed
/// mean (shape k, scale mean / k), the gamma by Marsaglia and Tsang.
SPLASH_API double sample(const Normal& d, Generator& g);
SPLASH_API double sample(const TruncatedNormal& d, Generator& g);
SPLASH_API double sample(const LogNormal& d, Generator& g);
SPLASH_API double sample(const Exponential& d, Generator& g);
SPLASH_API double sample(const Poisson& d, Generator& g);
SPLASH_API double sample(const NegativeBinomial& d, Generator& g);

}  // namespace splash

#endif
