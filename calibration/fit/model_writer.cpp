#include "model_writer.hpp"

#include <splash/version.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <cstdio>
#include <set>
#include <sstream>

namespace fit {
namespace {

std::string num(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  std::string s = buf;
  // TOML needs a decimal point or exponent for a float.
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) out += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
  return out + "\"";
}

/// What every model file records, whichever fit produced it.
struct Laws {
  Estimate A, B, A_z, B_z, fr_c0, alpha;
  const CohesiveFit* cohesion = nullptr;  ///< absent for a dry model
  const EventFit* events = nullptr;       ///< absent when the distributions were not fitted
  std::size_t impacts = 0, rebounds = 0;
  int bootstrap_samples = 0;
  std::string description;
};

/// A predictor's coefficients (or their errors), with the cohesion term when it was fitted.
std::string coefficients(const std::array<double, 4>& a, bool cohesion) {
  std::string out = "[";
  for (std::size_t i = 0; i < (cohesion ? 4u : 3u); ++i) {
    if (i > 0) out += ", ";
    out += num(a[i]);
  }
  return out + "]";
}
std::string coefficients(const splash::LinearPredictor& p, bool cohesion) {
  return coefficients(std::array<double, 4>{p.c0, p.c_ln_fr, p.c_sin, p.c_cohesion}, cohesion);
}

/// "lognormal at 25 of 25 points, normal at 0" style: how often each family won.
std::string tally(const std::map<std::string, int>& wins) {
  int total = 0;
  for (const auto& [name, n] : wins) total += n;
  std::string out;
  for (const auto& [name, n] : wins) {
    if (!out.empty()) out += ", ";
    out += name;
    out += " at ";
    out += std::to_string(n);
  }
  return (out.empty() ? std::string("none") : out) + " of " + std::to_string(total) + " points";
}

/// The ejecta's rise cut, if they have one.
std::string rise_line(double rise) { return rise > 0.0 ? "\nrise = " + num(rise) : std::string(); }

/// [distributions], with the goodness of fit as comments.
std::string distributions_toml(const EventFit& f) {
  const splash::EventLaws& l = f.laws;
  std::ostringstream o;
  o << "# Distributions (docs/distributions.md) fitted by maximum likelihood to " << f.impacts << " impacts, " << f.rebounds
    << " rebounds and " << f.ejecta << " ejecta;\n# predictors are [c0, c_ln_Fr, c_sin_theta" << (f.cohesion_fitted ? ", c_cohesion" : "") << "]. Kolmogorov-Smirnov distances of "
    << "the probability transforms (5 % critical value):";
  for (const auto& g : f.goodness) o << "\n#   " << g.quantity << " " << num(g.ks_distance) << " (" << num(g.ks_critical) << ")";
  o << "\n# Counts, AIC: Poisson " << num(f.aic_poisson) << ", negative binomial "
    << (std::isfinite(f.aic_negative_binomial) ? num(f.aic_negative_binomial) : std::string("- (its shape runs to infinity)"))
    << "; Poisson without the energy conditioning " << num(f.aic_poisson_point_mean) << "\n"
    << "# Best family by AIC at each point's own records: ejection speeds " << tally(f.speed_family_best)
    << "; counts " << tally(f.count_family_best) << "\n"
    << "# Rise cut of the ejecta (the campaigns count a grain once it rose 1 d; applied where at most 10 % of the "
    << "ejecta were recorded slower):\n#   " << f.ejecta_outside_rise << " of " << f.ejecta << " recorded slower\n"
    << "[distributions.rebound]\n"
    << "probability_logit = " << coefficients(l.rebound_logit, f.cohesion_fitted) << "\ne_cv = " << num(l.e_cv) << "\nangle_deg = "
    << coefficients(l.rebound_angle_deg, f.cohesion_fitted) << "\nangle_sd_deg = " << num(l.rebound_angle_sd_deg)
    << "\ne_angle_correlation = " << num(l.e_angle_correlation) << "\n\n"
    << "[distributions.ejecta]\n"
    << "count = " << (l.count == splash::CountFamily::poisson ? "\"poisson\"" : "\"negative_binomial\"\ncount_shape = " + num(l.count_shape))
    << "\nln_speed = " << coefficients(l.ln_speed, f.cohesion_fitted) << "\nln_speed_sd = " << num(l.ln_speed_sd) << "\nangle_deg = "
    << coefficients(l.ejection_angle_deg, f.cohesion_fitted) << "\nangle_sd_deg = " << num(l.ejection_angle_sd_deg)
    << "\nspeed_angle_correlation = " << num(l.speed_angle_correlation) << rise_line(l.ejecta_rise) << "\n\n";
  return o.str();
}

std::string distributions_uncertainty_toml(const EventFit& f) {
  std::ostringstream o;
  o << "\n[uncertainty.distributions.rebound]\n"
    << "probability_logit = " << coefficients(f.rebound_logit_se, f.cohesion_fitted) << "\ne_cv = " << num(f.e_cv_se) << "\nangle_deg = "
    << coefficients(f.rebound_angle_se, f.cohesion_fitted) << "\nangle_sd_deg = " << num(f.rebound_angle_sd_se)
    << "\ne_angle_correlation = " << num(f.e_angle_correlation_se) << "\n\n"
    << "[uncertainty.distributions.ejecta]\n";
  if (f.laws.count == splash::CountFamily::negative_binomial) o << "count_shape = " << num(f.count_shape_se) << "\n";
  o << "ln_speed = " << coefficients(f.ln_speed_se, f.cohesion_fitted) << "\nln_speed_sd = " << num(f.ln_speed_sd_se) << "\nangle_deg = "
    << coefficients(f.ejection_angle_se, f.cohesion_fitted) << "\nangle_sd_deg = " << num(f.ejection_angle_sd_se)
    << "\nspeed_angle_correlation = " << num(f.correlation_se) << "\n";
  return o.str();
}

std::string join(const std::vector<FittedRun>& runs, const std::function<std::string(const FittedRun&)>& f,
                 const char* separator = ", ") {
  std::string out;
  for (const auto& r : runs) out += (out.empty() ? "" : separator) + f(r);
  return out;
}

std::string model_toml(const std::string& name, const Laws& f, const std::vector<FittedRun>& runs,
                       const std::string& date) {
  double fr_lo = HUGE_VAL, fr_hi = -HUGE_VAL, th_lo = HUGE_VAL, th_hi = -HUGE_VAL;
  double co_lo = HUGE_VAL, co_hi = -HUGE_VAL, om_lo = HUGE_VAL, om_hi = -HUGE_VAL, kn_lo = HUGE_VAL, kn_hi = -HUGE_VAL;
  std::set<std::uint64_t> seeds;
  for (const auto& s : runs) {
    fr_lo = std::min(fr_lo, s.fr.first);
    fr_hi = std::max(fr_hi, s.fr.second);
    th_lo = std::min(th_lo, s.theta_deg.first);
    th_hi = std::max(th_hi, s.theta_deg.second);
    for (const auto& b : s.run.beds) {
      // A bed without bridges is the dry limit, Co = 0, whatever its nominal Co.
      co_lo = std::min(co_lo, b.has_bridges() ? b.co : 0.0);
      co_hi = std::max(co_hi, b.co);
      om_lo = std::min(om_lo, b.omega);
      om_hi = std::max(om_hi, b.omega);
      kn_lo = std::min(kn_lo, b.k_n);
      kn_hi = std::max(kn_hi, b.k_n);
      seeds.insert(b.packing);
    }
  }
  // One packing: its seed; an ensemble: the list (the provenance a reader needs to redo the pours).
  std::string packing = "packing_seed = " + std::to_string(*seeds.begin());
  if (seeds.size() > 1) {
    packing = "packing_seeds = [";
    for (auto it = seeds.begin(); it != seeds.end(); ++it) packing += (it == seeds.begin() ? "" : ", ") + std::to_string(*it);
    packing += "]";
  }
  const std::string names = join(runs, [](const auto& s) { return s.run.campaign; });
  const std::string paths = join(runs, [](const auto& s) { return s.run.campaign_path; });
  const std::string hashes = join(runs, [](const auto& s) {
    char hash[24];
    std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(s.run.campaign_hash));
    return std::string(hash);
  });
  const results::RunManifest& first = runs.front().run;
  std::ostringstream o;
  o << "# Written by splash-calibrate fit from the results of " << (runs.size() > 1 ? "campaigns " : "campaign ") << names
    << ". Refit with\n# splash-calibrate fit " << join(runs, [](const auto& s) { return s.folder; }, " ") << " -o models/" << name
    << ".toml\n"
    << "schema = \"splash-model/1\"\n"
    << "name = " << quoted(name) << "\n"
    << "description = " << quoted(f.description) << "\n\n[source]\n"
    << "kind = \"calibration\"\n"
    << "citation = " << quoted("splash-calibrate fit of " + names + " (" + paths + ")") << "\n"
    << "tool = " << quoted(std::string("splash-calibrate ") + SPLASH_VERSION_STRING) << "\n"
    << "campaign = " << quoted(paths) << "\n"
    << "campaign_fnv1a64 = " << quoted(hashes) << "\n"
    << "date = " << quoted(date) << "\n"
    << "impacts = " << f.impacts << "\n"
    << "rebounds = " << f.rebounds << "\n"
    << "bootstrap_samples = " << f.bootstrap_samples << "\n\n"
    << "[source.dem]\n"
    << "k_n = " << num(kn_lo) << (kn_hi > kn_lo ? "\nk_n_max = " + num(kn_hi) + "  # raised to keep K = k_n / Gamma >= 5e3" : "")
    << "\ndt = " << num(first.beds.front().dt) << "\ne_n = " << num(first.e_n) << "\nmu = " << num(first.beds.front().mu)
    << "\nbox_width = " << num(first.box_width) << "\nfill_height = " << num(first.fill_height) << "\nmin_diameter = "
    << num(first.min_diameter) << "\nmax_diameter = " << num(first.max_diameter) << "\n" << packing << "\n\n"
    << "[rebound]  # Eqs. 8-9\n"
    << "A = " << num(f.A.value) << "\nB = " << num(f.B.value) << "\nA_z = " << num(f.A_z.value) << "\nB_z = "
    << num(f.B_z.value) << "\n\n"
    << "[ejecta]   # Eqs. 10-11\n"
    << "Fr_c0 = " << num(f.fr_c0.value) << "\nalpha = " << num(f.alpha.value) << "\n\n";
  if (const CohesiveFit* c = f.cohesion) {
    const char* co_note = c->co_fitted ? "" : "  # not constrained by these campaigns: the paper's";
    const char* om_note = c->omega_fitted ? "" : "  # not constrained by these campaigns: the paper's";
    o << "[cohesion] # Eqs. 22-24\n"
      << "Co_c0 = " << num(c->co_c0.value) << co_note
      << (c->co_c0_n0.value > 0.0 ? "\nCo_c0_N0 = " + num(c->co_c0_n0.value) + "  # N0's own break" : "")
      << "\nOmega0 = " << num(c->omega0) << "\nbeta_Frc = "
      << num(c->beta_frc.value) << co_note << "\nbeta_N0 = " << num(c->beta_n0.value) << co_note << "\ndelta_Frc = "
      << num(c->delta_frc.value) << om_note << "\ndelta_N0 = " << num(c->delta_n0.value) << om_note << "\n";
    for (const auto& [held, preferred] : c->at_bound) {
      o << "# " << held << " is held at its bound 0: the free fit preferred " << num(preferred) << "\n";
    }
    for (const auto& [held, preferred] : c->breaks_held) {
      o << "# " << held << " is held at the smallest Co of the wet beds, " << num(c->co_floor) << ": the free fit put it at "
        << num(preferred) << ", below every bed, where none resolves it\n";
    }
    o << "\n";
  }
  if (f.events) o << distributions_toml(*f.events);
  o << "[range]    # the campaigns' impacts and beds\n"
    << "Fr = [" << num(fr_lo) << ", " << num(fr_hi) << "]\n"
    << "theta_deg = [" << num(th_lo) << ", " << num(th_hi) << "]\n"
    << "Co = [" << num(co_lo) << ", " << num(co_hi) << "]\nOmega = [" << num(om_lo) << ", " << num(om_hi) << "]\n\n"
    << "[uncertainty.rebound]  # standard errors: the largest of the fit's, the bootstrap's and the packings' spread\n"
    << "A = " << num(f.A.uncertainty()) << "\nB = " << num(f.B.uncertainty()) << "\nA_z = " << num(f.A_z.uncertainty())
    << "\nB_z = " << num(f.B_z.uncertainty()) << "\n\n"
    << "[uncertainty.ejecta]\n"
    << "Fr_c0 = " << num(f.fr_c0.uncertainty()) << "\nalpha = " << num(f.alpha.uncertainty()) << "\n";
  if (const CohesiveFit* c = f.cohesion) {
    o << "\n[uncertainty.cohesion]\n";
    if (c->co_fitted) {
      o << "Co_c0 = " << num(c->co_c0.uncertainty())
        << (c->co_c0_n0.value > 0.0 ? "\nCo_c0_N0 = " + num(c->co_c0_n0.uncertainty()) : "")
        << "\nbeta_Frc = " << num(c->beta_frc.uncertainty())
        << "\nbeta_N0 = " << num(c->beta_n0.uncertainty()) << "\n";
    }
    if (c->omega_fitted) {
      o << "delta_Frc = " << num(c->delta_frc.uncertainty()) << "\ndelta_N0 = " << num(c->delta_n0.uncertainty()) << "\n";
    }
  }
  if (f.events) o << distributions_uncertainty_toml(*f.events);
  return o.str();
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

std::string dry_model_toml(const std::string& name, const DryFit& f, const EventFit* events, const FittedRun& run,
                           const std::string& date) {
  Laws laws{f.A, f.B, f.A_z, f.B_z, f.fr_c, f.alpha, nullptr, events, f.impacts, f.rebounds, f.bootstrap_samples,
            "This project's 2D DEM, dry bed: Eqs. 8-11 fitted to " + std::to_string(f.impacts) + " impacts (" +
                std::to_string(f.rebounds) + " rebounds) of campaign " + run.run.campaign};
  return model_toml(name, laws, {run}, date);
}

std::string moist_model_toml(const std::string& name, const CohesiveFit& f, const EventFit* events,
                             const std::vector<FittedRun>& runs, const std::string& date) {
  Laws laws{f.A, f.B, f.A_z, f.B_z, f.fr_c0, f.alpha, &f, events, f.impacts, f.rebounds, f.bootstrap_samples,
            "This project's 2D DEM, wet beds: Eqs. 8-11 and the combined cohesion law of Eqs. 22-24 fitted to " +
                std::to_string(f.impacts) + " impacts (" + std::to_string(f.rebounds) + " rebounds) of campaigns " +
                join(runs, [](const auto& s) { return s.run.campaign; })};
  return model_toml(name, laws, runs, date);
}

}  // namespace fit
