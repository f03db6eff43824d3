#include "fitted_model.hpp"

#include "cross_validation.hpp"  // record_skill
#include "least_squares.hpp"     // FitError

#include <splash/units.hpp>
#include <splash/version.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <set>

namespace fit {
namespace {

using splash::detail::ModelContents;
using splash::detail::ProvenanceEntry;

/// Six significant digits: far finer than any fitted value's standard error, and short to read. A
/// covariance keeps ten: six could round a correlation near 1 beyond it, which the model file refuses.
double rounded(double x, int digits = 6) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*g", digits, x);
  return std::strtod(buf, nullptr);
}

splash::LinearPredictor rounded(splash::LinearPredictor p) {
  return {rounded(p.c0), rounded(p.c_ln_fr), rounded(p.c_sin), rounded(p.c_cohesion)};
}

/// What every model file records, whichever fit produced it.
struct Laws {
  Estimate A, B, A_z, B_z, fr_c0, alpha;
  const CohesiveFit* cohesion = nullptr;  ///< absent for a dry model
  const EventFit* events = nullptr;       ///< absent when the distributions were not fitted
  const CrossValidation* validation = nullptr;  ///< absent when the fit was not cross-validated
  std::size_t impacts = 0, rebounds = 0;
  int bootstrap_samples = 0;
  std::string description;
};

std::string join(const std::vector<FittedRun>& runs, const std::function<std::string(const FittedRun&)>& f,
                 const char* separator = ", ") {
  std::string out;
  for (const auto& r : runs) out += (out.empty() ? "" : separator) + f(r);
  return out;
}

class Contents {
 public:
  explicit Contents(ModelContents& m) : m_(m) {}
  void provenance(const std::string& path, splash::detail::ProvenanceValue value) {
    m_.provenance.push_back({path, std::move(value)});
  }
  void number(const std::string& path, double x) { provenance(path, rounded(x)); }
  void count(const std::string& path, std::size_t n) { provenance(path, static_cast<std::int64_t>(n)); }
  /// A parameter's standard error. One the fit could not determine (infinite: a parameter traded
  /// against another, Co_c0 against beta_Frc, whose pair the band's covariance carries) is not stated.
  void error(const std::string& path, double se) {
    if (!std::isfinite(se)) {
      if (path.find('[') != std::string::npos) throw FitError(path + ": the fit could not determine its standard error");
      return;
    }
    m_.uncertainties.emplace_back(path, rounded(se));
  }
  /// A predictor's standard errors, with the cohesion term's when it was fitted.
  void errors(const std::string& path, const std::array<double, 4>& se, bool cohesion) {
    for (std::size_t i = 0; i < (cohesion ? 4u : 3u); ++i) error(path + "[" + std::to_string(i) + "]", se[i]);
  }

 private:
  ModelContents& m_;
};

/// The runs' provenance: campaigns, hashes, tool, date, counts, the refit command and the DEM.
void add_provenance(Contents& c, const std::string& name, const Laws& f, const std::vector<FittedRun>& runs,
                    const std::string& date) {
  c.provenance("tool", std::string("splash-calibrate ") + SPLASH_VERSION_STRING);
  c.provenance("campaign", join(runs, [](const auto& r) { return r.run.campaign_path; }));
  c.provenance("campaign_fnv1a64", join(runs, [](const auto& r) {
                 char hash[24];
                 std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(r.run.campaign_hash));
                 return std::string(hash);
               }));
  c.provenance("date", date);
  c.count("impacts", f.impacts);
  c.count("rebounds", f.rebounds);
  c.provenance("bootstrap_samples", static_cast<std::int64_t>(f.bootstrap_samples));
  // The command that rewrites this file: with --validate when it holds the validation's skill, and the
  // wet law when it is not the default.
  const bool paper_law = f.cohesion && f.cohesion->law == WetLaw::paper;
  c.provenance("refit", "splash-calibrate fit " + join(runs, [](const auto& r) { return r.folder; }, " ") +
                            " --bootstrap " + std::to_string(f.bootstrap_samples) + (f.validation ? " --validate" : "") +
                            (paper_law ? " --wet-law paper" : "") + " -o models/" + name + ".toml");
  double kn_lo = HUGE_VAL, kn_hi = -HUGE_VAL;
  std::set<std::int64_t> seeds;
  for (const auto& r : runs) {
    for (const auto& b : r.run.beds) {
      kn_lo = std::min(kn_lo, b.k_n);
      kn_hi = std::max(kn_hi, b.k_n);
      seeds.insert(static_cast<std::int64_t>(b.packing));
    }
  }
  const results::RunManifest& first = runs.front().run;
  // The engine that simulated the impacts (another DEM's results fit as this one's), each named once.
  std::string engines;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const std::string& e = runs[k].run.engine;
    bool named = false;
    for (std::size_t j = 0; j < k; ++j) named = named || runs[j].run.engine == e;
    if (!named) engines += (engines.empty() ? "" : ", ") + e;
  }
  c.provenance("dem.engine", engines);
  c.number("dem.k_n", kn_lo);
  if (kn_hi > kn_lo) c.number("dem.k_n_max", kn_hi);  // raised to keep K = k_n / Gamma >= 5e3
  c.number("dem.dt", first.beds.front().dt);
  c.number("dem.e_n", first.e_n);
  c.number("dem.mu", first.beds.front().mu);
  c.number("dem.box_width", first.box_width);
  c.number("dem.fill_height", first.fill_height);
  c.number("dem.min_diameter", first.min_diameter);
  c.number("dem.max_diameter", first.max_diameter);
  // One packing: its seed; an ensemble: the list (the provenance a reader needs to redo the pours).
  if (seeds.size() == 1) {
    c.provenance("dem.packing_seed", *seeds.begin());
  } else {
    c.provenance("dem.packing_seeds", std::vector<std::int64_t>(seeds.begin(), seeds.end()));
  }
}

