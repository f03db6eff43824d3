#include "fit_command.hpp"

#include "fit/cohesive_fit.hpp"
#include "fit/dry_fit.hpp"
#include "fit/event_fit.hpp"
#include "fit/least_squares.hpp"
#include "fit/fitted_model.hpp"
#include "results/run_manifest.hpp"
#include "results/tables.hpp"

#include <splash/laws.hpp>
#include <splash/model.hpp>
#include <splash/units.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <tuple>

namespace {

std::string today() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char buf[16];
  std::strftime(buf, sizeof buf, "%Y-%m-%d", std::gmtime(&now));
  return buf;
}

std::string json_estimate(const fit::Estimate& e) {
  char buf[200];
  std::snprintf(buf, sizeof buf, "{\"value\": %.17g, \"se_fit\": %.17g, \"se_bootstrap\": %.17g, \"se_packings\": %.17g}",
                e.value, e.se_fit, e.se_bootstrap, e.se_packings);
  return buf;
}

std::string json_number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

std::string json_power_law(const std::optional<fit::BrokenPowerLaw>& law) {
  if (!law) return "null";
  return "{\"plateau\": " + json_estimate(law->plateau) + ", \"x_c\": " + json_estimate(law->x_c) +
         ", \"exponent\": " + json_estimate(law->exponent) + ", \"chi2\": " + json_number(law->chi2) +
         ", \"dof\": " + std::to_string(law->dof) + "}";
}

/// Has a report script (calibration/report/SCRIPT) draw the figures and DIR/report.md from the results
/// and DIR/fit.json.
void run_report_script(const char* script, const std::vector<std::string>& results, const std::string& dir,
                       const std::vector<std::string>& checks = {}) {
  // Debian's interpreter, which has python3-matplotlib (another python3 may come first on PATH), with
  // the library's Python package, so that the scripts evaluate laws by the library itself.
  std::string command = std::string("PYTHONPATH='") + SPLASH_PYTHON_DIR + "' SPLASH_LIBRARY='" + SPLASH_SHARED_LIBRARY +
                        "' /usr/bin/python3 '" + SPLASH_REPORT_DIR + "/" + script + "' --fit '" + dir + "/fit.json' --out '" +
                        dir + "'";
  for (const auto& r : results) command += " --results '" + r + "'";
  for (const auto& c : checks) command += " --check '" + c + "'";
  if (std::system(command.c_str()) != 0) {
    throw results::ResultsError("the report script failed (needs python3-matplotlib: scripts/setup): " + command);
  }
  std::printf("report: %s (%s)\n", dir.c_str(), script);
}

/// A campaign's records by the packing seed of their beds.
using RecordsByPacking = std::map<std::uint64_t, std::vector<results::ImpactRecord>>;

void add_records_by_packing(const std::vector<results::ImpactRecord>& records, RecordsByPacking& out) {
  for (const auto& r : records) out[r.packing].push_back(r);
}

/// One fit per packing of an ensemble (no bootstrap): how much of the calibration is one bed's.
/// Packings without enough impacts for a fit are reported and left out.
template <class Fit>
struct PackingFits {
  std::vector<std::uint64_t> seeds;
  std::vector<Fit> fits;
};

template <class Fit, class FitOne>
PackingFits<Fit> fit_each_packing(const RecordsByPacking& by_packing, FitOne fit_one) {
  PackingFits<Fit> out;
  if (by_packing.size() < 2) return out;
  for (const auto& [seed, mine] : by_packing) {
    try {
      out.fits.push_back(fit_one(mine));
      out.seeds.push_back(seed);
    } catch (const fit::FitError& e) {  // e.g. a packing whose impacts have not run yet
      std::printf("packing seed %llu: no fit of its own (%zu impacts): %s\n", static_cast<unsigned long long>(seed),
                  mine.size(), e.what());
    }
  }
  return out;
}

