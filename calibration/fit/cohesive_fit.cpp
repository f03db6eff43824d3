#include "cohesive_fit.hpp"

#include "impact_fits.hpp"

#include <splash/laws.hpp>
#include <splash/units.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <optional>
#include <set>
#include <tuple>

namespace fit {
namespace {

using std::numbers::pi;

/// The paper's values, kept for what the campaigns cannot constrain (and used as starting points).
const splash::CohesionLaw paper_cohesion{};

Estimate estimate_of(const Result& r, Eigen::Index i, const std::vector<double>& boot, std::size_t j) {
  return {r.value[i], r.standard_error[i], j < boot.size() ? boot[j] : 0.0};
}

/// Eq. 10 at one angle on one bed, with its bootstrap.
BedLine fit_line(double co, double omega, const Impacts& impacts, int bootstrap, std::uint64_t seed) {
  BedLine line;
  line.co = co;
  line.omega = omega;
  line.impacts = impacts.size();
  try {
    const Hinge h = fit_hinge(impacts);
    const auto sd = bootstrap_spread(impacts, bootstrap, seed, [](const Impacts& s) {
      const Hinge b = fit_hinge(s);
      return std::vector<double>{b.result.value[0], b.result.value[1]};
    });
    line.fr_c = estimate_of(h.result, 0, sd, 0);
    line.n0 = estimate_of(h.result, 1, sd, 1);
    line.resolved = true;
  } catch (const FitError&) {
    line.resolved = false;  // nothing ejected, or too few impacts: no line on this bed
  }
  return line;
}

/// The series of a set of lines: beds sharing `fixed` in one coordinate, at four or more values of the
/// other (Omega > 0 on both: without liquid there are no bridges, and a log axis has no zero).
std::vector<SeriesFit> find_series(const std::vector<BedLine>& lines) {
  std::vector<SeriesFit> out;
  for (const bool vary_co : {true, false}) {
    std::map<double, std::vector<std::size_t>> groups;
    for (std::size_t i = 0; i < lines.size(); ++i) {
      if (lines[i].omega > 0.0 && lines[i].co > 0.0) groups[vary_co ? lines[i].omega : lines[i].co].push_back(i);
    }
    for (auto& [fixed, members] : groups) {
      if (members.size() < 4) continue;
      std::sort(members.begin(), members.end(), [&](std::size_t a, std::size_t b) {
        return vary_co ? lines[a].co < lines[b].co : lines[a].omega < lines[b].omega;
      });
      SeriesFit s;
      s.variable = vary_co ? "Co" : "Omega";
      s.fixed = fixed;
      s.lines = members;
      std::vector<PowerLawPoint> fr_c, n0;
      for (std::size_t i : members) {
        const BedLine& l = lines[i];
        if (!l.resolved || !(l.fr_c.value > 0.0) || !(l.n0.value > 0.0)) continue;
        const double x = vary_co ? l.co : l.omega;
        fr_c.push_back({x, l.fr_c.value, std::max(l.fr_c.uncertainty(), 1e-3 * l.fr_c.value)});
        n0.push_back({x, l.n0.value, std::max(l.n0.uncertainty(), 1e-3 * l.n0.value)});
      }
      try {
        s.fr_c = fit_broken_power_law(fr_c);
        s.n0 = fit_broken_power_law(n0);
      } catch (const FitError& e) {
        s.problem = e.what();
      }
      out.push_back(std::move(s));
    }
  }
  return out;
}

/// The combined law's free parameters by name (Fr_c0, alpha and the breaks as logarithms: they are
/// > 0), and the law the others take their values from (the paper's, or an exponent held at its bound
/// 0). The threshold's and the slope's breaks are fitted apart (Co_c0, Co_c0_N0): on this project's
/// beds they differ (docs/reproduction/sec4.md). Once the threshold's Co exponent is held at 0 its break
/// means nothing, and N0's is the law's one break.
struct CombinedLayout {
  std::vector<Parameter> parameters;
  splash::CohesionLaw fixed = paper_cohesion;
  bool single_break_is_n0s = false;
  splash::OnsetScale onset_scale = splash::OnsetScale::threshold;
};

struct CombinedLaw {
  splash::EjectaLaw ejecta;
  splash::CohesionLaw cohesion;
};

/// A free parameter of the layout by name, or the end.
std::vector<Parameter>::iterator find_parameter(CombinedLayout& layout, const std::string& name) {
  return std::find_if(layout.parameters.begin(), layout.parameters.end(), [&](const Parameter& q) { return q.name == name; });
}

CombinedLaw law_of(const CombinedLayout& layout, const Eigen::VectorXd& p) {
  CombinedLaw law{{}, layout.fixed};
  law.ejecta.onset_scale = layout.onset_scale;
  for (std::size_t i = 0; i < layout.parameters.size(); ++i) {
    const std::string& name = layout.parameters[i].name;
    const double v = p[static_cast<Eigen::Index>(i)];
    if (name == "log_Fr_c0") law.ejecta.fr_c0 = std::exp(v);
    if (name == "log_alpha") law.ejecta.alpha = std::exp(v);
    if (name == "log_Co_c0") law.cohesion.co_c0 = std::exp(v);
    if (name == "log_Co_c0_N0") (layout.single_break_is_n0s ? law.cohesion.co_c0 : law.cohesion.co_c0_n0) = std::exp(v);
    if (name == "beta_Frc") law.cohesion.beta_frc = v;
    if (name == "beta_N0") law.cohesion.beta_n0 = v;
    if (name == "log_beta_Frc") law.cohesion.beta_frc = std::exp(v);
    if (name == "log_beta_N0") law.cohesion.beta_n0 = std::exp(v);
    if (name == "log_onset_width") law.ejecta.onset_width = std::exp(v);
    if (name == "log_gamma") law.ejecta.threshold_angle_exponent = std::exp(v);
    if (name == "kappa") law.ejecta.cohesive_threshold_angle_shift = v;
    if (name == "delta_Frc") law.cohesion.delta_frc = v;
    if (name == "delta_N0") law.cohesion.delta_n0 = v;
  }
  return law;
}

/// The law's mean count at one impact of restitution e on a bed of factors f, with the runtime
/// library's own functions. A trial step can push the threshold or the onset beyond what the library
/// accepts (a large logarithm or exponent): such a law ejects nothing there.
double combined_mean(const CombinedLaw& law, const splash::CohesionFactors& f, double e, double fr) {
  const splash::EjectaLaw& ej = law.ejecta;
  if (!(ej.fr_c0 * f.fr_c_factor < 1e12) || !(ej.onset_width < 1e6) || !(ej.threshold_angle_exponent < 1e3) ||
      !(std::fabs(ej.cohesive_threshold_angle_shift) < 1e3)) {
    return 0.0;
  }
  return splash::ejecta_mean_on_bed(ej, f, e, fr);  // the paper's hinge too (onset_width = 0)
}

/// The impacts of the combined fit by point: the law depends on an impact's bed, angle and Fr only, so
/// it is evaluated once per point, and the cohesion factors once per bed; residuals stay one per impact.
class CombinedProblem {
 public:
  CombinedProblem(const Impacts& impacts, const splash::ReboundLaw& rebound) : impacts_(impacts), point_of_(impacts.size()) {
    std::map<std::tuple<double, double, double, double>, std::size_t> index;
    for (std::size_t i = 0; i < impacts.size(); ++i) {
      const auto* r = impacts[i];
      const auto [at, added] = index.try_emplace({r->co, r->omega, r->theta_deg, r->fr}, points_.size());
      if (added) {
        const std::pair<double, double> bed{r->co, r->omega};
        const auto bed_index = static_cast<std::size_t>(std::find(beds_.begin(), beds_.end(), bed) - beds_.begin());
        if (bed_index == beds_.size()) beds_.push_back(bed);
        points_.push_back({bed_index, splash::restitution_mean(rebound, r->theta_deg * pi / 180.0), r->fr});
      }
      point_of_[i] = at->second;
    }
  }
  std::size_t impacts() const { return impacts_.size(); }
  std::size_t points() const { return points_.size(); }
  /// The law's mean at every point.
  void means(const CombinedLaw& law, std::vector<double>& out) const {
    std::vector<splash::CohesionFactors> factors(beds_.size());
    for (std::size_t b = 0; b < beds_.size(); ++b) factors[b] = splash::cohesion_factors(law.cohesion, beds_[b].first, beds_[b].second);
    out.resize(points_.size());
    for (std::size_t k = 0; k < points_.size(); ++k) out[k] = combined_mean(law, factors[points_[k].bed], points_[k].e, points_[k].fr);
  }
  std::size_t point_of(std::size_t impact) const { return point_of_[impact]; }
  double count(std::size_t impact) const { return static_cast<double>(impacts_[impact]->outcome.ejecta.size()); }
  /// A law's mean, no lower than a thousandth of a grain: a grain seen where the law gives none (the
  /// hinge below threshold) is then a large but finite misfit.
  static double floored_mean(double mu) { return mu > 1e-3 ? mu : 1e-3; }
  /// The Poisson deviance residual of an impact's count against a point's mean: sign(y - mu) times the
  /// root of 2 (y ln(y / mu) - (y - mu)). Its sum of squares is the Poisson deviance, which is minimal
  /// at the maximum-likelihood law: a count's variance grows with its mean, so an impact near the
  /// onset (mean below a grain) weighs as much as its information, where least squares on the counts
  /// let the far-above points (means of 10 to 40, variances as large) decide the onset.
  static double deviance_residual(double y, double mu) {
    const double m = floored_mean(mu);
    const double d = 2.0 * ((y > 0.0 ? y * std::log(y / m) : 0.0) - (y - m));
    return std::copysign(std::sqrt(d > 0.0 ? d : 0.0), y - m);
  }

