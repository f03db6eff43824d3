// Reproducible random numbers for the protocols, the campaign plan and the fits' bootstrap:
// std::mt19937_64 is specified bit for bit by the C++ standard, but the standard distributions are
// not, so the conversions to doubles are written here.
#ifndef COMMON_RANDOM_HPP
#define COMMON_RANDOM_HPP

#include <cstdint>
#include <random>

namespace common {

class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  /// Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

 private:
  std::mt19937_64 engine_;
};

}  // namespace common

#endif