/// A wet fit's cohesion law, its errors, and in [source.fit] what it held and why.
void add_cohesion(ModelContents& m, Contents& c, const CohesiveFit& f) {
  splash::CohesionLaw law;
  law.co_c0 = rounded(f.co_c0.value);
  law.co_c0_n0 = f.co_c0_n0.value > 0.0 ? rounded(f.co_c0_n0.value) : 0.0;
  law.omega0 = rounded(f.omega0);
  if (f.bond_energy.value > 0.0) {
    m.rebound.bond_energy = rounded(f.bond_energy.value);
    c.error("rebound.bond_energy", f.bond_energy.uncertainty());
  }
  if (f.e_floor.value > 0.0) {
    m.rebound.e_floor = rounded(f.e_floor.value);
    c.error("rebound.e_floor", f.e_floor.uncertainty());
  }
  law.beta_frc = rounded(f.beta_frc.value);
  law.beta_n0 = rounded(f.beta_n0.value);
  law.delta_frc = rounded(f.delta_frc.value);
  law.delta_n0 = rounded(f.delta_n0.value);
  if (f.law == WetLaw::smooth) {
    law.form = splash::CohesionForm::smooth_power_laws;
    m.ejecta.onset_width = rounded(f.onset_width.value);
    m.ejecta.threshold_angle_exponent = rounded(f.gamma.value);
    m.ejecta.cohesive_threshold_angle_shift = rounded(f.kappa.value);
    m.ejecta.onset_scale = splash::OnsetScale::cohesionless_threshold;
    c.error("ejecta.onset_width", f.onset_width.uncertainty());
    c.error("ejecta.threshold_angle_exponent", f.gamma.uncertainty());
    if (f.kappa.value != 0.0) c.error("ejecta.cohesive_threshold_angle_shift", f.kappa.uncertainty());
  }
  m.cohesion = law;
  // The two bands (Model::uncertainty_bands): the parameters' covariance and the packings' spread.
  splash::detail::UncertaintyBand band;
  band.packings = static_cast<std::int64_t>(f.packings);
  band.coordinates = f.coordinates;
  for (Eigen::Index i = 0; i < f.covariance.rows(); ++i) {
    for (Eigen::Index j = 0; j < f.covariance.cols(); ++j) band.covariance.push_back(rounded(0.5 * (f.covariance(i, j) + f.covariance(j, i)), 10));
  }
  band.n_ej_spread_relative = rounded(f.spread.n_ej_relative);
  band.n_ej_spread_poisson = rounded(f.spread.n_ej_poisson);
  band.e_spread = rounded(f.spread.e);
  band.e_z_spread = rounded(f.spread.ez);
  band.n_ej_misfit_relative = rounded(f.misfit.n_ej_relative);
  band.n_ej_misfit_poisson = rounded(f.misfit.n_ej_poisson);
  band.e_misfit = rounded(f.misfit.e);
  band.e_z_misfit = rounded(f.misfit.ez);
  m.band = std::move(band);
  std::vector<std::string> paper;
  if (!f.co_fitted) paper.insert(paper.end(), {"Co_c0", "beta_Frc", "beta_N0"});
  if (!f.omega_fitted) paper.insert(paper.end(), {"delta_Frc", "delta_N0"});
  if (!paper.empty()) c.provenance("fit.paper_values", paper);
  for (const auto& [held, preferred] : f.at_bound) c.number("fit.held_at_zero." + held, preferred);
  for (const auto& [held, preferred] : f.breaks_held) c.number("fit.held_at_co_floor." + held, preferred);
  if (!f.breaks_held.empty()) c.number("fit.co_floor", f.co_floor);
  if (f.co_fitted) {
    c.error("cohesion.Co_c0", f.co_c0.uncertainty());
    if (f.co_c0_n0.value > 0.0) c.error("cohesion.Co_c0_N0", f.co_c0_n0.uncertainty());
    c.error("cohesion.beta_Frc", f.beta_frc.uncertainty());
    c.error("cohesion.beta_N0", f.beta_n0.uncertainty());
  }
  if (f.omega_fitted) {
    c.error("cohesion.delta_Frc", f.delta_frc.uncertainty());
    c.error("cohesion.delta_N0", f.delta_n0.uncertainty());
  }
}

