// The COMSALT splash event (ComsaltLaws, event.hpp): its draws, for the event sampler (event.cpp).
// The families are independent of the impact angle, and the count of the rebound; the ejecta's speeds
// follow the rebound's e.
#ifndef SPLASH_SRC_COMSALT_DRAWS_HPP
#define SPLASH_SRC_COMSALT_DRAWS_HPP

#include "distributions/draws.hpp"
#include "event_laws.hpp"
#include "elementary.hpp"
#include "model/model_impl.hpp"

#include <cmath>

namespace splash::detail {

/// COMSALT's rebound probability at Froude number fr.
inline double comsalt_rebound_probability(const ComsaltLaws& laws, double fr) {
  return laws.rebound_probability_max * -std::expm1(-fr / laws.rebound_fr_scale);
}

/// An exponential angle of mean `mean_deg` degrees, clipped to the laws' angles, in radians.
inline double comsalt_angle(const ComsaltLaws& laws, double mean_deg, Generator& g) {
  const double deg = std::fmin(laws.angle_hi_deg, std::fmax(laws.angle_lo_deg, -mean_deg * std::log(g.uniform())));
  return deg * radians_per_degree;
}

/// One COMSALT event of an impact with validated fr > 0 and mean ejecta count n_mean, into `sink`.
/// COMSALT's bound: the speeds of the rebound and the ejecta sum to at most the impact's, which bounds
/// their energy too (sum v_i^2 <= (sum v_i)^2 <= fr^2 (1 - e)^2 <= fr^2 (1 - e^2)). An ejectum whose
/// speed exceeds what is left is drawn again, at most energy_redraws times, and then the event ejects no
/// more grains (COMSALT instead shrinks every ejectum's uniform together until all fit).
template <typename Sink>
void draw_comsalt_event(const ComsaltLaws& laws, double fr, double n_mean, Generator& g, Sink& sink) {
  double e = 0.0;  // COMSALT's alpha_R, 0 without a rebound
  if (g.uniform() < comsalt_rebound_probability(laws, fr)) {
    const double x = laws.e_squared_mean + laws.e_squared_sd * standard_normal(g);
    e = std::sqrt(std::fmin(laws.e_squared_hi, std::fmax(laws.e_squared_lo, x)));
    const SinCos direction = sincos_half_turn(comsalt_angle(laws, laws.rebound_angle_mean_deg, g));
    sink.rebound(e, e * fr * direction.cos, e * fr * direction.sin);
  }
  if (laws.no_rebound_rule && e == 0.0 && n_mean < 1.0) return;  // COMSALT's rule: no rebound, no ejecta
  double speed_left = fr * (1.0 - e);
  // The mean rounded up with the probability of its fractional part, down otherwise.
  const double whole = std::floor(n_mean);
  const double n = whole + (g.uniform() < n_mean - whole ? 1.0 : 0.0);
  const double speed_mean = laws.ejection_speed_scale * (1.0 - e);
  for (double k = 0.0; k < n; k += 1.0) {
    int misses = 0;
    double speed = -speed_mean * std::log(g.uniform());
    while (speed > speed_left && misses < energy_redraws) {
      ++misses;
      speed = -speed_mean * std::log(g.uniform());
    }
    if (misses > 0) sink.energy_limited();
    if (speed > speed_left) break;  // what is left launches no more grains
    const SinCos direction = sincos_half_turn(comsalt_angle(laws, laws.ejection_angle_mean_deg, g));
    sink.ejectum(speed * direction.cos, speed * direction.sin);
    speed_left -= speed;
  }
}

}  // namespace splash::detail

#endif
