// The impact protocol's measurement (PHYSICS.md, "Ejected grain", "Rebound"), apart from the engine
// that moves the grains: it watches frames of the grains' state every few steps and decides the
// outcome. run_impact feeds it this project's World; the cross-engine check (tests/cross_engine/)
// feeds it another engine's dump of the same impact, so that both are measured by the same rules.
#ifndef PROTOCOL_IMPACT_OBSERVER_HPP
#define PROTOCOL_IMPACT_OBSERVER_HPP

#include "dem/world.hpp"
#include "impact.hpp"
#include "results/records.hpp"

#include <cstddef>
#include <vector>

namespace protocol {

/// One grain as a frame shows it: where it is, how it moves, whether it touches another grain.
struct GrainState {
  double x = 0.0, z = 0.0, vx = 0.0, vz = 0.0;
  bool touching = false;
};

/// The impactor's start on a bed: the bed with the impactor added (its last grain), moving at the
/// impact velocity from clear of every grain, on the line that meets the surface at spec.x.
dem::World start_impact(const dem::World& bed, const ImpactSpec& spec);
/// Holds (World::hold) every mobile bed grain of start_impact's World whose centre lies deeper than
/// `depth` below the bed's top (d): MeasureSpec::active_depth.
void hold_deep_bed(dem::World& world, double depth);

class ImpactObserver {
 public:
  /// `start` is start_impact's World: the bed before the impact (its levels and box) and the impactor.
  ImpactObserver(const dem::World& start, const ImpactSpec& spec, const MeasureSpec& measure);

  /// Takes the frame at time t after the start (grain i's state from `state(i)`, the impactor the
  /// last); true once the outcome is fixed.
  template <class State>
  bool observe(double t, const State& state) {
    frame_.resize(tracks_.size() + 1);
    for (std::size_t i = 0; i < frame_.size(); ++i) frame_[i] = state(i);
    return observe_frame(t);
  }

  const results::ImpactOutcome& outcome() const noexcept { return out_; }

 private:
  /// Per-grain bookkeeping between frames.
  struct Track {
    double level = 0.0;   ///< the height an ejectum must rise `rise` above (MeasureSpec::reference)
    bool touching = true; ///< in contact at the last frame
    double vx = 0.0, vz = 0.0, t = 0.0;  ///< velocity and time when it last lost contact
    bool counted = false;
    bool fixed = false;
  };
  bool observe_frame(double t);

  MeasureSpec m_;
  double g_ = 1.0, r_ = 0.5, v_in_ = 0.0, v_in_z_ = 0.0;
  double box_x0_ = 1e300, box_x1_ = -1e300, floor_ = 1e300, top_ = -1e300;
  std::vector<Track> tracks_;
  std::vector<GrainState> frame_;
  bool rebounded_ = false, impactor_touched_ = false;
  double out_vx_ = 0.0, out_vz_ = 0.0;
  results::ImpactOutcome out_;
};

/// A World's grain i as a frame shows it (in contact: a contact force on it).
GrainState grain_state(const dem::World& world, std::size_t i);

}  // namespace protocol

#endif