void write_dry_json(const std::string& path, const std::string& name, const std::string& model, const fit::DryFit& f,
                    const PackingFits<fit::DryFit>& packings) {
  std::ofstream j(path);
  j << "{\"campaign\": \"" << name << "\", \"model\": \"" << model << "\", \"impacts\": " << f.impacts
    << ", \"rebounds\": " << f.rebounds << ", \"bootstrap_samples\": " << f.bootstrap_samples << ",\n"
    << " \"A\": " << json_estimate(f.A) << ",\n \"B\": " << json_estimate(f.B) << ",\n \"A_z\": " << json_estimate(f.A_z)
    << ",\n \"B_z\": " << json_estimate(f.B_z) << ",\n \"Fr_c\": " << json_estimate(f.fr_c)
    << ",\n \"alpha\": " << json_estimate(f.alpha) << ",\n \"slopes\": [";
  for (std::size_t i = 0; i < f.slopes.size(); ++i) {
    j << (i ? ", " : "") << "{\"theta_deg\": " << f.slopes[i].theta_deg << ", \"n0\": " << json_estimate(f.slopes[i].n0) << "}";
  }
  j << "],\n \"packings\": [";
  for (std::size_t i = 0; i < packings.fits.size(); ++i) {
    const fit::DryFit& p = packings.fits[i];
    j << (i ? ",\n  " : "\n  ") << "{\"seed\": " << packings.seeds[i] << ", \"impacts\": " << p.impacts
      << ", \"A\": " << json_estimate(p.A) << ", \"B\": " << json_estimate(p.B) << ", \"A_z\": " << json_estimate(p.A_z)
      << ", \"B_z\": " << json_estimate(p.B_z) << ", \"Fr_c\": " << json_estimate(p.fr_c)
      << ", \"alpha\": " << json_estimate(p.alpha) << "}";
  }
  j << "]}\n";
}

/// The combined law's estimates and the series' power laws of a wet fit, as JSON members.
std::string json_cohesive_laws(const fit::CohesiveFit& f) {
  std::string j = "\"A\": " + json_estimate(f.A) + ", \"B\": " + json_estimate(f.B) + ", \"A_z\": " + json_estimate(f.A_z) +
                  ", \"B_z\": " + json_estimate(f.B_z) + ",\n \"Fr_c0\": " + json_estimate(f.fr_c0) +
                  ", \"alpha\": " + json_estimate(f.alpha) + ",\n \"Co_c0\": " + json_estimate(f.co_c0) + ", \"Co_c0_N0\": " + json_estimate(f.co_c0_n0) +
                  ", \"beta_Frc\": " + json_estimate(f.beta_frc) + ", \"beta_N0\": " + json_estimate(f.beta_n0) +
                  ",\n \"delta_Frc\": " + json_estimate(f.delta_frc) + ", \"delta_N0\": " + json_estimate(f.delta_n0) +
                  ",\n \"series\": [";
  for (std::size_t i = 0; i < f.series.size(); ++i) {
    const auto& s = f.series[i];
    j += std::string(i ? ",\n  " : "\n  ") + "{\"variable\": \"" + s.variable + "\", \"fixed\": " + json_number(s.fixed) +
         ", \"Fr_c\": " + json_power_law(s.fr_c) + ", \"N0\": " + json_power_law(s.n0) + ", \"problem\": \"" + s.problem +
         "\"}";
  }
  return j + "]";
}

/// The per-bed lines (Eq. 10 at the reference angle) of a wet fit as a JSON member, each beside Eqs.
/// 31-32's energetic estimate of its threshold from the fit's dry one.
std::string json_lines(const fit::CohesiveFit& f) {
  splash::EnergeticEstimate energetic;
  energetic.fr_c0 = f.fr_c0.value;
  std::string j = "\"lines\": [";
  for (std::size_t i = 0; i < f.lines.size(); ++i) {
    const auto& l = f.lines[i];
    j += std::string(i ? ",\n  " : "\n  ") + "{\"Co\": " + json_number(l.co) + ", \"Omega\": " + json_number(l.omega) +
         ", \"impacts\": " + std::to_string(l.impacts) +
         ", \"Fr_c_energetic\": " + json_number(splash::energetic_critical_froude(energetic, l.co, l.omega)) +
         ", \"resolved\": " + (l.resolved ? "true" : "false") + ", \"Fr_c\": " + json_estimate(l.fr_c) +
         ", \"N0\": " + json_estimate(l.n0) + "}";
  }
  return j + "]";
}