/// The distributions, their errors, and their goodness of fit in [source.fit].
void add_distributions(ModelContents& m, Contents& c, const EventFit& f) {
  splash::EventLaws l = f.laws;
  l.rebound_logit = rounded(l.rebound_logit);
  l.e_cv = rounded(l.e_cv);
  l.rebound_angle_deg = rounded(l.rebound_angle_deg);
  l.rebound_angle_sd_deg = rounded(l.rebound_angle_sd_deg);
  l.e_angle_correlation = rounded(l.e_angle_correlation);
  l.count_shape = rounded(l.count_shape);
  l.ln_speed = rounded(l.ln_speed);
  l.ln_speed_sd = rounded(l.ln_speed_sd);
  l.ejection_angle_deg = rounded(l.ejection_angle_deg);
  l.ejection_angle_sd_deg = rounded(l.ejection_angle_sd_deg);
  l.speed_angle_correlation = rounded(l.speed_angle_correlation);
  l.ejecta_rise = rounded(l.ejecta_rise);
  m.families = l;

  c.count("fit.ejecta", f.ejecta);
  c.count("fit.ejecta_below_rise", f.ejecta_outside_rise);
  for (const auto& g : f.goodness) {
    c.number("fit.ks." + g.quantity, g.ks_distance);
    c.number("fit.ks_critical." + g.quantity, g.ks_critical);
  }
  c.number("fit.aic.poisson", f.aic_poisson);
  if (std::isfinite(f.aic_negative_binomial)) c.number("fit.aic.negative_binomial", f.aic_negative_binomial);
  c.number("fit.aic.poisson_point_mean", f.aic_poisson_point_mean);
  for (const auto& [family, n] : f.speed_family_best) c.provenance("fit.best_family.ejection_speeds." + family, std::int64_t{n});
  for (const auto& [family, n] : f.count_family_best) c.provenance("fit.best_family.counts." + family, std::int64_t{n});

  const bool k = f.cohesion_fitted;
  c.errors("distributions.rebound.probability_logit", f.rebound_logit_se, k);
  c.error("distributions.rebound.e_cv", f.e_cv_se);
  c.errors("distributions.rebound.angle_deg", f.rebound_angle_se, k);
  c.error("distributions.rebound.angle_sd_deg", f.rebound_angle_sd_se);
  c.error("distributions.rebound.e_angle_correlation", f.e_angle_correlation_se);
  if (l.count == splash::CountFamily::negative_binomial) c.error("distributions.ejecta.count_shape", f.count_shape_se);
  c.errors("distributions.ejecta.ln_speed", f.ln_speed_se, k);
  c.error("distributions.ejecta.ln_speed_sd", f.ln_speed_sd_se);
  c.errors("distributions.ejecta.angle_deg", f.ejection_angle_se, k);
  c.error("distributions.ejecta.angle_sd_deg", f.ejection_angle_sd_se);
  c.error("distributions.ejecta.speed_angle_correlation", f.correlation_se);
}

