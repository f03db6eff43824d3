// The splash's means and fluxes (SplashMeans) tabulated on one bed, for a continuum code's per-cell
// call: Bed::means costs tens of microseconds (quadrature), a lookup here tens of nanoseconds.
#ifndef SPLASH_MEANS_TABLE_HPP
#define SPLASH_MEANS_TABLE_HPP

#include <splash/event.hpp>
#include <splash/export.hpp>
#include <splash/model.hpp>

#include <cstddef>
#include <vector>

namespace splash {

/// SplashMeans of one bed on a grid uniform in Fr and in theta, interpolated bilinearly between its
/// nodes (at a node, Bed::means itself). Immutable once built; lookups are thread-safe.
///
/// Accuracy: the means are smooth in theta and, above the bed's threshold, nearly linear in Fr; the
/// largest interpolation errors sit at the threshold, where a hinge law has its kink. Check a table
/// against Bed::means at the cell centres you care about (tests/runtime/test_means_table.cpp does
/// for the shipped models: 64 x 32 nodes over Fr 10 to 120 and theta 5 to 85 deg).
class SPLASH_API MeansTable {
 public:
  /// Tabulates `bed` at fr_points Froude numbers from fr_min to fr_max and theta_points angles from
  /// theta_min to theta_max (radians): fr_points * theta_points calls of Bed::means, so 30 to 40 us
  /// each. Throws Error for a grid that is not one (min >= max, fewer than 2 points, Fr < 0, angles
  /// outside [1e-6, pi/2]) and whatever Bed::means throws (a model without [distributions], an input
  /// outside its calibrated range under RangePolicy::error).
  MeansTable(const Bed& bed, double fr_min, double fr_max, std::size_t fr_points, double theta_min, double theta_max,
             std::size_t theta_points);

  /// The interpolated means at (fr, theta). Throws Error for a point outside the table (naming it
  /// and the table's range).
  SplashMeans operator()(double fr, double theta) const;
  /// n lookups into out; every point is checked first (a bad one named by its index, nothing written).
  void operator()(std::size_t n, const double* fr, const double* theta, SplashMeans* out) const;

  double fr_min() const { return fr_min_; }
  double fr_max() const { return fr_max_; }
  double theta_min() const { return theta_min_; }
  double theta_max() const { return theta_max_; }

 private:
  SplashMeans interpolate(double fr, double theta) const;
  void check(double fr, double theta, std::ptrdiff_t index) const;

  double fr_min_, fr_max_, theta_min_, theta_max_;
  std::size_t fr_points_, theta_points_;
  std::vector<SplashMeans> nodes_;  ///< theta-major: nodes_[i_theta * fr_points_ + i_fr]
};

}  // namespace splash

#endif