void write_cohesive_json(const std::string& path, const std::string& model, const fit::CohesiveFit& f,
                         const PackingFits<fit::CohesiveFit>& packings) {
  std::ofstream j(path);
  j << "{\"model\": \"" << model << "\", \"impacts\": " << f.impacts << ", \"rebounds\": " << f.rebounds
    << ", \"bootstrap_samples\": " << f.bootstrap_samples << ", \"theta_ref\": " << f.theta_ref << ",\n "
    << json_cohesive_laws(f) << ",\n \"Omega0\": " << f.omega0 << ", \"co_fitted\": " << (f.co_fitted ? "true" : "false")
    << ", \"omega_fitted\": " << (f.omega_fitted ? "true" : "false") << ",\n \"at_bound\": {";
  for (std::size_t i = 0; i < f.at_bound.size(); ++i) {
    j << (i ? ", " : "") << "\"" << f.at_bound[i].first << "\": " << f.at_bound[i].second;
  }
  j << "},\n \"breaks_held\": {";
  for (std::size_t i = 0; i < f.breaks_held.size(); ++i) {
    j << (i ? ", " : "") << "\"" << f.breaks_held[i].first << "\": " << json_number(f.breaks_held[i].second);
  }
  j << "}, \"co_floor\": " << json_number(f.co_floor) << ",\n " << json_lines(f) << ",\n \"packings\": [";
  for (std::size_t i = 0; i < packings.fits.size(); ++i) {
    j << (i ? ",\n " : "\n ") << "{\"seed\": " << packings.seeds[i] << ", \"impacts\": " << packings.fits[i].impacts
      << ",\n " << json_cohesive_laws(packings.fits[i]) << ",\n " << json_lines(packings.fits[i]) << "}";
  }
  j << "]}\n";
}

/// Writes the model to `output` atomically, after checking that it loads.
void write_model(const splash::detail::ModelContents& model, const std::string& output) {
  const std::string text = splash::detail::write_model_toml(model);
  splash::Model::from_toml(text, output);
  {
    std::ofstream out(output + ".tmp", std::ios::binary);
    out << text;
    if (!out.flush()) throw results::ResultsError("cannot write " + output);
  }
  std::filesystem::rename(output + ".tmp", output);
}

void print_row(const char* name, const fit::Estimate& e, double paper) {
  char beds[16] = "         -";  // one packing: no between-packing error
  if (e.se_packings > 0.0) std::snprintf(beds, sizeof beds, "%10.4f", e.se_packings);
  std::printf("%-10s %10.4f %10.4f %10.4f %s %8.3g\n", name, e.value, e.se_fit, e.se_bootstrap, beds, paper);
}

/// The laws every model has, beside the paper's values.
void print_common_rows(const fit::Estimate& A, const fit::Estimate& B, const fit::Estimate& A_z, const fit::Estimate& B_z,
                       const char* threshold_name, const fit::Estimate& fr_c, const fit::Estimate& alpha) {
  std::printf("%-10s %10s %10s %10s %10s %8s\n", "param", "value", "se(fit)", "se(boot)", "se(beds)", "paper");
  print_row("A", A, 0.87);
  print_row("B", B, 0.72);
  print_row("A_z", A_z, 0.30);
  print_row("B_z", B_z, 0.15);
  print_row(threshold_name, fr_c, 12.0);
  print_row("alpha", alpha, 0.61);
}

