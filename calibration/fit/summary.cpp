#include "summary.hpp"

#include <splash/laws.hpp>

#include <cstdarg>
#include <cstdio>
#include <set>

namespace fit {
namespace {

using Json = nlohmann::ordered_json;

/// printf into a growing string.
class Text {
 public:
  [[gnu::format(printf, 2, 3)]] void add(const char* format, ...) {
    va_list args;
    va_start(args, format);
    va_list copy;
    va_copy(copy, args);
    const int n = std::vsnprintf(nullptr, 0, format, copy);
    va_end(copy);
    const std::size_t at = text_.size();
    text_.resize(at + static_cast<std::size_t>(n) + 1);
    std::vsnprintf(text_.data() + at, static_cast<std::size_t>(n) + 1, format, args);
    text_.resize(at + static_cast<std::size_t>(n));
    va_end(args);
  }
  const std::string& str() const { return text_; }

 private:
  std::string text_;
};

void row(Text& t, const char* name, const Estimate& e, double paper) {
  char beds[16] = "         -";  // one packing: no between-packing error
  if (e.se_packings > 0.0) std::snprintf(beds, sizeof beds, "%10.4f", e.se_packings);
  t.add("%-10s %10.4f %10.4f %10.4f %s %8.3g\n", name, e.value, e.se_fit, e.se_bootstrap, beds, paper);
}

/// The laws every model has, beside the paper's values.
void common_rows(Text& t, const Estimate& A, const Estimate& B, const Estimate& A_z, const Estimate& B_z,
                 const char* threshold_name, const Estimate& fr_c, const Estimate& alpha) {
  t.add("%-10s %10s %10s %10s %10s %8s\n", "param", "value", "se(fit)", "se(boot)", "se(beds)", "paper");
  row(t, "A", A, 0.87);
  row(t, "B", B, 0.72);
  row(t, "A_z", A_z, 0.30);
  row(t, "B_z", B_z, 0.15);
  row(t, threshold_name, fr_c, 12.0);
  row(t, "alpha", alpha, 0.61);
}

void distributions(Text& t, const Calibration& c) {
  if (!c.events) {
    t.add("distributions not fitted: %s\n", c.events_problem.c_str());
    return;
  }
  const EventFit& f = *c.events;
  const splash::EventLaws& l = f.laws;
  t.add("distributions (%zu ejecta):\n", f.ejecta);
  t.add("  rebound logit [%.3f, %.3f, %.3f], e_cv %.3f +- %.3f, rebound angle [%.1f, %.1f, %.1f] sd %.1f deg, "
        "correlation with e %.3f +- %.3f\n",
        l.rebound_logit.c0, l.rebound_logit.c_ln_fr, l.rebound_logit.c_sin, l.e_cv, f.e_cv_se, l.rebound_angle_deg.c0,
        l.rebound_angle_deg.c_ln_fr, l.rebound_angle_deg.c_sin, l.rebound_angle_sd_deg, l.e_angle_correlation,
        f.e_angle_correlation_se);
  t.add("  counts %s (AIC Poisson %.1f, negative binomial %.1f, Poisson at the point mean %.1f)\n",
        l.count == splash::CountFamily::poisson ? "Poisson" : "negative binomial", f.aic_poisson, f.aic_negative_binomial,
        f.aic_poisson_point_mean);
  t.add("  ln speed [%.3f, %.3f, %.3f] sd %.3f, ejection angle [%.1f, %.1f, %.1f] sd %.1f deg, rho %.3f +- %.3f\n",
        l.ln_speed.c0, l.ln_speed.c_ln_fr, l.ln_speed.c_sin, l.ln_speed_sd, l.ejection_angle_deg.c0,
        l.ejection_angle_deg.c_ln_fr, l.ejection_angle_deg.c_sin, l.ejection_angle_sd_deg, l.speed_angle_correlation,
        f.correlation_se);
  for (const auto& [what, wins] : {std::pair{"ejection speeds", &f.speed_family_best}, std::pair{"counts", &f.count_family_best}}) {
    t.add("  best family by AIC at each point, %s:", what);
    for (const auto& [name, n] : *wins) t.add(" %s %d", name.c_str(), n);
    t.add("\n");
  }
  t.add("  rise cut %.3g d: %zu of %zu ejecta recorded too slow to rise (cut %s)\n", c.runs.front().run.rise,
        f.ejecta_outside_rise, f.ejecta, l.ejecta_rise > 0.0 ? "applied" : "not applied: over 10 %");
  for (const auto& g : f.goodness) {
    t.add("  KS %-15s %.4f over %zu (5 %% critical %.4f)\n", g.quantity.c_str(), g.ks_distance, g.n, g.ks_critical);
  }
}

void dry_summary(Text& t, const Calibration& c, const std::string& model_path) {
  const DryFit& f = *c.dry;
  distributions(t, c);
  t.add("%zu impacts, %zu rebounds, %d bootstrap refits; wrote %s\n", f.impacts, f.rebounds, f.bootstrap_samples,
        model_path.c_str());
  common_rows(t, f.A, f.B, f.A_z, f.B_z, "Fr_c", f.fr_c, f.alpha);
  for (const auto& s : f.slopes) {
    t.add("N0(%4.0f)   %10.4f %10.4f %10.4f\n", s.theta_deg, s.n0.value, s.n0.se_fit, s.n0.se_bootstrap);
  }
  const auto& packings = c.dry_packings;
  if (!packings.fits.empty()) t.add("each packing alone:\n%6s %8s %8s %8s %8s %8s %8s\n", "seed", "A", "B", "A_z", "B_z", "Fr_c", "alpha");
  for (std::size_t i = 0; i < packings.fits.size(); ++i) {
    const DryFit& p = packings.fits[i];
    t.add("%6llu %8.4f %8.4f %8.4f %8.4f %8.3f %8.4f\n", static_cast<unsigned long long>(packings.seeds[i]), p.A.value,
          p.B.value, p.A_z.value, p.B_z.value, p.fr_c.value, p.alpha.value);
  }
}

/// Each packing's combined law and series exponents, one row a packing.
void packing_laws(Text& t, const PackingFits<CohesiveFit>& packings) {
  if (packings.fits.empty()) return;
  t.add("each packing alone:\n%6s %7s %7s %7s %7s %7s %7s %7s %7s %8s %8s %8s %8s | series: %s\n", "seed", "A", "B", "A_z",
        "B_z", "Fr_c0", "alpha", "Co_c0", "Co_c0N0", "beta_Frc", "beta_N0", "dlt_Frc", "dlt_N0",
        "variable, Fr_c exponent, N0 break and exponent");
  for (std::size_t i = 0; i < packings.fits.size(); ++i) {
    const CohesiveFit& p = packings.fits[i];
    t.add("%6llu %7.4f %7.4f %7.4f %7.4f %7.2f %7.4f %7.3f %7.3f %8.4f %8.4f %8.4f %8.4f |",
          static_cast<unsigned long long>(packings.seeds[i]), p.A.value, p.B.value, p.A_z.value, p.B_z.value, p.fr_c0.value,
          p.alpha.value, p.co_c0.value, p.co_c0_n0.value, p.beta_frc.value, p.beta_n0.value, p.delta_frc.value,
          p.delta_n0.value);
    for (const auto& s : p.series) {
      if (s.fr_c && s.n0) t.add(" %s %.3f, %.3g %.3f;", s.variable.c_str(), s.fr_c->exponent.value, s.n0->x_c.value, s.n0->exponent.value);
    }
    t.add("\n");
  }
}

void wet_summary(Text& t, const Calibration& c, const std::string& model_path) {
  const CohesiveFit& f = *c.wet;
  t.add("%zu impacts on %zu beds, %zu rebounds, %d bootstrap refits\n", f.impacts, f.lines.size(), f.rebounds,
        f.bootstrap_samples);
  t.add("per bed at %g deg:\n%10s %10s %18s %18s\n", f.theta_ref, "Co", "Omega", "Fr_c", "N0");
  for (const auto& l : f.lines) {
    if (l.resolved) {
      t.add("%10g %10g %9.2f +- %5.2f %9.3f +- %5.3f\n", l.co, l.omega, l.fr_c.value, l.fr_c.uncertainty(), l.n0.value,
            l.n0.uncertainty());
    } else {
      t.add("%10g %10g   no ejecta at any Fr\n", l.co, l.omega);
    }
  }
  for (const auto& s : f.series) {
    t.add("series in %s at %s = %g: ", s.variable.c_str(), s.variable == "Co" ? "Omega" : "Co", s.fixed);
    if (!s.fr_c || !s.n0) {
      t.add("%s\n", s.problem.c_str());
      continue;
    }
    t.add("break %.3g +- %.2g, Fr_c exponent %.3f +- %.3f; N0 break %.3g +- %.2g, exponent %.3f +- %.3f\n", s.fr_c->x_c.value,
          s.fr_c->x_c.uncertainty(), s.fr_c->exponent.value, s.fr_c->exponent.uncertainty(), s.n0->x_c.value,
          s.n0->x_c.uncertainty(), s.n0->exponent.value, s.n0->exponent.uncertainty());
  }
  t.add(f.law == WetLaw::smooth ? "combined law, smooth form (docs/theory.md; --wet-law smooth):\n"
                                 : "combined law (Eqs. 22-24; --wet-law paper):\n");
  common_rows(t, f.A, f.B, f.A_z, f.B_z, "Fr_c0", f.fr_c0, f.alpha);
  row(t, "bond c", f.bond_energy, 0.0);
  row(t, "e_floor", f.e_floor, 0.0);
  if (f.law == WetLaw::smooth) {
    row(t, "onset w", f.onset_width, 0.0);
    row(t, "gamma", f.gamma, 0.0);
  }
  row(t, "Co_c0", f.co_c0, 5.0);
  if (f.co_c0_n0.value > 0.0) row(t, "Co_c0_N0", f.co_c0_n0, 5.0);
  row(t, "beta_Frc", f.beta_frc, 0.4);
  row(t, "beta_N0", f.beta_n0, 0.45);
  row(t, "delta_Frc", f.delta_frc, 0.125);
  row(t, "delta_N0", f.delta_n0, 0.11);
  for (const auto& [held, preferred] : f.at_bound) {
    t.add("%s held at its bound 0 (the free fit preferred %.4g)\n", held.c_str(), preferred);
  }
  for (const auto& [held, preferred] : f.breaks_held) {
    t.add("%s held at the smallest Co of the wet beds, %g (the free fit put it at %.4g)\n", held.c_str(), f.co_floor, preferred);
  }
  packing_laws(t, c.wet_packings);
  distributions(t, c);
  t.add("wrote %s\n", model_path.c_str());
}

Json estimate(const Estimate& e) {
  return {{"value", e.value}, {"se_fit", e.se_fit}, {"se_bootstrap", e.se_bootstrap}, {"se_packings", e.se_packings}};
}

Json power_law(const std::optional<BrokenPowerLaw>& law) {
  if (!law) return nullptr;
  return {{"plateau", estimate(law->plateau)}, {"x_c", estimate(law->x_c)}, {"exponent", estimate(law->exponent)},
          {"chi2", law->chi2}, {"dof", law->dof}};
}

Json dry_laws(const DryFit& f) {
  return {{"A", estimate(f.A)}, {"B", estimate(f.B)},         {"A_z", estimate(f.A_z)},
          {"B_z", estimate(f.B_z)}, {"Fr_c", estimate(f.fr_c)}, {"alpha", estimate(f.alpha)}};
}

Json dry_json(const Calibration& c, const std::string& model_path) {
  const DryFit& f = *c.dry;
  Json j = {{"campaign", c.runs.front().run.campaign}, {"model", model_path}, {"impacts", f.impacts},
            {"rebounds", f.rebounds}, {"bootstrap_samples", f.bootstrap_samples}};
  j.update(dry_laws(f));
  Json slopes = Json::array();
  for (const auto& s : f.slopes) slopes.push_back({{"theta_deg", s.theta_deg}, {"n0", estimate(s.n0)}});
  j["slopes"] = slopes;
  Json packings = Json::array();
  for (std::size_t i = 0; i < c.dry_packings.fits.size(); ++i) {
    Json p = {{"seed", c.dry_packings.seeds[i]}, {"impacts", c.dry_packings.fits[i].impacts}};
    p.update(dry_laws(c.dry_packings.fits[i]));
    packings.push_back(p);
  }
  j["packings"] = packings;
  return j;
}

/// The combined law's estimates and the series' power laws of a wet fit.
Json cohesive_laws(const CohesiveFit& f) {
  Json j = {{"law", wet_law_name(f.law)},
            {"A", estimate(f.A)},
            {"B", estimate(f.B)},
            {"A_z", estimate(f.A_z)},
            {"B_z", estimate(f.B_z)},
            {"bond_energy", estimate(f.bond_energy)},
            {"e_floor", estimate(f.e_floor)},
            {"Fr_c0", estimate(f.fr_c0)},
            {"alpha", estimate(f.alpha)},
            {"Co_c0", estimate(f.co_c0)},
            {"Co_c0_N0", estimate(f.co_c0_n0)},
            {"beta_Frc", estimate(f.beta_frc)},
            {"beta_N0", estimate(f.beta_n0)},
            {"delta_Frc", estimate(f.delta_frc)},
            {"delta_N0", estimate(f.delta_n0)},
            {"onset_width", estimate(f.onset_width)},
            {"threshold_angle_exponent", estimate(f.gamma)},
            {"cohesive_threshold_angle_shift", estimate(f.kappa)}};
  Json series = Json::array();
  for (const auto& s : f.series) {
    series.push_back({{"variable", s.variable}, {"fixed", s.fixed}, {"Fr_c", power_law(s.fr_c)}, {"N0", power_law(s.n0)},
                      {"problem", s.problem}});
  }
  j["series"] = series;
  return j;
}

/// The per-bed lines (Eq. 10 at the reference angle) of a wet fit, each beside Eqs. 31-32's energetic
/// estimate of its threshold from the fit's dry one.
Json lines(const CohesiveFit& f) {
  splash::EnergeticEstimate energetic;
  energetic.fr_c0 = f.fr_c0.value;
  Json out = Json::array();
  for (const auto& l : f.lines) {
    out.push_back({{"Co", l.co},
                   {"Omega", l.omega},
                   {"impacts", l.impacts},
                   {"Fr_c_energetic", splash::energetic_critical_froude(energetic, l.co, l.omega)},
                   {"resolved", l.resolved},
                   {"Fr_c", estimate(l.fr_c)},
                   {"N0", estimate(l.n0)}});
  }
  return out;
}

Json wet_json(const Calibration& c, const std::string& model_path) {
  const CohesiveFit& f = *c.wet;
  Json j = {{"model", model_path},
            {"impacts", f.impacts},
            {"rebounds", f.rebounds},
            {"bootstrap_samples", f.bootstrap_samples},
            {"theta_ref", f.theta_ref}};
  j.update(cohesive_laws(f));
  j["Omega0"] = f.omega0;
  j["co_fitted"] = f.co_fitted;
  j["omega_fitted"] = f.omega_fitted;
  Json at_bound = Json::object(), breaks_held = Json::object();
  for (const auto& [name, value] : f.at_bound) at_bound[name] = value;
  for (const auto& [name, value] : f.breaks_held) breaks_held[name] = value;
  j["at_bound"] = at_bound;
  j["breaks_held"] = breaks_held;
  j["co_floor"] = f.co_floor;
  j["lines"] = lines(f);
  Json packings = Json::array();
  for (std::size_t i = 0; i < c.wet_packings.fits.size(); ++i) {
    const CohesiveFit& p = c.wet_packings.fits[i];
    Json one = {{"seed", c.wet_packings.seeds[i]}, {"impacts", p.impacts}};
    one.update(cohesive_laws(p));
    one["lines"] = lines(p);
    packings.push_back(one);
  }
  j["packings"] = packings;
  return j;
}

/// The quantities a cross-validation scores, by name.
struct Scored {
  const char* name;
  double PointCheck::*z;
};
constexpr Scored scored[] = {{"N_ej", &PointCheck::n_ej_z},
                             {"e", &PointCheck::e_z},
                             {"e_z", &PointCheck::ez_z},
                             {"N_ej, the paper's law", &PointCheck::n_ej_paper_z},
                             {"N_ej, model's band", &PointCheck::n_ej_band_z},
                             {"e, model's band", &PointCheck::e_band_z},
                             {"e_z, model's band", &PointCheck::ez_band_z}};

bool below(const PointCheck& p) { return p.regime == Regime::below; }
bool near(const PointCheck& p) { return p.regime == Regime::near; }
bool far(const PointCheck& p) { return p.regime == Regime::far; }
bool fr_20_up(const PointCheck& p) { return p.fr >= 20.0; }
struct Subset {
  const char* name;
  bool (*keep)(const PointCheck&);
};
constexpr Subset subsets[] = {{"all", nullptr}, {"Fr >= 20", fr_20_up}, {"below threshold", below},
                              {"near threshold", near}, {"far above", far}};

void skill_rows(Text& t, const char* title, const std::vector<PointCheck>& points) {
  if (points.empty()) return;
  std::set<std::string> folds;
  for (const auto& p : points) folds.insert(p.fold);
  t.add("  %s, %zu folds, %zu points: share with |z| <= 1 / <= 2, worst |z| (points)\n", title, folds.size(), points.size());
  t.add("    %-22s", "");
  for (const auto& s : subsets) t.add(" %26s", s.name);
  t.add("\n");
  for (const auto& q : scored) {
    t.add("    %-22s", q.name);
    for (const auto& s : subsets) {
      const Skill k = skill(points, q.z, s.keep);
      if (k.points == 0) {
        t.add(" %26s", "-");
      } else {
        t.add("   %4.0f %% / %4.0f %%, %5.1f (%4zu)", 100.0 * k.within_1, 100.0 * k.within_2, k.worst, k.points);
      }
    }
    t.add("\n");
  }
}

Json skill_json(const std::vector<PointCheck>& points) {
  Json out = Json::object();
  for (const auto& q : scored) {
    Json by_subset = Json::object();
    for (const auto& s : subsets) {
      const Skill k = skill(points, q.z, s.keep);
      by_subset[s.name] = {{"points", k.points}, {"within_1", k.within_1}, {"within_2", k.within_2}, {"worst", k.worst}};
    }
    out[q.name] = by_subset;
  }
  return out;
}

Json points_json(const std::vector<PointCheck>& points) {
  Json out = Json::array();
  for (const auto& p : points) {
    out.push_back({{"fold", p.fold},           {"packing", p.packing},        {"Co", p.co},
                   {"Omega", p.omega},         {"theta_deg", p.theta_deg},    {"Fr", p.fr},
                   {"impacts", p.impacts},     {"rebounds", p.rebounds},      {"regime", regime_name(p.regime)},
                   {"n_ej", p.n_ej},           {"n_ej_se", p.n_ej_se},        {"n_ej_predicted", p.n_ej_predicted},
                   {"n_ej_paper", p.n_ej_paper}, {"e", p.e},                  {"e_se", p.e_se},
                   {"e_predicted", p.e_predicted}, {"e_z", p.ez},             {"e_z_se", p.ez_se},
                   {"e_z_predicted", p.ez_predicted}, {"n_ej_band_sd", p.n_ej_band_sd}});
  }
  return out;
}

}  // namespace

std::string validation_text(const CrossValidation& v) {
  Text t;
  t.add("cross-validation: z = (DEM point mean - the law refitted without it) / the DEM mean's standard error\n");
  t.add("  the packings' spread of one packing's point mean (all packings, %zu points): N_ej variance %.3g N_ej + (%.3g N_ej)^2,\n"
        "  e %.3f, e_z %.3f; the model's band adds its mean band (a pooled point) or its bed band (one packing's)\n",
        v.spread.points, v.spread.n_ej_poisson, v.spread.n_ej_relative, v.spread.e, v.spread.ez);
  skill_rows(t, "leave one packing out", v.leave_packing_out);
  skill_rows(t, "leave one bed out (its packings pooled)", v.leave_bed_out);
  if (v.leave_packing_out.empty() && v.leave_bed_out.empty()) t.add("  no folds: it needs three packings or three wet beds\n");
  for (const auto& s : v.skipped) t.add("  skipped %s\n", s.c_str());
  return t.str();
}

nlohmann::ordered_json validation_json(const CrossValidation& v) {
  return {{"z", "(DEM point mean - prediction) / the DEM mean's standard error"},
          {"spread", {{"points", v.spread.points}, {"n_ej_poisson", v.spread.n_ej_poisson}, {"n_ej_relative", v.spread.n_ej_relative},
                      {"e", v.spread.e}, {"e_z", v.spread.ez}}},
          {"leave_packing_out", {{"skill", skill_json(v.leave_packing_out)}, {"points", points_json(v.leave_packing_out)}}},
          {"leave_bed_out", {{"skill", skill_json(v.leave_bed_out)}, {"points", points_json(v.leave_bed_out)}}},
          {"skipped", v.skipped}};
}

std::string summary_text(const Calibration& c, const std::string& model_path) {
  Text t;
  for (const auto& line : c.dry ? c.dry_packings.skipped : c.wet_packings.skipped) t.add("%s\n", line.c_str());
  if (c.dry) {
    dry_summary(t, c, model_path);
  } else {
    wet_summary(t, c, model_path);
  }
  return t.str();
}

nlohmann::ordered_json summary_json(const Calibration& c, const std::string& model_path) {
  return c.dry ? dry_json(c, model_path) : wet_json(c, model_path);
}

}  // namespace fit