ModelContents model(const std::string& name, const Laws& f, const std::vector<FittedRun>& runs, const std::string& date) {
  ModelContents m;
  m.name = name;
  m.description = f.description;
  const std::string names = join(runs, [](const auto& r) { return r.run.campaign; });
  m.source.kind = "calibration";
  m.source.citation = "splash-calibrate fit of " + names + " (" + join(runs, [](const auto& r) { return r.run.campaign_path; }) + ")";
  Contents c(m);
  add_provenance(c, name, f, runs, date);
  m.rebound = {rounded(f.A.value), rounded(f.B.value), rounded(f.A_z.value), rounded(f.B_z.value)};
  m.ejecta.fr_c0 = rounded(f.fr_c0.value);
  m.ejecta.alpha = rounded(f.alpha.value);
  // The standard errors: the largest of the fit's, the bootstrap's and the packings' spread.
  c.error("rebound.A", f.A.uncertainty());
  c.error("rebound.B", f.B.uncertainty());
  c.error("rebound.A_z", f.A_z.uncertainty());
  c.error("rebound.B_z", f.B_z.uncertainty());
  c.error("ejecta.Fr_c0", f.fr_c0.uncertainty());
  c.error("ejecta.alpha", f.alpha.uncertainty());
  if (f.cohesion) add_cohesion(m, c, *f.cohesion);
  if (f.events) add_distributions(m, c, *f.events);
  if (f.validation) record_skill(m, *f.validation);

  // The calibrated range: the campaigns' impacts and beds (a bed without bridges is the dry limit,
  // Co = 0, whatever its nominal Co).
  double fr_lo = HUGE_VAL, fr_hi = -HUGE_VAL, th_lo = HUGE_VAL, th_hi = -HUGE_VAL;
  double co_lo = HUGE_VAL, co_hi = -HUGE_VAL, om_lo = HUGE_VAL, om_hi = -HUGE_VAL;
  for (const auto& r : runs) {
    fr_lo = std::min(fr_lo, r.fr.first);
    fr_hi = std::max(fr_hi, r.fr.second);
    th_lo = std::min(th_lo, r.theta_deg.first);
    th_hi = std::max(th_hi, r.theta_deg.second);
    for (const auto& b : r.run.beds) {
      co_lo = std::min(co_lo, b.has_bridges() ? b.co : 0.0);
      co_hi = std::max(co_hi, b.co);
      om_lo = std::min(om_lo, b.omega);
      om_hi = std::max(om_hi, b.omega);
    }
  }
  m.range.fr = {rounded(fr_lo), rounded(fr_hi)};
  m.range_theta_deg = {rounded(th_lo), rounded(th_hi)};
  m.range.theta = {splash::radians(m.range_theta_deg.lo), splash::radians(m.range_theta_deg.hi)};
  m.range.co = {rounded(co_lo), rounded(co_hi)};
  m.range.omega = {rounded(om_lo), rounded(om_hi)};
  return m;
}

}  // namespace

FittedRun fitted_run(const std::string& folder, const results::RunManifest& run,
                     const std::vector<results::ImpactRecord>& impacts) {
  FittedRun out{folder, run, {HUGE_VAL, -HUGE_VAL}, {HUGE_VAL, -HUGE_VAL}};
  for (const auto& r : impacts) {
    out.fr = {std::min(out.fr.first, r.fr), std::max(out.fr.second, r.fr)};
    out.theta_deg = {std::min(out.theta_deg.first, r.theta_deg), std::max(out.theta_deg.second, r.theta_deg)};
  }
  return out;
}

ModelContents dry_model(const std::string& name, const DryFit& f, const EventFit* events, const FittedRun& run,
                        const std::string& date, const CrossValidation* validation) {
  Laws laws{f.A, f.B, f.A_z, f.B_z, f.fr_c, f.alpha, nullptr, events, validation, f.impacts, f.rebounds, f.bootstrap_samples,
            "This project's 2D DEM, dry bed: Eqs. 8-11 fitted to " + std::to_string(f.impacts) + " impacts (" +
                std::to_string(f.rebounds) + " rebounds) of campaign " + run.run.campaign};
  return model(name, laws, {run}, date);
}

ModelContents moist_model(const std::string& name, const CohesiveFit& f, const EventFit* events,
                          const std::vector<FittedRun>& runs, const std::string& date, const CrossValidation* validation) {
  Laws laws{f.A, f.B, f.A_z, f.B_z, f.fr_c0, f.alpha, &f, events, validation, f.impacts, f.rebounds, f.bootstrap_samples,
            std::string("This project's 2D DEM, wet beds: Eqs. 8-11 and ") +
                (f.law == WetLaw::smooth ? "the smooth form of the combined cohesion law (docs/theory.md, schema 2)"
                                         : "the combined cohesion law of Eqs. 22-24") + " fitted to " +
                std::to_string(f.impacts) + " impacts (" + std::to_string(f.rebounds) + " rebounds) of campaigns " +
                join(runs, [](const auto& r) { return r.run.campaign; })};
  return model(name, laws, runs, date);
}

}  // namespace fit