/// Draws, from the fitted model, ten events at every (bed, angle, Fr) point per DEM impact there, and
/// writes them as results files into `folder`: the report sets their histograms against the DEM's.
void write_model_sample(const std::string& folder, const std::string& model_file,
                        const std::vector<results::ImpactRecord>& dem) {
  const splash::Model model = splash::Model::from_file(model_file).with_range_policy(splash::RangePolicy::extrapolate);
  std::map<std::tuple<double, double, double, double>, int> points;
  for (const auto& r : dem) ++points[{r.co, r.omega, r.theta_deg, r.fr}];
  splash::Generator g(1);
  std::vector<results::ImpactRecord> sample;
  for (const auto& [point, count] : points) {
    const auto& [co, omega, theta_deg, fr] = point;
    const splash::Bed bed = model.bed(co, omega);
    for (int i = 0; i < 10 * count; ++i) {
      results::ImpactRecord r = fit::record_of_event(bed.sample(fr, splash::radians(theta_deg), g), fr,
                                                      theta_deg, co, omega);
      r.id = static_cast<std::int64_t>(sample.size());
      sample.push_back(std::move(r));
    }
  }
  std::filesystem::create_directories(folder);
  results::write_results(folder, std::move(sample));
}

/// The rise the campaigns counted ejecta by ([measurement] rise), which the distributions' rise cut
/// takes over so that they draw what the DEM counts; campaigns that count differently cannot be pooled.
double common_rise(const std::vector<fit::FittedRun>& runs) {
  const double rise = runs.front().run.rise;
  for (const auto& r : runs) {
    if (r.run.rise != rise) {
      throw results::ResultsError("campaigns " + runs.front().run.campaign + " and " + r.run.campaign +
                                    " count ejecta at different rises ([measurement] rise): their distributions cannot be pooled");
    }
  }
  return rise;
}

/// The distributions of the splash event, or nothing (with the reason printed) for too few records.
std::optional<fit::EventFit> fit_distributions(const std::vector<results::ImpactRecord>& records, const fit::Estimate& A,
                                               const fit::Estimate& B, const fit::Estimate& A_z, const fit::Estimate& B_z,
                                               double rise) {
  try {
    fit::EventFit f = fit::fit_events(records, splash::ReboundLaw{A.value, B.value, A_z.value, B_z.value}, rise);
    const splash::EventLaws& l = f.laws;
    std::printf("distributions (%zu ejecta):\n", f.ejecta);
    std::printf("  rebound logit [%.3f, %.3f, %.3f], e_cv %.3f +- %.3f, rebound angle [%.1f, %.1f, %.1f] sd %.1f deg, "
                "correlation with e %.3f +- %.3f\n",
                l.rebound_logit.c0, l.rebound_logit.c_ln_fr, l.rebound_logit.c_sin, l.e_cv, f.e_cv_se,
                l.rebound_angle_deg.c0, l.rebound_angle_deg.c_ln_fr, l.rebound_angle_deg.c_sin, l.rebound_angle_sd_deg,
                l.e_angle_correlation, f.e_angle_correlation_se);
    std::printf("  counts %s (AIC Poisson %.1f, negative binomial %.1f, Poisson at the point mean %.1f)\n",
                l.count == splash::CountFamily::poisson ? "Poisson" : "negative binomial", f.aic_poisson,
                f.aic_negative_binomial, f.aic_poisson_point_mean);
    std::printf("  ln speed [%.3f, %.3f, %.3f] sd %.3f, ejection angle [%.1f, %.1f, %.1f] sd %.1f deg, rho %.3f +- %.3f\n",
                l.ln_speed.c0, l.ln_speed.c_ln_fr, l.ln_speed.c_sin, l.ln_speed_sd, l.ejection_angle_deg.c0,
                l.ejection_angle_deg.c_ln_fr, l.ejection_angle_deg.c_sin, l.ejection_angle_sd_deg, l.speed_angle_correlation,
                f.correlation_se);
    for (const auto& [what, wins] : {std::pair{"ejection speeds", &f.speed_family_best}, std::pair{"counts", &f.count_family_best}}) {
      std::printf("  best family by AIC at each point, %s:", what);
      for (const auto& [name, n] : *wins) std::printf(" %s %d", name.c_str(), n);
      std::printf("\n");
    }
    std::printf("  rise cut %.3g d: %zu of %zu ejecta recorded too slow to rise (cut %s)\n", rise, f.ejecta_outside_rise,
                f.ejecta, l.ejecta_rise > 0.0 ? "applied" : "not applied: over 10 %");
    for (const auto& g : f.goodness) {
      std::printf("  KS %-15s %.4f over %zu (5 %% critical %.4f)\n", g.quantity.c_str(), g.ks_distance, g.n, g.ks_critical);
    }
    return f;
  } catch (const fit::FitError& e) {
    std::printf("distributions not fitted: %s\n", e.what());
    return std::nullopt;
  }
}

