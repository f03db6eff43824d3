#include "commands.hpp"
#include "impact_options.hpp"
#include "table_writer.hpp"

#include <splash/splash.hpp>

#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>

namespace splash::cli {
namespace {

struct EvalOptions {
  ImpactOptions impact;
  std::string format = "table";
  bool uncertainty = false;
};

void run_eval(const EvalOptions& o) {
  const Format format = parse_format(o.format);
  const Model model = load_model(o.impact);
  const std::vector<double> frs = froude_numbers(o.impact);
  const std::vector<double> thetas = angles_in_degrees(o.impact);
  const std::vector<double> cos = cohesion_numbers(o.impact);
  const std::vector<double> omegas = liquid_contents(o.impact);
  check_table_rows(static_cast<double>(frs.size()) * static_cast<double>(thetas.size()) *
                   static_cast<double>(cos.size()) * static_cast<double>(omegas.size()));

  if (o.uncertainty && !model.has_uncertainty_bands()) {
    throw Error("--uncertainty: model '" + model.name() + "' states no uncertainty bands (its file has no "
                "[uncertainty.band]; dem2d-moist has them)");
  }
  std::vector<std::string> columns{"Fr", "theta_deg", "Co", "Omega", "e", "e_z", "N_ej", "Fr_c", "N0", "Fr_star", "regime"};
  if (o.uncertainty) {
    columns.insert(columns.end(), {"N_ej_mean_sd", "N_ej_bed_sd", "e_mean_sd", "e_bed_sd", "e_z_mean_sd", "e_z_bed_sd"});
  }
  TableWriter table(columns, model.name());
  for (double theta_deg : thetas) {
    const double theta = radians(theta_deg);
    for (double co : cos) {
      for (double omega : omegas) {
        const Bed bed = model.bed(co, omega);
        for (double fr : frs) {
          const EjectaMean ej = bed.ejecta(fr, theta);
          const ReboundMean r = bed.rebound(fr, theta);
          std::vector<Cell> row{fr, theta_deg, co, omega, r.e, r.e_z, ej.n_ej, ej.fr_c, ej.n0, ej.fr_star,
                                std::string(ej.regime == Regime::cohesive ? "cohesive" : "cohesionless")};
          if (o.uncertainty) {
            const UncertaintyBands b = model.uncertainty_bands(fr, theta, co, omega);
            row.insert(row.end(), {b.n_ej_mean_sd, b.n_ej_bed_sd, b.e_mean_sd, b.e_bed_sd, b.e_z_mean_sd, b.e_z_bed_sd});
          }
          table.add_row(std::move(row));
        }
      }
    }
  }
  table.write(std::cout, format);
}

}  // namespace

void add_eval_command(CLI::App& app) {
  auto options = std::make_shared<EvalOptions>();
  CLI::App* eval = app.add_subcommand("eval", "Evaluate the rebound and ejecta laws at a point or over sweeps");
  eval->footer(
      "Each of --fr, --theta, --co, --omega, --speed, --surface-tension takes a value, a list (10,20,40)\n"
      "or an inclusive sweep START:STOP:STEP (10:120:10); every combination is evaluated (at most\n"
      "1,000,000 rows a run).\n"
      "Example: splash eval --fr 10:120:10 --theta 10 --co 10 --omega 0.05");
  add_impact_options(*eval, options->impact);
  eval->add_option("--format", options->format, "Output: table, csv or json")->capture_default_str();
  eval->add_flag("--uncertainty", options->uncertainty,
                 "Also the two bands as standard deviations (docs/theory.md, \"Two bands\"): *_mean_sd, how well the "
                 "mean over bed realisations is known (for a large bed, or to compare models); *_bed_sd, where one "
                 "realisation's mean may lie (one DEM packing, one wind-tunnel bed)");
  eval->callback([options] { run_eval(*options); });
}

}  // namespace splash::cli
