// Raw moments of one impact's splash (E[X], E[X^2] of each quantity, with the weight that averages
// it over impacts): what each family kind computes (family_kinds.hpp: moments.cpp, comsalt_moments.cpp)
// and moments.cpp averages over impact speeds.
#ifndef SPLASH_SRC_IMPACT_RAW_HPP
#define SPLASH_SRC_IMPACT_RAW_HPP

#include <splash/event.hpp>

#include <cmath>

namespace splash::detail {

/// E[X], E[X^2] of one quantity.
struct Raw {
  double m1 = 0.0, m2 = 0.0;
  void add(const Raw& r, double weight) {
    m1 += weight * r.m1;
    m2 += weight * r.m2;
  }
  void scale(double s) {
    m1 *= s;
    m2 *= s;
  }
  Moment moment() const { return {m1, std::fmax(0.0, m2 - m1 * m1)}; }
};

/// Expectations of an angle under a normal truncated to (0, pi): the angle and its cosine and sine.
struct AngleRaw {
  Raw angle, cos, sin;
  void add(const AngleRaw& r, double weight) {
    angle.add(r.angle, weight);
    cos.add(r.cos, weight);
    sin.add(r.sin, weight);
  }
};

/// Raw moments of one impact, each with the weight that averages it over impacts.
struct ImpactRaw {
  double probability = 0.0;  // weight of the rebound quantities
  Raw e, rebound_vx, rebound_vz;
  AngleRaw rebound_angle;
  Raw count;
  double count_mean = 0.0;  // weight of the per-grain quantities
  Raw speed, ejection_vx, ejection_vz;
  AngleRaw ejection_angle;
  double fr_cos = 0.0, fr_sin = 0.0, energy_in = 0.0, energy_out = 0.0;  // the impact's momentum and energy
  double momentum_out_x = 0.0, momentum_out_z = 0.0;
};

}  // namespace splash::detail

#endif
