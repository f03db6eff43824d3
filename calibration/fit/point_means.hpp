// Impacts grouped into points, (packing, Co, Omega, theta, Fr), with the sums for the means of N_ej, e
// and e_z and their standard errors: what the packings' spread and the cross-validation compare.
#ifndef FIT_POINT_MEANS_HPP
#define FIT_POINT_MEANS_HPP

#include "results/records.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <set>
#include <tuple>
#include <vector>

namespace fit {

/// A point: its packing (0: pooled over packings), bed and impact.
using PointKey = std::tuple<std::uint64_t, double, double, double, double>;

/// Sums for a mean and its standard error.
struct Sums {
  std::size_t n = 0;
  double sum = 0.0, squares = 0.0;
  void add(double x) {
    ++n;
    sum += x;
    squares += x * x;
  }
  double mean() const { return n > 0 ? sum / static_cast<double>(n) : std::nan(""); }
  /// sd / sqrt(n), NaN for fewer than two values.
  double se() const {
    if (n < 2) return std::nan("");
    const double m = mean(), var = std::max(0.0, (squares - static_cast<double>(n) * m * m) / static_cast<double>(n - 1));
    return std::sqrt(var / static_cast<double>(n));
  }
};

struct PointSums {
  Sums n_ej, e, ez;
  std::set<std::uint64_t> packings;
};

/// The records' points, each packing apart or (`pooled`) every packing's impacts together.
inline std::map<PointKey, PointSums> points_of(const std::vector<const results::ImpactRecord*>& records, bool pooled) {
  std::map<PointKey, PointSums> out;
  for (const auto* r : records) {
    PointSums& p = out[{pooled ? 0 : r->packing, r->co, r->omega, r->theta_deg, r->fr}];
    p.packings.insert(r->packing);
    p.n_ej.add(static_cast<double>(r->outcome.ejecta.size()));
    if (r->outcome.rebound) {
      p.e.add(r->outcome.e);
      p.ez.add(r->outcome.e_z);
    }
  }
  return out;
}

}  // namespace fit

#endif
