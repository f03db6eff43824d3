// Conversions from SI quantities to the dimensionless groups the laws take (docs/theory.md, "Units").
// The laws never see SI: convert once at the edge with these helpers.
#ifndef SPLASH_UNITS_HPP
#define SPLASH_UNITS_HPP

#include <splash/export.hpp>

namespace splash {

/// Standard gravity, m/s^2.
inline constexpr double standard_gravity = 9.80665;

/// An impact in dimensionless form: the inputs of Model::ejecta.
struct Impact {
  double fr = 0.0;     ///< impact Froude number V_i / sqrt(g d)
  double theta = 0.0;  ///< impact angle from the horizontal, radians, [1e-6, pi/2]
  double co = 0.0;     ///< cohesion number of the bed, Eq. 6
  double omega = 0.0;  ///< liquid content of the bed, a mass fraction, Eq. 7
};

/// An impact in SI units. Every field must be finite; dimensions must be positive.
struct ImpactSI {
  double speed = 0.0;             ///< impact speed |V_i|, m/s (>= 0)
  double angle = 0.0;             ///< impact angle from the horizontal, radians, [1e-6, pi/2]
  double grain_diameter = 0.0;    ///< mean grain diameter d, m (> 0)
  double grain_density = 2650.0;  ///< grain density rho_p, kg/m^3 (> 0); quartz by default
  double surface_tension = 0.0;   ///< liquid surface tension Gamma, N/m (>= 0); 0.072 for water at 25 C
  double liquid_content = 0.0;    ///< liquid mass / solid mass, a fraction in [0, 1)
  double gravity = standard_gravity;  ///< g, m/s^2 (> 0)
};

/// Fr = V / sqrt(g d). Throws splash::Error for a negative or non-finite speed or a non-positive d or g.
SPLASH_API double froude_number(double speed, double grain_diameter, double gravity = standard_gravity);

/// Eq. 6 with perfect wetting: Co = 6 Gamma / (rho_p d^2 g). Throws splash::Error on invalid input.
SPLASH_API double cohesion_number(double surface_tension, double grain_density, double grain_diameter,
                                  double gravity = standard_gravity);

/// The dimensionless groups of an SI impact (Fr, theta, Co, Omega), validated as above.
SPLASH_API Impact to_dimensionless(const ImpactSI& si);

/// pi, for hosts that compile these headers as C++17 (no std::numbers); the library's own code uses
/// std::numbers::pi, the same double.
inline constexpr double pi = 3.14159265358979323846;

/// Degrees to radians, for angles given the way the paper gives them.
inline constexpr double radians(double degrees) { return degrees * (pi / 180.0); }
/// Radians to degrees.
inline constexpr double degrees(double radians) { return radians * (180.0 / pi); }

}  // namespace splash

#endif
