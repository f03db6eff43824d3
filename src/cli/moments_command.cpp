// `splash moments`: means and variances of the splash event of each impact (Bed::moments), or averaged
// over a distribution of impact Froude numbers.
#include "commands.hpp"
#include "impact_options.hpp"
#include "sweep.hpp"
#include "table_writer.hpp"

#include <splash/splash.hpp>

#include <CLI/CLI.hpp>

#include <iostream>
#include <limits>
#include <memory>

namespace splash::cli {
namespace {

struct MomentsOptions {
  ImpactOptions impact;
  std::string fr_distribution;  // FAMILY:a[:b]; replaces --fr
  std::string format = "table";
};

/// "lognormal:MU:SIGMA" (of ln Fr), "truncated_normal:MU:SIGMA" (on Fr >= 0) or "exponential:MEAN".
ImpactSpeeds parse_speeds(const std::string& text) {
  std::vector<std::string> fields;
  for (std::size_t start = 0;;) {
    const auto colon = text.find(':', start);
    fields.push_back(text.substr(start, colon - start));
    if (colon == std::string::npos) break;
    start = colon + 1;
  }
  const std::string family = fields.front();
  std::vector<double> p;
  for (std::size_t i = 1; i < fields.size(); ++i) {
    const std::vector<double> value = parse_sweep(fields[i], "--fr-distribution");
    if (value.size() != 1) throw Error("--fr-distribution " + text + ": '" + fields[i] + "' is not one number");
    p.push_back(value.front());
  }
  auto need = [&](std::size_t n) {
    if (p.size() != n) {
      throw Error("--fr-distribution " + text + ": " + family + " takes " + std::to_string(n) + " parameter" +
                  (n > 1 ? "s" : "") + " after the family, separated by ':'");
    }
  };
  if (family == "lognormal") {
    need(2);
    return LogNormal{p[0], p[1]};
  }
  if (family == "truncated_normal") {
    need(2);
    return TruncatedNormal{p[0], p[1], 0.0, std::numeric_limits<double>::infinity()};
  }
  if (family == "exponential") {
    need(1);
    return Exponential{p[0]};
  }
  throw Error("--fr-distribution " + text + ": unknown family '" + family +
              "' (expected lognormal:MU:SIGMA, truncated_normal:MU:SIGMA or exponential:MEAN)");
}

void add_moments_row(TableWriter& table, Cell fr, double theta_deg, double co, double omega, const EventMoments& m) {
  auto deg = [](const Moment& a) { return Moment{degrees(a.mean), degrees(degrees(a.variance))}; };
  const Moment ra = deg(m.rebound_angle), ea = deg(m.ejection_angle);
  table.add_row({fr, theta_deg, co, omega, m.rebound_probability, m.e.mean, m.e.variance, ra.mean, ra.variance,
                 m.rebound_vx.mean, m.rebound_vz.mean, m.ejecta_count.mean, m.ejecta_count.variance, m.ejection_speed.mean,
                 m.ejection_speed.variance, ea.mean, ea.variance, m.ejection_vx.mean, m.ejection_vz.mean,
                 m.ejection_vz.variance, m.ejecta_vz_flux, m.energy_ratio, m.momentum_in.x, m.momentum_in.z,
                 m.momentum_out.x, m.momentum_out.z});
}

void run_moments(const MomentsOptions& o) {
  const Format format = parse_format(o.format);
  const Model model = load_model(o.impact);
  if (!o.fr_distribution.empty() && (!o.impact.fr.empty() || !o.impact.speed.empty())) {
    throw Error("give either --fr-distribution or --fr/--speed, not both");
  }
  const std::vector<double> frs = o.fr_distribution.empty() ? froude_numbers(o.impact) : std::vector<double>{};
  const std::vector<double> thetas = angles_in_degrees(o.impact);
  const std::vector<double> cos = cohesion_numbers(o.impact);
  const std::vector<double> omegas = liquid_contents(o.impact);
  TableWriter table({"Fr", "theta_deg", "Co", "Omega", "P_rebound", "e_mean", "e_var", "rebound_angle_deg_mean",
                     "rebound_angle_deg_var", "rebound_vx_mean", "rebound_vz_mean", "N_mean", "N_var", "speed_mean",
                     "speed_var", "ejection_angle_deg_mean", "ejection_angle_deg_var", "ejection_vx_mean",
                     "ejection_vz_mean", "ejection_vz_var", "ejecta_vz_flux", "energy_ratio", "momentum_in_x",
                     "momentum_in_z", "momentum_out_x", "momentum_out_z"});
  for (double co : cos) {
    for (double omega : omegas) {
      const Bed bed = model.bed(co, omega);
      for (double theta_deg : thetas) {
        if (!o.fr_distribution.empty()) {
          const ImpactSpeeds speeds = parse_speeds(o.fr_distribution);
          add_moments_row(table, o.fr_distribution, theta_deg, co, omega, bed.moments(speeds, radians(theta_deg)));
        }
        for (double fr : frs) add_moments_row(table, fr, theta_deg, co, omega, bed.moments(fr, radians(theta_deg)));
      }
    }
  }
  table.write(std::cout, format);
}

}  // namespace

void add_moments_command(CLI::App& app) {
  auto options = std::make_shared<MomentsOptions>();
  CLI::App* moments = app.add_subcommand("moments", "Means and variances of the splash event of an impact");
  moments->footer(
      "Rebound moments are per rebound, ejection moments per ejected grain; velocities in sqrt(g d), angles in\n"
      "degrees (variances in deg^2), momenta in m sqrt(g d) per impact (in: the impactor's; out: rebound and\n"
      "ejecta; the rest went into the bed). With --fr-distribution the moments are averaged over impacts\n"
      "whose Froude numbers follow lognormal:MU:SIGMA (of ln Fr), truncated_normal:MU:SIGMA (Fr >= 0) or\n"
      "exponential:MEAN. Example: splash moments --fr-distribution lognormal:3.4:0.3 --theta 12 --format csv");
  add_impact_options(*moments, options->impact);
  moments->add_option("--fr-distribution", options->fr_distribution,
                      "Average over impact Froude numbers of this distribution (instead of --fr)");
  moments->add_option("--format", options->format, "Output: table, csv or json")->capture_default_str();
  moments->callback([options] { run_moments(*options); });
}

}  // namespace splash::cli
