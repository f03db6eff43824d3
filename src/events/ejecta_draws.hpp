// The ejecta's candidates, drawn up to eight side by side (event.cpp keeps or refuses them in order).
// One at a time, each ejectum was a chain of dependent steps (a normal, an exp, a second normal, a
// direction) broken by a branch that the rise cut takes either way about as often: that chain and its
// mispredictions were most of an event's cost (docs/performance.md). Side by side, the arithmetic of
// eight vectorises, and only the rare draws (the ziggurat's wedges and tail, angles outside [0, pi])
// leave the vector path.
#ifndef SPLASH_SRC_EJECTA_DRAWS_HPP
#define SPLASH_SRC_EJECTA_DRAWS_HPP

#include <splash/sampling.hpp>

namespace splash::detail {

/// The ejecta's parent families at one impact: ln speed normal (in ln sqrt(g d)); the angle (rad)
/// given the standardised ln speed z normal with centre angle + angle_per_z z and spread
/// angle_sd_given_speed, truncated to [0, pi]; a candidate rises when z > z_cut and its vertical
/// speed is at least min_vz (0 and -infinity: no cut).
struct EjectaParent {
  double ln_speed, ln_speed_sd;
  double angle, angle_per_z, angle_sd_given_speed;
  double z_cut, min_vz;
};

/// Up to eight candidates in the order they were drawn: `count` of them, and `rising` has bit l set
/// when candidate l rises.
struct EjectaCandidates {
  static constexpr int lanes = 8;
  double speed_squared[lanes], vx[lanes], vz[lanes];
  int count;
  unsigned rising;
};

/// Draws the next `count` candidates (1 to 8) from g, the same draws for the same generator state
/// everywhere. Where every candidate rises (no cut), an event needs as many as it has ejecta left, and
/// drawing only those saves the rest of a block's draws.
void draw_ejecta_candidates(const EjectaParent& parent, int count, Generator& g, EjectaCandidates& out);

}  // namespace splash::detail

#endif
