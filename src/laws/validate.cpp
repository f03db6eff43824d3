#include "validate.hpp"

#include <splash/errors.hpp>

#include <array>
#include <charconv>
#include <numbers>

namespace splash::detail {

std::string format_number(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  std::array<char, 32> buf{};
  const auto result = std::to_chars(buf.data(), buf.data() + buf.size(), x);
  return std::string(buf.data(), result.ptr);
}

std::string argument_name(std::string_view name, std::ptrdiff_t index) {
  std::string out(name);
  if (index >= 0) {  // piecewise: GCC 12 misreads "[" + s + "]" here as an overlapping copy (-Wrestrict)
    out += '[';
    out += std::to_string(index);
    out += ']';
  }
  return out;
}

void throw_invalid(std::string_view name, std::ptrdiff_t index, double value, std::string_view rule) {
  throw Error(argument_name(name, index) + " = " + format_number(value) + " is invalid: " + std::string(rule));
}

void check_froude(double fr, std::string_view name, std::ptrdiff_t index) {
  if (!valid_froude(fr)) throw_invalid(name, index, fr, "the impact Froude number must be in [0, 1e4]");
}

void check_angle(double theta, std::string_view name, std::ptrdiff_t index) {
  if (valid_angle(theta)) return;
  // Name the angle in degrees too: the commonest mistake is passing degrees where radians are expected.
  const std::string rule = "the impact angle must be in [1e-6, pi/2] radians, i.e. [6e-5, 90] degrees (" +
                           format_number(theta * 180.0 / std::numbers::pi) + " deg given)";
  throw_invalid(name, index, theta, rule);
}

void check_cohesion(double co, std::string_view name, std::ptrdiff_t index) {
  if (!valid_cohesion(co)) throw_invalid(name, index, co, "the cohesion number must be finite and >= 0");
}

void check_liquid(double omega, std::string_view name, std::ptrdiff_t index) {
  if (!valid_liquid(omega)) {
    throw_invalid(name, index, omega, "the liquid content is a mass fraction in [0, 1) (0.01 means 1 %)");
  }
}

void check_positive(double x, std::string_view name, std::string_view unit) {
  if (!(x > 0.0 && x <= 1e300)) throw_invalid(name, -1, x, "must be finite and > 0 " + std::string(unit));
}

void check_non_negative(double x, std::string_view name, std::string_view unit) {
  if (!(x >= 0.0 && x <= 1e300)) throw_invalid(name, -1, x, "must be finite and >= 0 " + std::string(unit));
}

}  // namespace splash::detail