 private:
  struct Point {
    std::size_t bed;
    double e, fr;
  };
  const Impacts& impacts_;
  std::vector<std::pair<double, double>> beds_;
  std::vector<Point> points_;
  std::vector<std::size_t> point_of_;
};

/// Eqs. 22-24 with Eq. 11 (or their smooth form), fitted to every impact by Poisson maximum likelihood
/// (the deviance, CombinedProblem::deviance_residual), e(theta) from the rebound fit; evaluated with
/// the runtime library's own functions, so the fitted law is the one the model file will give.
Result fit_combined(const CombinedLayout& layout, const Impacts& impacts, const splash::ReboundLaw& rebound) {
  const CombinedProblem problem(impacts, rebound);
  std::vector<double> mean;
  return least_squares(layout.parameters, impacts.size(), [&](const Eigen::VectorXd& p, Eigen::VectorXd& res) {
    problem.means(law_of(layout, p), mean);
    for (std::size_t i = 0; i < problem.impacts(); ++i) {
      res[static_cast<Eigen::Index>(i)] = CombinedProblem::deviance_residual(problem.count(i), mean[problem.point_of(i)]);
    }
  });
}

/// The covariance of the combined law's parameters at `best` by the sandwich (Huber-White) estimator
/// of the Poisson score sum_i (y_i - mu_i) g_i / mu_i: A^-1 B A^-1 with A = sum_i g_i g_i^T / mu_i and
/// B = sum_i (y_i - mu_i)^2 g_i g_i^T / mu_i^2 over impacts. It does not assume the Poisson variance
/// (the counts are overdispersed, and the packings differ), only that the law's mean is right.
Eigen::MatrixXd sandwich_covariance(const CombinedLayout& layout, const Impacts& impacts, const splash::ReboundLaw& rebound,
                                    const Eigen::VectorXd& best) {
  const CombinedProblem problem(impacts, rebound);
  const auto p = best.size();
  std::vector<double> at, up, down;
  problem.means(law_of(layout, best), at);
  Eigen::MatrixXd g(static_cast<Eigen::Index>(problem.points()), p);
  for (Eigen::Index j = 0; j < p; ++j) {
    const double h = 1e-6 * std::max(1.0, std::fabs(best[j]));
    Eigen::VectorXd moved = best;
    moved[j] = best[j] + h;
    problem.means(law_of(layout, moved), up);
    moved[j] = best[j] - h;
    problem.means(law_of(layout, moved), down);
    for (std::size_t k = 0; k < problem.points(); ++k) g(static_cast<Eigen::Index>(k), j) = (up[k] - down[k]) / (2.0 * h);
  }
  Eigen::MatrixXd bread = Eigen::MatrixXd::Zero(p, p), meat = Eigen::MatrixXd::Zero(p, p);
  for (std::size_t i = 0; i < problem.impacts(); ++i) {
    const Eigen::RowVectorXd gi = g.row(static_cast<Eigen::Index>(problem.point_of(i)));
    const double mu = CombinedProblem::floored_mean(at[problem.point_of(i)]);
    const double r = (problem.count(i) - mu) / mu;
    bread += (gi.transpose() * gi) / mu;
    meat += (r * r) * (gi.transpose() * gi);
  }
  const Eigen::MatrixXd inverse = bread.completeOrthogonalDecomposition().pseudoInverse();
  return inverse * meat * inverse;
}

/// The combined law's deviance has several minima on these data (the threshold's and N0's breaks
/// trade against each other): started from the series' values alone, the fit landed in one or another
/// as the bootstrap changed the series' weights. It starts from those values, the paper's, and a grid
/// of thresholds and breaks around each, and keeps the lowest deviance.
/// A parameter's start from the paper's law (Eqs. 18-19, 28-30), and for the smooth law's own terms an
/// onset half the threshold wide and the energy argument's gamma = 1/2.
double paper_start(const std::string& name) {
  const splash::CohesionLaw& c = paper_cohesion;
  if (name == "log_Fr_c0") return std::log(12.0);
  if (name == "log_alpha") return std::log(0.6);
  if (name == "log_Co_c0" || name == "log_Co_c0_N0") return std::log(c.co_c0);
  if (name == "beta_Frc") return c.beta_frc;
  if (name == "beta_N0") return c.beta_n0;
  if (name == "log_beta_Frc") return std::log(c.beta_frc);
  if (name == "log_beta_N0") return std::log(c.beta_n0);
  if (name == "delta_Frc") return c.delta_frc;
  if (name == "delta_N0") return c.delta_n0;
  if (name == "log_onset_width" || name == "log_gamma") return std::log(0.5);
  if (name == "kappa") return 0.0;
  throw FitError("no start for parameter " + name);
}

Result fit_combined_best(const CombinedLayout& layout, const Impacts& impacts, const splash::ReboundLaw& rebound) {
  std::vector<double> from_series, from_paper;
  for (const auto& p : layout.parameters) {
    from_series.push_back(p.initial);
    from_paper.push_back(paper_start(p.name));
  }
  // The smooth law's threshold break lies far above N0's on these beds (its threshold rises slowly):
  // its grid spans both apart; the clipped law's starts them together.
  const bool smooth = layout.fixed.form == splash::CohesionForm::smooth_power_laws;
  const std::vector<std::pair<double, double>> breaks =
      smooth ? std::vector<std::pair<double, double>>{{30.0, 3.0}, {300.0, 10.0}, {3000.0, 30.0}}
             : std::vector<std::pair<double, double>>{{1.0, 1.0}, {3.0, 3.0}, {10.0, 10.0}};
  std::vector<std::vector<double>> starts;
  for (const auto& base : {from_series, from_paper}) {
    starts.push_back(base);
    for (double fr_c0 : {10.0, 15.0, 20.0, 30.0}) {
      for (const auto& [co_c0, co_c0_n0] : breaks) {
        std::vector<double> start = base;
        for (std::size_t i = 0; i < start.size(); ++i) {
          const std::string& name = layout.parameters[i].name;
          if (name == "log_Fr_c0") start[i] = std::log(fr_c0);
          if (name == "log_Co_c0") start[i] = std::log(co_c0);
          if (name == "log_Co_c0_N0") start[i] = std::log(co_c0_n0);
        }
        starts.push_back(start);
      }
    }
  }
  std::optional<Result> best;
  std::string failure;
  for (const auto& start : starts) {
    CombinedLayout from = layout;
    for (std::size_t i = 0; i < start.size(); ++i) from.parameters[i].initial = start[i];
    try {
      Result r = fit_combined(from, impacts, rebound);
      if (!best || r.chi2 < best->chi2) best = std::move(r);
    } catch (const FitError& e) {  // a start from which the solver fails: the others decide
      failure = e.what();
    }
  }
  if (!best) throw FitError("the combined law (Eqs. 22-24) could not be fitted from any start: " + failure);
  return *best;
}

/// The band coordinate (band_coordinates.hpp) of a parameter of the combined fit.
std::string coordinate_of(const std::string& parameter, bool single_break_is_n0s) {
  const bool logarithm = parameter.rfind("log_", 0) == 0;
  const std::string name = logarithm ? parameter.substr(4) : parameter;
  const std::string key = name == "Fr_c0" || name == "alpha" ? "ejecta." + name
                          : name == "onset_width"           ? "ejecta.onset_width"
                          : name == "gamma"                 ? "ejecta.threshold_angle_exponent"
                          : name == "kappa"                 ? "ejecta.cohesive_threshold_angle_shift"
                          : name == "Co_c0_N0" && single_break_is_n0s ? "cohesion.Co_c0"
                                                                      : "cohesion." + name;
  return (logarithm ? "ln " : "") + key;
}

}  // namespace

const char* wet_law_name(WetLaw law) { return law == WetLaw::paper ? "paper" : "smooth"; }

CohesiveFit fit_cohesive(const std::vector<results::ImpactRecord>& records, int bootstrap, std::uint64_t seed, WetLaw wet_law) {
  const Impacts all = all_of(records);
  if (all.empty()) throw FitError("no impacts to fit");
  CohesiveFit out;
  out.law = wet_law;
  const bool smooth = wet_law == WetLaw::smooth;
  out.impacts = all.size();
  const Impacts rebounds = rebounds_of(all);
  out.rebounds = rebounds.size();

  // Eqs. 8-9 over every rebound, less the bonds' energy on the wet beds (ReboundLaw::bond_energy).
  out.omega0 = paper_cohesion.omega0;
  const WetRebound rebound_fit = fit_wet_rebound(rebounds, out.omega0);
  const Result& r8 = rebound_fit.e;
  const Result& r9 = rebound_fit.e_z;
  const bool bonded = r8.value.size() > 2, floored = r8.value.size() > 3;
  const auto rebound_sd = bootstrap_spread(all, bootstrap, seed, [&](const Impacts& s) {
    const splash::ReboundLaw w = fit_wet_rebound(rebounds_of(s), out.omega0).law();
    return std::vector<double>{w.A, w.B, w.A_z, w.B_z, w.bond_energy, w.e_floor};
  }, &out.bootstrap_samples);
  out.A = estimate_of(r8, 0, rebound_sd, 0);
  out.B = estimate_of(r8, 1, rebound_sd, 1);
  out.A_z = estimate_of(r9, 0, rebound_sd, 2);
  out.B_z = estimate_of(r9, 1, rebound_sd, 3);
  out.bond_energy = bonded ? estimate_of(r8, 2, rebound_sd, 4) : Estimate{0.0, 0.0, 0.0};
  out.e_floor = floored ? estimate_of(r8, 3, rebound_sd, 5) : Estimate{0.0, 0.0, 0.0};

  // One line per bed at the smallest angle (10 deg in the paper's campaigns).
  out.theta_ref = HUGE_VAL;
  for (const auto* r : all) out.theta_ref = std::min(out.theta_ref, r->theta_deg);
  std::map<std::pair<double, double>, Impacts> beds;
  for (const auto* r : all) {
    if (r->theta_deg == out.theta_ref) beds[{r->co, r->omega}].push_back(r);
  }
  std::uint64_t bed_seed = seed;
  for (const auto& [key, impacts] : beds) out.lines.push_back(fit_line(key.first, key.second, impacts, bootstrap, ++bed_seed));
  out.series = find_series(out.lines);

  // The combined law: what the beds constrain is fitted, the rest kept at the paper's values.
  const SeriesFit* co_series = nullptr;
  const SeriesFit* omega_series = nullptr;
  for (const auto& s : out.series) {
    if (s.variable == "Co" && s.fr_c && s.n0 && (!co_series || s.lines.size() > co_series->lines.size())) co_series = &s;
    if (s.variable == "Omega" && s.fr_c && s.n0 && (!omega_series || s.lines.size() > omega_series->lines.size())) omega_series = &s;
  }
  CombinedLayout layout;
  if (smooth) {
    layout.fixed.form = splash::CohesionForm::smooth_power_laws;
    layout.onset_scale = splash::OnsetScale::cohesionless_threshold;
  }
  layout.parameters = {{"log_Fr_c0", std::log(co_series ? co_series->fr_c->plateau.value : 12.0)}, {"log_alpha", std::log(0.6)}};
  // The smooth law's onset width, gamma and Co exponents are fitted as logarithms: they must be > 0
  // (its cohesion factors tend to the cohesionless law as Co -> 0 only then), so none needs a bound.
  if (smooth) layout.parameters.insert(layout.parameters.end(), {{"log_onset_width", std::log(0.5)}, {"log_gamma", std::log(0.5)}});
  if (co_series) {
    layout.parameters.push_back({"log_Co_c0", std::log(co_series->fr_c->x_c.value)});
    layout.parameters.push_back({"log_Co_c0_N0", std::log(co_series->n0->x_c.value)});
    // The smooth law's as logarithms, started where the series are > 0.
    const double beta_frc = co_series->fr_c->exponent.value, beta_n0 = -co_series->n0->exponent.value;
    layout.parameters.push_back(smooth ? Parameter{"log_beta_Frc", std::log(std::max(beta_frc, 0.05))} : Parameter{"beta_Frc", beta_frc});
    layout.parameters.push_back(smooth ? Parameter{"log_beta_N0", std::log(std::max(beta_n0, 0.05))} : Parameter{"beta_N0", beta_n0});
    // The bonds' part of the smooth law's threshold has an angle dependence of its own (EjectaLaw):
    // on the most cohesive beds the DEM's threshold rises with the angle where the dry one falls.
    if (smooth) layout.parameters.push_back({"kappa", 0.0});
  }
  if (omega_series) {
    layout.parameters.push_back({"delta_Frc", omega_series->fr_c->exponent.value});
    layout.parameters.push_back({"delta_N0", -omega_series->n0->exponent.value});
  }
  const splash::ReboundLaw rebound{out.A.value, out.B.value, out.A_z.value, out.B_z.value};
  Result combined = fit_combined_best(layout, all, rebound);
  // The law needs N0 not to rise with cohesion (beta_N0, delta_N0 >= 0) nor Fr_c to fall with it
  // (beta_Frc, delta_Frc >= 0): an exponent fitted below 0 is held at 0 and the rest refitted.
  for (;;) {  // until no bounded exponent is below 0 (holding one may push another below)
    std::size_t violating = layout.parameters.size();
    for (std::size_t i = 0; i < layout.parameters.size() && violating == layout.parameters.size(); ++i) {
      const std::string& name = layout.parameters[i].name;
      const bool bounded = name == "beta_Frc" || name == "beta_N0" || name == "delta_Frc" || name == "delta_N0";
      if (bounded && combined.value[static_cast<Eigen::Index>(i)] < 0.0) violating = i;
    }
    if (violating == layout.parameters.size()) break;
    const std::string name = layout.parameters[violating].name;
    out.at_bound.push_back({name, combined.value[static_cast<Eigen::Index>(violating)]});
    CombinedLaw held = law_of(layout, combined.value);
    (name == "beta_Frc"  ? held.cohesion.beta_frc
     : name == "beta_N0" ? held.cohesion.beta_n0
     : name == "delta_Frc" ? held.cohesion.delta_frc
                           : held.cohesion.delta_n0) = 0.0;
    layout.fixed = held.cohesion;
    layout.parameters.erase(layout.parameters.begin() + static_cast<std::ptrdiff_t>(violating));
    // A Co exponent at 0 leaves its break without meaning: the other law's break is the law's one.
    const auto drop = [&](const char* parameter) {
      if (const auto it = find_parameter(layout, parameter); it != layout.parameters.end()) layout.parameters.erase(it);
    };
    if (name == "beta_Frc") {
      drop("log_Co_c0");
      layout.single_break_is_n0s = true;
      layout.fixed.co_c0_n0 = 0.0;
    }
    if (name == "beta_N0") {
      drop("log_Co_c0_N0");
      layout.fixed.co_c0_n0 = 0.0;
    }
    combined = fit_combined_best(layout, all, rebound);
  }
  out.co_floor = HUGE_VAL;
  for (const auto* r : all) {
    if (r->co > 0.0 && r->omega > 0.0) out.co_floor = std::min(out.co_floor, r->co);
  }
  for (const char* name : {"log_Co_c0", "log_Co_c0_N0"}) {
    const auto it = find_parameter(layout, name);
    if (it == layout.parameters.end() || !std::isfinite(out.co_floor)) continue;
    const auto i = static_cast<Eigen::Index>(it - layout.parameters.begin());
    if (!(combined.value[i] < std::log(out.co_floor))) continue;
    out.breaks_held.push_back({name + 4, std::exp(combined.value[i])});  // without "log_"
    CombinedLaw held = law_of(layout, combined.value);
    const bool threshold_break = std::string(name) == "log_Co_c0" || layout.single_break_is_n0s;
    (threshold_break ? held.cohesion.co_c0 : held.cohesion.co_c0_n0) = out.co_floor;
    layout.fixed = held.cohesion;
    layout.parameters.erase(it);
    combined = fit_combined_best(layout, all, rebound);
  }
  // The bootstrap refits start from the minimum found: each resample's own nearby minimum.
  for (std::size_t i = 0; i < layout.parameters.size(); ++i) {
    layout.parameters[i].initial = combined.value[static_cast<Eigen::Index>(i)];
  }
  const auto combined_sd = bootstrap_spread(all, bootstrap, seed + 1000003, [&](const Impacts& s) {
    const Result r = fit_combined(layout, s, rebound);
    return std::vector<double>(r.value.data(), r.value.data() + r.value.size());
  });
  // The covariance a model's mean band propagates: the rebound's, then the combined law's.
  out.coordinates = {"rebound.A", "rebound.B"};
  if (bonded) out.coordinates.push_back("rebound.bond_energy");
  if (floored) out.coordinates.push_back("rebound.e_floor");
  out.coordinates.insert(out.coordinates.end(), {"rebound.A_z", "rebound.B_z"});
  const Eigen::Index k8 = r8.covariance.rows(), kr = k8 + 2;
  for (const auto& parameter : layout.parameters) out.coordinates.push_back(coordinate_of(parameter.name, layout.single_break_is_n0s));
  const auto n = static_cast<Eigen::Index>(out.coordinates.size());
  out.covariance = Eigen::MatrixXd::Zero(n, n);
  out.covariance.block(0, 0, k8, k8) = r8.covariance;
  out.covariance.block(k8, k8, 2, 2) = r9.covariance;
  out.covariance.block(kr, kr, n - kr, n - kr) = sandwich_covariance(layout, all, rebound, combined.value);
  std::set<std::uint64_t> packings;
  for (const auto& r : records) packings.insert(r.packing);
  out.packings = packings.size();
  out.spread = packing_spread(records);
  {
    const CombinedLaw fitted = law_of(layout, combined.value);
    const splash::ReboundLaw bonded = rebound_fit.law();
    splash::CohesionLaw reference;
    reference.omega0 = out.omega0;
    out.misfit = law_misfit(records, out.spread, [&](double co, double omega, double theta_deg, double fr) {
      const double theta = splash::radians(theta_deg), x = splash::bond_covariate(reference, co, omega);
      const double e8 = splash::restitution_mean(bonded, theta);
      return std::array<double, 3>{combined_mean(fitted, splash::cohesion_factors(fitted.cohesion, co, omega), e8, fr),
                                   splash::restitution_on_bed(bonded, theta, fr, x),
                                   splash::vertical_restitution_on_bed(bonded, theta, fr, x)};
    });
  }
  out.co_fitted = co_series != nullptr;
  out.omega_fitted = omega_series != nullptr;
  // Every parameter from the final law; errors for the fitted ones (the logarithms' by the delta method).
  const CombinedLaw law = law_of(layout, combined.value);
  out.fr_c0 = {law.ejecta.fr_c0, 0.0, 0.0};
  out.alpha = {law.ejecta.alpha, 0.0, 0.0};
  out.co_c0 = {law.cohesion.co_c0, 0.0, 0.0};
  out.co_c0_n0 = {law.cohesion.co_c0_n0, 0.0, 0.0};
  out.onset_width = {law.ejecta.onset_width, 0.0, 0.0};
  out.gamma = {law.ejecta.threshold_angle_exponent, 0.0, 0.0};
  out.kappa = {law.ejecta.cohesive_threshold_angle_shift, 0.0, 0.0};
  out.beta_frc = {law.cohesion.beta_frc, 0.0, 0.0};
  out.beta_n0 = {law.cohesion.beta_n0, 0.0, 0.0};
  out.delta_frc = {law.cohesion.delta_frc, 0.0, 0.0};
  out.delta_n0 = {law.cohesion.delta_n0, 0.0, 0.0};
  for (std::size_t i = 0; i < layout.parameters.size(); ++i) {
    const std::string& name = layout.parameters[i].name;
    const auto k = static_cast<Eigen::Index>(i);
    const double se = combined.standard_error[k], boot = i < combined_sd.size() ? combined_sd[i] : 0.0;
    Estimate* e = name == "log_Fr_c0" ? &out.fr_c0 : name == "log_alpha" ? &out.alpha : name == "log_Co_c0" ? &out.co_c0
                : name == "log_Co_c0_N0" ? (layout.single_break_is_n0s ? &out.co_c0 : &out.co_c0_n0)
                : name == "beta_Frc" || name == "log_beta_Frc" ? &out.beta_frc
                : name == "beta_N0" || name == "log_beta_N0" ? &out.beta_n0
                : name == "log_onset_width" ? &out.onset_width : name == "log_gamma" ? &out.gamma : name == "kappa" ? &out.kappa
                : name == "delta_Frc" ? &out.delta_frc : &out.delta_n0;
    const double scale = name.rfind("log_", 0) == 0 ? e->value : 1.0;
    e->se_fit = scale * se;
    e->se_bootstrap = scale * boot;
  }
  return out;
}

}  // namespace fit
