#include "impact_options.hpp"

#include "sweep.hpp"
#include "validate.hpp"

#include <splash/errors.hpp>

#include <CLI/CLI.hpp>

namespace splash::cli {
namespace {

RangePolicy parse_policy(const std::string& text) {
  if (text == "error") return RangePolicy::error;
  if (text == "warn") return RangePolicy::warn_once;
  if (text == "extrapolate") return RangePolicy::extrapolate;
  throw Error("--range-policy '" + text + "': expected error, warn or extrapolate");
}

/// A flag's value list may not be empty: an empty --co would otherwise read as the flag left out (0).
const CLI::Validator not_empty(
    [](const std::string& text) { return text.empty() ? std::string("an empty value (give a number, a list or a sweep)") : std::string(); },
    "", "not empty");

}  // namespace

void add_impact_options(CLI::App& command, ImpactOptions& options) {
  command.add_option("--fr", options.fr, "Impact Froude number V/sqrt(g d), >= 0")->check(not_empty);
  command.add_option("--theta", options.theta, "Impact angle from the horizontal, degrees, [6e-5, 90]")->required()->check(not_empty);
  command.add_option("--co", options.co, "Cohesion number 6 Gamma/(rho_p d^2 g), >= 0 (default 0)")->check(not_empty);
  command.add_option("--omega", options.omega, "Liquid content, mass fraction in [0, 1): 0.01 is 1 % (default 0)")
      ->check(not_empty);
  command.add_option("--speed", options.speed, "SI: impact speed, m/s (instead of --fr; needs --diameter)")->check(not_empty);
  command.add_option("--diameter", options.diameter, "SI: mean grain diameter, m");
  command.add_option("--grain-density", options.grain_density, "SI: grain density, kg/m^3")->capture_default_str();
  command.add_option("--surface-tension", options.surface_tension,
                     "SI: liquid surface tension, N/m (instead of --co; 0.072 for water)")
      ->check(not_empty);
  command.add_option("--gravity", options.gravity, "SI: gravitational acceleration, m/s^2")->capture_default_str();
  command.add_option("--model", options.model, "Built-in model name or path to a model file")->capture_default_str();
  command
      .add_option("--range-policy", options.range_policy,
                  "Inputs outside the model's calibrated range: error, warn or extrapolate")
      ->capture_default_str();
}

Model load_model(const ImpactOptions& o) { return Model::load(o.model).with_range_policy(parse_policy(o.range_policy)); }

std::vector<double> angles_in_degrees(const ImpactOptions& o) {
  std::vector<double> out = parse_sweep(o.theta, "--theta");
  for (double deg : out) {
    if (!(deg >= 6e-5 && deg <= 90.0)) {
      throw Error("--theta " + o.theta + ": the impact angle is in degrees from the horizontal, in [6e-5, 90]");
    }
  }
  return out;
}

std::vector<double> froude_numbers(const ImpactOptions& o) {
  if (!o.fr.empty() && !o.speed.empty()) throw Error("give either --fr or --speed, not both");
  if (o.fr.empty() && o.speed.empty()) throw Error("the impact needs --fr (or --speed with --diameter)");
  if (!o.fr.empty()) return parse_sweep(o.fr, "--fr");
  if (!o.diameter) throw Error("--speed needs --diameter (the mean grain diameter, m)");
  std::vector<double> out;
  for (double v : parse_sweep(o.speed, "--speed")) out.push_back(froude_number(v, *o.diameter, o.gravity));
  return out;
}

std::vector<double> cohesion_numbers(const ImpactOptions& o) {
  if (!o.co.empty() && !o.surface_tension.empty()) throw Error("give either --co or --surface-tension, not both");
  if (o.surface_tension.empty()) return o.co.empty() ? std::vector<double>{0.0} : parse_sweep(o.co, "--co");
  if (!o.diameter) throw Error("--surface-tension needs --diameter (the mean grain diameter, m)");
  std::vector<double> out;
  for (double gamma : parse_sweep(o.surface_tension, "--surface-tension")) {
    out.push_back(cohesion_number(gamma, o.grain_density, *o.diameter, o.gravity));
  }
  return out;
}

std::vector<double> liquid_contents(const ImpactOptions& o) {
  return o.omega.empty() ? std::vector<double>{0.0} : parse_sweep(o.omega, "--omega");
}

void check_table_rows(double rows) {
  if (rows > static_cast<double>(max_table_rows)) {
    throw Error("the sweeps combine into " + detail::format_number(rows) + " rows, more than the " +
                std::to_string(max_table_rows) + " a table holds: split them over several runs");
  }
}

}  // namespace splash::cli
