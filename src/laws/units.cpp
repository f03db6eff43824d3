#include <splash/units.hpp>

#include "validate.hpp"

#include <cmath>

namespace splash {

double froude_number(double speed, double grain_diameter, double gravity) {
  detail::check_non_negative(speed, "speed", "(m/s)");
  detail::check_positive(grain_diameter, "grain diameter", "(m)");
  detail::check_positive(gravity, "gravity", "(m/s^2)");
  return speed / std::sqrt(gravity * grain_diameter);
}

double cohesion_number(double surface_tension, double grain_density, double grain_diameter, double gravity) {
  detail::check_non_negative(surface_tension, "surface tension", "(N/m)");
  detail::check_positive(grain_density, "grain density", "(kg/m^3)");
  detail::check_positive(grain_diameter, "grain diameter", "(m)");
  detail::check_positive(gravity, "gravity", "(m/s^2)");
  return 6.0 * surface_tension / (grain_density * grain_diameter * grain_diameter * gravity);
}

Impact to_dimensionless(const ImpactSI& si) {
  detail::check_angle(si.angle, "angle");
  detail::check_liquid(si.liquid_content, "liquid content");
  Impact out;
  out.fr = froude_number(si.speed, si.grain_diameter, si.gravity);
  out.theta = si.angle;
  out.co = cohesion_number(si.surface_tension, si.grain_density, si.grain_diameter, si.gravity);
  out.omega = si.liquid_content;
  return out;
}

}  // namespace splash
