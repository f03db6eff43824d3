// MeansTable: Bed::means on a grid, interpolated bilinearly (means_table.hpp).
#include <splash/means_table.hpp>

#include "validate.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace splash {
namespace {

// Every field of SplashMeans: the interpolation weighs each alike.
constexpr double SplashMeans::* scalar_fields[] = {&SplashMeans::rebound_probability, &SplashMeans::ejecta_count,
                                                   &SplashMeans::rebound_energy, &SplashMeans::ejecta_energy,
                                                   &SplashMeans::impact_energy};
constexpr Velocity SplashMeans::* vector_fields[] = {&SplashMeans::rebound_velocity, &SplashMeans::ejecta_velocity,
                                                     &SplashMeans::rebound_momentum, &SplashMeans::ejecta_momentum,
                                                     &SplashMeans::impact_momentum};

/// sum_k w[k] m[k] over the four corners of a cell.
SplashMeans weighted(const SplashMeans* const m[4], const double w[4]) {
  SplashMeans out;
  for (auto f : scalar_fields) out.*f = w[0] * (m[0]->*f) + w[1] * (m[1]->*f) + w[2] * (m[2]->*f) + w[3] * (m[3]->*f);
  for (auto f : vector_fields) {
    (out.*f).x = w[0] * (m[0]->*f).x + w[1] * (m[1]->*f).x + w[2] * (m[2]->*f).x + w[3] * (m[3]->*f).x;
    (out.*f).z = w[0] * (m[0]->*f).z + w[1] * (m[1]->*f).z + w[2] * (m[2]->*f).z + w[3] * (m[3]->*f).z;
  }
  return out;
}

/// The cell of x on a grid of `points` nodes from lo to hi, and x's fraction across it.
std::pair<std::size_t, double> locate(double x, double lo, double hi, std::size_t points) {
  const double u = (x - lo) / (hi - lo) * static_cast<double>(points - 1);
  const std::size_t i = std::min(static_cast<std::size_t>(u), points - 2);
  return {i, u - static_cast<double>(i)};
}

}  // namespace

MeansTable::MeansTable(const Bed& bed, double fr_min, double fr_max, std::size_t fr_points, double theta_min,
                       double theta_max, std::size_t theta_points)
    : fr_min_(fr_min),
      fr_max_(fr_max),
      theta_min_(theta_min),
      theta_max_(theta_max),
      fr_points_(fr_points),
      theta_points_(theta_points) {
  detail::check_froude(fr_min, "fr_min");
  detail::check_froude(fr_max, "fr_max");
  detail::check_angle(theta_min, "theta_min");
  detail::check_angle(theta_max, "theta_max");
  if (!(fr_max > fr_min)) detail::throw_invalid("fr_max", -1, fr_max, "must exceed fr_min = " + detail::format_number(fr_min));
  if (!(theta_max > theta_min)) {
    detail::throw_invalid("theta_max", -1, theta_max, "must exceed theta_min = " + detail::format_number(theta_min));
  }
  if (fr_points < 2 || theta_points < 2) {
    throw Error("a means table needs at least 2 points in Fr and in theta (" + std::to_string(fr_points) + " and " +
                std::to_string(theta_points) + " given)");
  }
  std::vector<double> fr, theta;
  for (std::size_t j = 0; j < theta_points; ++j) {
    for (std::size_t i = 0; i < fr_points; ++i) {
      // The ends exactly: a lookup at fr_max or theta_max is a node's value.
      fr.push_back(i + 1 == fr_points ? fr_max : fr_min + (fr_max - fr_min) * static_cast<double>(i) / (fr_points - 1.0));
      theta.push_back(j + 1 == theta_points ? theta_max
                                            : theta_min + (theta_max - theta_min) * static_cast<double>(j) / (theta_points - 1.0));
    }
  }
  nodes_.resize(fr.size());
  bed.means(fr.size(), fr.data(), theta.data(), nodes_.data());
}

void MeansTable::check(double fr, double theta, std::ptrdiff_t index) const {
  if (!(fr >= fr_min_ && fr <= fr_max_)) {
    detail::throw_invalid("Fr", index, fr, "the table covers [" + detail::format_number(fr_min_) + ", " +
                                               detail::format_number(fr_max_) + "]");
  }
  if (!(theta >= theta_min_ && theta <= theta_max_)) {
    detail::throw_invalid("theta", index, theta, "the table covers [" + detail::format_number(theta_min_) + ", " +
                                                     detail::format_number(theta_max_) + "] radians");
  }
}

SplashMeans MeansTable::interpolate(double fr, double theta) const {
  const auto [i, s] = locate(fr, fr_min_, fr_max_, fr_points_);
  const auto [j, t] = locate(theta, theta_min_, theta_max_, theta_points_);
  const std::size_t k = j * fr_points_ + i;
  const SplashMeans* const corners[4] = {&nodes_[k], &nodes_[k + 1], &nodes_[k + fr_points_], &nodes_[k + fr_points_ + 1]};
  const double w[4] = {(1.0 - s) * (1.0 - t), s * (1.0 - t), (1.0 - s) * t, s * t};
  return weighted(corners, w);
}

SplashMeans MeansTable::operator()(double fr, double theta) const {
  check(fr, theta, -1);
  return interpolate(fr, theta);
}

void MeansTable::operator()(std::size_t n, const double* fr, const double* theta, SplashMeans* out) const {
  for (std::size_t i = 0; i < n; ++i) check(fr[i], theta[i], static_cast<std::ptrdiff_t>(i));
  for (std::size_t i = 0; i < n; ++i) out[i] = interpolate(fr[i], theta[i]);
}

}  // namespace splash
