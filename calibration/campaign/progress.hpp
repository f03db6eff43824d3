// The time a campaign run has left, from the impacts finished so far, each weighed by its expected
// cost. A bed's impacts cost in proportion to its grains and its steps per time unit (a stiff bed's
// dt of 5e-5 instead of 9e-5 nearly doubles them). The cost also rises with Fr (0.5 to 1.8 s of a
// core an impact from Fr = 10 to 50 in quick.toml), which no weight here models: the runner takes
// impacts in a shuffled order, so that what is done is a fair sample of what is left (in plan order,
// cheap beds and low Fr would come first).
#ifndef CAMPAIGN_PROGRESS_HPP
#define CAMPAIGN_PROGRESS_HPP

#include <cstddef>
#include <limits>
#include <numeric>
#include <vector>

namespace campaign {

/// Expected cost of one impact on a bed of `grains` grains stepped at `dt`: its grain-steps per unit
/// of simulated time (an impact's simulated duration hardly depends on Fr: 1.5 to 2.7 time units on
/// average over the committed campaigns).
inline double expected_impact_cost(std::size_t grains, double dt) { return static_cast<double>(grains) / dt; }

class Progress {
 public:
  /// The expected cost of each impact to be run.
  explicit Progress(const std::vector<double>& costs) : total_(std::accumulate(costs.begin(), costs.end(), 0.0)) {}
  /// One impact of this expected cost finished.
  void finished(double cost) { done_ += cost; }
  /// Seconds left after `elapsed` seconds: elapsed times the cost left over the cost done; infinity
  /// before anything finished.
  double seconds_left(double elapsed) const {
    return done_ > 0.0 ? elapsed * (total_ - done_) / done_ : std::numeric_limits<double>::infinity();
  }

 private:
  double total_ = 0.0;
  double done_ = 0.0;
};

}  // namespace campaign

#endif
