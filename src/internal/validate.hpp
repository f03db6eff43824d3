// Checks of physical inputs, shared by the laws, the model, the C API and the CLI so that every
// entry point words an invalid input the same way: "NAME = VALUE is invalid: RULE".
#ifndef SPLASH_SRC_VALIDATE_HPP
#define SPLASH_SRC_VALIDATE_HPP

#include <cmath>
#include <cstddef>
#include <numbers>
#include <string>
#include <string_view>

namespace splash::detail {

/// pi/2, and the largest angle accepted as a normal impact: a few ulps of slack so that an angle
/// converted from 90 degrees is never refused for rounding.
inline constexpr double half_pi = std::numbers::pi / 2.0;
inline constexpr double max_angle = half_pi * (1.0 + 1e-14);

/// The grazing end of the angles taken, 1e-6 rad (6e-5 deg): Eq. 9's e_z = A_z / sin(theta) - B_z
/// grows without bound as theta falls, and overflows below 1e-308.
inline constexpr double min_angle = 1e-6;

/// The largest impact Froude number taken, 1e4: saltation impacts lie below a few hundred (sand at
/// 5 m/s: Fr = 100), and N_ej, which grows like Fr, stays a few thousand grains an impact, so that a
/// sampled event fits in memory and its moments stay finite.
inline constexpr double max_froude = 1e4;

/// Shortest decimal text that reads back to the same double ("nan", "inf" for those).
std::string format_number(double x);

/// "name" or "name[index]" when index >= 0.
std::string argument_name(std::string_view name, std::ptrdiff_t index);

[[noreturn]] void throw_invalid(std::string_view name, std::ptrdiff_t index, double value, std::string_view rule);

// Predicates that are false for NaN (every comparison with NaN is false) and combine with & rather
// than && so that they compile without branches and batched loops vectorise.
inline bool valid_froude(double fr) { return (fr >= 0.0) & (fr <= max_froude); }
inline bool valid_angle(double theta) { return (theta >= min_angle) & (theta <= max_angle); }
inline bool valid_cohesion(double co) { return (co >= 0.0) & (co <= 1e300); }
inline bool valid_liquid(double omega) { return (omega >= 0.0) & (omega < 1.0); }

void check_froude(double fr, std::string_view name = "Fr", std::ptrdiff_t index = -1);
void check_angle(double theta, std::string_view name = "theta", std::ptrdiff_t index = -1);
void check_cohesion(double co, std::string_view name = "Co", std::ptrdiff_t index = -1);
void check_liquid(double omega, std::string_view name = "Omega", std::ptrdiff_t index = -1);
/// Finite and > 0 (a diameter, a density, gravity).
void check_positive(double x, std::string_view name, std::string_view unit);
/// Finite and >= 0 (a speed, a surface tension).
void check_non_negative(double x, std::string_view name, std::string_view unit);

}  // namespace splash::detail

#endif
