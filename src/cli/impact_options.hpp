// The impact flags shared by `splash eval`, `splash sample` and `splash moments`: the impact (Fr or an
// SI speed), its angle, the bed (Co or an SI surface tension, Omega), the model and its range policy.
#ifndef SPLASH_CLI_IMPACT_OPTIONS_HPP
#define SPLASH_CLI_IMPACT_OPTIONS_HPP

#include <splash/model.hpp>
#include <splash/units.hpp>

#include <optional>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace splash::cli {

struct ImpactOptions {
  std::string fr, theta, co, omega;    // dimensionless inputs (lists or sweeps)
  std::string speed, surface_tension;  // SI inputs (lists or sweeps)
  std::optional<double> diameter;      // m
  double grain_density = 2650.0;       // kg/m^3
  double gravity = standard_gravity;   // m/s^2
  std::string model = "ralaiarisoa2022";
  std::string range_policy = "warn";
};

/// Registers the flags on `command` (--theta required; --fr or --speed checked by froude_numbers).
void add_impact_options(CLI::App& command, ImpactOptions& options);

/// The model with its range policy.
Model load_model(const ImpactOptions& o);
/// Froude numbers from --fr, or from --speed and --diameter. Throws Error if neither or both are given.
std::vector<double> froude_numbers(const ImpactOptions& o);
/// Impact angles in degrees from --theta, each in [6e-5, 90] (the library's [1e-6, pi/2] rad).
std::vector<double> angles_in_degrees(const ImpactOptions& o);
/// Cohesion numbers from --co, or from --surface-tension (Eq. 6); {0} when neither is given.
std::vector<double> cohesion_numbers(const ImpactOptions& o);
/// Liquid contents from --omega; {0} when not given.
std::vector<double> liquid_contents(const ImpactOptions& o);

/// The most rows a table command (eval, moments) holds: its output is aligned, so it is written
/// whole at the end, about 500 bytes a row.
inline constexpr std::size_t max_table_rows = 1'000'000;
/// Throws Error when the combinations of the sweeps, `rows` of them, exceed max_table_rows, before
/// any is evaluated.
void check_table_rows(double rows);

}  // namespace splash::cli

#endif