int fit_dry_folder(const fit::FittedRun& run, const std::vector<results::ImpactRecord>& records,
                   const RecordsByPacking& by_packing, const std::string& output, int bootstrap,
                   const std::string& report_dir) {
  const std::vector<results::BedRecord>& beds = run.run.beds;
  for (const auto& bed : beds) {
    if (bed.k_n != beds.front().k_n || bed.dt != beds.front().dt) {
      throw results::ResultsError(run.folder + ": its beds differ in stiffness; a dry fit pools beds of one stiffness only");
    }
  }
  fit::DryFit f = fit::fit_dry(records, bootstrap, run.run.seed);
  const auto packings = fit_each_packing<fit::DryFit>(by_packing, [](const auto& r) { return fit::fit_dry(r, 0); });
  fit::add_packing_spread(f, packings.fits, {&fit::DryFit::A, &fit::DryFit::B, &fit::DryFit::A_z, &fit::DryFit::B_z,
                                             &fit::DryFit::fr_c, &fit::DryFit::alpha});
  const std::string name = std::filesystem::path(output).stem().string();
  const std::optional<fit::EventFit> events = fit_distributions(records, f.A, f.B, f.A_z, f.B_z, run.run.rise);
  write_model(fit::dry_model(name, f, events ? &*events : nullptr, run, today()), output);
  std::printf("%zu impacts, %zu rebounds, %d bootstrap refits; wrote %s\n", f.impacts, f.rebounds, f.bootstrap_samples,
              output.c_str());
  print_common_rows(f.A, f.B, f.A_z, f.B_z, "Fr_c", f.fr_c, f.alpha);
  for (const auto& s : f.slopes) {
    std::printf("N0(%4.0f)   %10.4f %10.4f %10.4f\n", s.theta_deg, s.n0.value, s.n0.se_fit, s.n0.se_bootstrap);
  }
  if (!packings.fits.empty()) std::printf("each packing alone:\n%6s %8s %8s %8s %8s %8s %8s\n", "seed", "A", "B", "A_z", "B_z", "Fr_c", "alpha");
  for (std::size_t i = 0; i < packings.fits.size(); ++i) {
    const fit::DryFit& p = packings.fits[i];
    std::printf("%6llu %8.4f %8.4f %8.4f %8.4f %8.3f %8.4f\n", static_cast<unsigned long long>(packings.seeds[i]), p.A.value,
                p.B.value, p.A_z.value, p.B_z.value, p.fr_c.value, p.alpha.value);
  }
  if (!report_dir.empty()) {
    std::filesystem::create_directories(report_dir);
    write_dry_json(report_dir + "/fit.json", run.run.campaign, output, f, packings);
    run_report_script("sec3_report.py", {run.folder}, report_dir);
    if (events) {
      write_model_sample(report_dir + "/model-sample", output, records);
      run_report_script("events_report.py", {run.folder}, report_dir);
    }
  }
  return 0;
}

/// The packings' spread in the ensemble's series laws (Eqs. 13-14, 20-21), for each series that three
/// packings or more have fits of.
void add_series_spread(fit::CohesiveFit& f, const PackingFits<fit::CohesiveFit>& packings) {
  for (auto& s : f.series) {
    if (!s.fr_c || !s.n0) continue;
    std::vector<fit::BrokenPowerLaw> fr_c, n0;
    for (const auto& p : packings.fits) {
      for (const auto& q : p.series) {
        if (q.variable != s.variable || q.fixed != s.fixed || !q.fr_c || !q.n0) continue;
        fr_c.push_back(*q.fr_c);
        n0.push_back(*q.n0);
      }
    }
    for (auto [law, laws] : {std::pair{&*s.fr_c, &fr_c}, std::pair{&*s.n0, &n0}}) {
      fit::add_packing_spread(*law, *laws, {&fit::BrokenPowerLaw::plateau, &fit::BrokenPowerLaw::x_c,
                                            &fit::BrokenPowerLaw::exponent});
    }
  }
}

