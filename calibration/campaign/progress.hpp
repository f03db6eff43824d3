// An impact's expected cost, by which a run hands its impacts out (costliest first) and weighs what is
// left, and the time a run has left from the impacts finished so far.
#ifndef CAMPAIGN_PROGRESS_HPP
#define CAMPAIGN_PROGRESS_HPP

#include <cstddef>
#include <limits>
#include <numeric>
#include <vector>

namespace campaign {

/// Expected cost of one impact at `fr` on a bed of `grains` grains stepped at `dt`, in grain-steps: an
/// impact costs in proportion to its grains, its steps per time unit (a stiff bed's dt of 5e-5 instead
/// of 9e-5 nearly doubles it) and its simulated duration until the outcome is fixed, which grows with
/// Fr: 1.21 + 0.0162 Fr time units on average over the 37,220 committed impacts (Fr 5 to 120; within
/// 10 % of the mean at the Fr values of 87 % of them, tests/bench/cluster_scaling.py prints the fit). The
/// seconds of a core follow the duration: 0.51 and 1.84 s at Fr = 10 and 50 in quick.toml, whose mean
/// durations there are 0.81 and 3.08.
inline double expected_impact_cost(std::size_t grains, double dt, double fr) {
  return static_cast<double>(grains) / dt * (1.21 + 0.0162 * fr);
}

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
