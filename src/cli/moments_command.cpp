// `splash moments`: means and variances of the splash event of each impact (Bed::moments), or averaged
// over a distribution of impact Froude numbers.
#include "commands.hpp"
#include "impact_options.hpp"
#include "speed_distribution.hpp"
#include "table_writer.hpp"
#include "validate.hpp"  // format_number: the shortest text that reads back to the same double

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
  const std::vector<LabelledSpeeds> distributions =
      o.fr_distribution.empty() ? std::vector<LabelledSpeeds>{} : parse_speeds(o.fr_distribution);
  const std::vector<double> thetas = angles_in_degrees(o.impact);
  const std::vector<double> cos = cohesion_numbers(o.impact);
  const std::vector<double> omegas = liquid_contents(o.impact);
  check_table_rows(static_cast<double>(frs.size() + distributions.size()) * static_cast<double>(thetas.size()) *
                   static_cast<double>(cos.size()) * static_cast<double>(omegas.size()));
  TableWriter table({"Fr", "theta_deg", "Co", "Omega", "P_rebound", "e_mean", "e_var", "rebound_angle_deg_mean",
                     "rebound_angle_deg_var", "rebound_vx_mean", "rebound_vz_mean", "N_mean", "N_var", "speed_mean",
                     "speed_var", "ejection_angle_deg_mean", "ejection_angle_deg_var", "ejection_vx_mean",
                     "ejection_vz_mean", "ejection_vz_var", "ejecta_vz_flux", "energy_ratio", "momentum_in_x",
                     "momentum_in_z", "momentum_out_x", "momentum_out_z"},
                    model.name());
  for (double co : cos) {
    for (double omega : omegas) {
      const Bed bed = model.bed(co, omega);
      for (double theta_deg : thetas) {
        for (const LabelledSpeeds& d : distributions) {
          add_moments_row(table, d.label, theta_deg, co, omega, bed.moments(d.speeds, radians(theta_deg)));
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
      "exponential:MEAN, each parameter a number or a comma list (a row for every combination).\n"
      "Example: splash moments --fr-distribution lognormal:3.0,3.4,3.8:0.3 --theta 12 --format csv");
  add_impact_options(*moments, options->impact);
  moments->add_option("--fr-distribution", options->fr_distribution,
                      "Average over impact Froude numbers of this distribution (instead of --fr)");
  moments->add_option("--format", options->format, "Output: table, csv or json")->capture_default_str();
  moments->callback([options] { run_moments(*options); });
}

}  // namespace splash::cli