/// Each packing's combined law and series exponents, one row a packing.
void print_packing_laws(const PackingFits<fit::CohesiveFit>& packings) {
  if (packings.fits.empty()) return;
  std::printf("each packing alone:\n%6s %7s %7s %7s %7s %7s %7s %7s %7s %8s %8s %8s %8s | series: %s\n", "seed", "A",
              "B", "A_z", "B_z", "Fr_c0", "alpha", "Co_c0", "Co_c0N0", "beta_Frc", "beta_N0", "dlt_Frc", "dlt_N0",
              "variable, Fr_c exponent, N0 break and exponent");
  for (std::size_t i = 0; i < packings.fits.size(); ++i) {
    const fit::CohesiveFit& p = packings.fits[i];
    std::printf("%6llu %7.4f %7.4f %7.4f %7.4f %7.2f %7.4f %7.3f %7.3f %8.4f %8.4f %8.4f %8.4f |",
                static_cast<unsigned long long>(packings.seeds[i]), p.A.value, p.B.value, p.A_z.value, p.B_z.value,
                p.fr_c0.value, p.alpha.value, p.co_c0.value, p.co_c0_n0.value, p.beta_frc.value, p.beta_n0.value, p.delta_frc.value,
                p.delta_n0.value);
    for (const auto& s : p.series) {
      if (s.fr_c && s.n0) {
        std::printf(" %s %.3f, %.3g %.3f;", s.variable.c_str(), s.fr_c->exponent.value, s.n0->x_c.value, s.n0->exponent.value);
      }
    }
    std::printf("\n");
  }
}

