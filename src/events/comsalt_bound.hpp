// COMSALT's summed-speed bound (comsalt_draws.hpp) in the moments: what the ejecta of an event launch
// when each must fit in the speed the impact has left, exactly rather than the families before the
// bound, whose ejection speed is 4.4 times the sampled at Fr = 10 (docs/distributions.md).
#ifndef SPLASH_SRC_COMSALT_BOUND_HPP
#define SPLASH_SRC_COMSALT_BOUND_HPP

#include <array>

namespace splash::detail {

/// The ejecta launched when `n` are attempted, speeds in units of the ejecta's exponential mean mu:
/// K the number launched, x_i their speeds.
struct BoundedEjecta {
  double count = 0.0, count_squared = 0.0;        ///< E[K], E[K^2]
  double speed_sum = 0.0, speed_square_sum = 0.0;  ///< E[sum x_i], E[sum x_i^2]
};

/// The ejecta of COMSALT's bound with n and n + 1 attempted (n >= 0): the event's speed left starts at
/// `budget` mu (Fr / speed_scale, both scale with 1 - e, so it does not depend on e), an ejectum that
/// does not fit in what is left is drawn again, `redraws` times at most, and then the event launches
/// no more. The two counts are one pass: the sums for n + 1 continue those for n.
std::array<BoundedEjecta, 2> bounded_ejecta(double budget, int n, int redraws);

}  // namespace splash::detail

#endif