int fit_wet_folders(const std::vector<std::string>& results, const std::vector<fit::FittedRun>& runs,
                    const std::vector<results::ImpactRecord>& records, const RecordsByPacking& by_packing,
                    const std::string& output, int bootstrap, const std::string& report_dir,
                    const std::vector<std::string>& checks) {
  fit::CohesiveFit f = fit::fit_cohesive(records, bootstrap, runs.front().run.seed);
  const auto packings = fit_each_packing<fit::CohesiveFit>(by_packing, [](const auto& r) { return fit::fit_cohesive(r, 0); });
  fit::add_packing_spread(f, packings.fits,
                          {&fit::CohesiveFit::A, &fit::CohesiveFit::B, &fit::CohesiveFit::A_z, &fit::CohesiveFit::B_z,
                           &fit::CohesiveFit::fr_c0, &fit::CohesiveFit::alpha, &fit::CohesiveFit::co_c0,
                           &fit::CohesiveFit::beta_frc, &fit::CohesiveFit::beta_n0, &fit::CohesiveFit::delta_frc,
                           &fit::CohesiveFit::delta_n0});
  // N0's own break has a spread only where every fit has one (0 means the law's single break).
  if (f.co_c0_n0.value > 0.0 && std::all_of(packings.fits.begin(), packings.fits.end(),
                                            [](const auto& p) { return p.co_c0_n0.value > 0.0; })) {
    fit::add_packing_spread(f, packings.fits, {&fit::CohesiveFit::co_c0_n0});
  }
  add_series_spread(f, packings);
  std::printf("%zu impacts on %zu beds, %zu rebounds, %d bootstrap refits\n", f.impacts, f.lines.size(), f.rebounds,
              f.bootstrap_samples);
  std::printf("per bed at %g deg:\n%10s %10s %18s %18s\n", f.theta_ref, "Co", "Omega", "Fr_c", "N0");
  for (const auto& l : f.lines) {
    if (l.resolved) {
      std::printf("%10g %10g %9.2f +- %5.2f %9.3f +- %5.3f\n", l.co, l.omega, l.fr_c.value, l.fr_c.uncertainty(), l.n0.value,
                  l.n0.uncertainty());
    } else {
      std::printf("%10g %10g   no ejecta at any Fr\n", l.co, l.omega);
    }
  }
  for (const auto& s : f.series) {
    std::printf("series in %s at %s = %g: ", s.variable.c_str(), s.variable == "Co" ? "Omega" : "Co", s.fixed);
    if (!s.fr_c || !s.n0) {
      std::printf("%s\n", s.problem.c_str());
      continue;
    }
    std::printf("break %.3g +- %.2g, Fr_c exponent %.3f +- %.3f; N0 break %.3g +- %.2g, exponent %.3f +- %.3f\n",
                s.fr_c->x_c.value, s.fr_c->x_c.uncertainty(), s.fr_c->exponent.value, s.fr_c->exponent.uncertainty(),
                s.n0->x_c.value, s.n0->x_c.uncertainty(), s.n0->exponent.value, s.n0->exponent.uncertainty());
  }
  std::printf("combined law (Eqs. 22-24):\n");
  print_common_rows(f.A, f.B, f.A_z, f.B_z, "Fr_c0", f.fr_c0, f.alpha);
  print_row("Co_c0", f.co_c0, 5.0);
  if (f.co_c0_n0.value > 0.0) print_row("Co_c0_N0", f.co_c0_n0, 5.0);
  print_row("beta_Frc", f.beta_frc, 0.4);
  print_row("beta_N0", f.beta_n0, 0.45);
  print_row("delta_Frc", f.delta_frc, 0.125);
  print_row("delta_N0", f.delta_n0, 0.11);
  for (const auto& [held, preferred] : f.at_bound) {
    std::printf("%s held at its bound 0 (the free fit preferred %.4g)\n", held.c_str(), preferred);
  }
  for (const auto& [held, preferred] : f.breaks_held) {
    std::printf("%s held at the smallest Co of the wet beds, %g (the free fit put it at %.4g)\n", held.c_str(), f.co_floor,
                preferred);
  }
  print_packing_laws(packings);
  const std::string name = std::filesystem::path(output).stem().string();
  const std::optional<fit::EventFit> events = fit_distributions(records, f.A, f.B, f.A_z, f.B_z, common_rise(runs));
  write_model(fit::moist_model(name, f, events ? &*events : nullptr, runs, today()), output);
  std::printf("wrote %s\n", output.c_str());
  if (!report_dir.empty()) {
    std::filesystem::create_directories(report_dir);
    write_cohesive_json(report_dir + "/fit.json", output, f, packings);
    run_report_script("sec4_report.py", results, report_dir, checks);
    if (events) {
      write_model_sample(report_dir + "/model-sample", output, records);
      run_report_script("events_report.py", results, report_dir);
    }
  }
  return 0;
}

}  // namespace

int fit_command(const std::vector<std::string>& results, const std::string& output, int bootstrap,
                const std::string& report_dir, const std::vector<std::string>& checks) {
  std::vector<fit::FittedRun> runs;
  std::vector<results::ImpactRecord> records;
  RecordsByPacking by_packing;
  for (const auto& folder : results) {
    const results::RunManifest run = results::read_manifest(folder);
    auto r = results::read_results(folder);
    if (r.empty()) throw results::ResultsError(folder + " holds no impacts");
    add_records_by_packing(r, by_packing);
    runs.push_back(fit::fitted_run(folder, run, r));
    records.insert(records.end(), std::make_move_iterator(r.begin()), std::make_move_iterator(r.end()));
  }
  const bool wet = std::any_of(runs.begin(), runs.end(), [](const auto& r) {
    return std::any_of(r.run.beds.begin(), r.run.beds.end(), [](const auto& b) { return b.has_bridges(); });
  });
  if (wet) return fit_wet_folders(results, runs, records, by_packing, output, bootstrap, report_dir, checks);
  if (!checks.empty()) throw results::ResultsError("--check compares wet beds with a fitted cohesion law: the fit is dry");
  if (results.size() != 1) {
    throw results::ResultsError("a dry fit takes one results folder (several are fitted together only for wet beds)");
  }
  return fit_dry_folder(runs.front(), records, by_packing, output, bootstrap, report_dir);
}
