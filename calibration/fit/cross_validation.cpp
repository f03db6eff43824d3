#include "cross_validation.hpp"

#include "calibration.hpp"

#include "least_squares.hpp"  // FitError
#include "point_means.hpp"

#include <splash/model.hpp>
#include <splash/units.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>
#include <tuple>
#include <utility>

namespace fit {
namespace {

/// The error of a count's point mean: its standard error, or, where its impacts all gave the same
/// number (every N_ej zero below the threshold) or there is one impact, the Poisson error of the
/// predicted mean.
double count_error(double se, double predicted, std::size_t impacts) {
  return se > 0.0 ? se : std::sqrt(predicted / static_cast<double>(impacts));
}

/// (observed - predicted) over the point mean's error `se` and the prediction's `band_variance`: 0 where
/// there is no error and the two agree, NaN where there is none and they do not (or `se` is NaN: fewer
/// than two values).
double z_of(double observed, double se, double predicted, double band_variance = 0.0) {
  const double error = std::sqrt(se * se + band_variance);
  if (error > 0.0) return (observed - predicted) / error;
  return observed == predicted ? 0.0 : std::nan("");
}

/// The variance a point mean may lie from the prediction: one packing's, the bed band; a mean pooled
/// over the calibration's packings (a left-out bed's), the mean band, which holds their realisation
/// already (the spread over the root of the packings the law rests on).
double band_variance(double mean_sd, double bed_sd, std::size_t packings) {
  return packings > 1 ? mean_sd * mean_sd : bed_sd * bed_sd;
}

/// The bands of `law` at a point, or for a model that states none (a dry calibration) the training
/// packings' spread alone, as a bed band over a mean band of zero.
splash::UncertaintyBands bands_at(const splash::Model& law, const PackingSpread& spread, double fr, double theta, double co,
                                  double omega) {
  if (law.has_uncertainty_bands()) return law.uncertainty_bands(fr, theta, co, omega);
  splash::UncertaintyBands b;
  b.n_ej = law.ejecta(fr, theta, co, omega).n_ej;
  b.n_ej_bed_sd = std::sqrt(spread.n_ej_variance(b.n_ej));
  b.e_bed_sd = spread.e;
  b.e_z_bed_sd = spread.ez;
  return b;
}

/// The law refitted on `training` (no bootstrap), as the runtime evaluates it.
splash::Model refit(const Calibration& c, const std::vector<results::ImpactRecord>& training) {
  const splash::detail::ModelContents m = c.dry ? dry_model("fold", fit_dry(training, 0), nullptr, c.runs.front(), "")
                                                : moist_model("fold", fit_cohesive(training, 0, 1, c.wet->law), nullptr, c.runs, "");
  return splash::Model::from_toml(splash::detail::write_model_toml(m), "fold")
      .with_range_policy(splash::RangePolicy::extrapolate);
}

void predict(const std::string& fold, const std::map<PointKey, PointSums>& points, const splash::Model& law,
             const splash::Model& paper, const PackingSpread& spread, std::vector<PointCheck>& out) {
  for (const auto& [key, sums] : points) {
    PointCheck p;
    p.fold = fold;
    std::tie(p.packing, p.co, p.omega, p.theta_deg, p.fr) = key;
    const double theta = splash::radians(p.theta_deg);
    const splash::Bed bed = law.bed(p.co, p.omega);
    const splash::EjectaMean ej = bed.ejecta(p.fr, theta);
    const splash::ReboundMean rb = bed.rebound(p.fr, theta);
    p.regime = p.fr < ej.fr_c ? Regime::below : p.fr < 1.5 * ej.fr_c ? Regime::near : Regime::far;
    p.impacts = sums.n_ej.n;
    p.rebounds = sums.e.n;
    p.n_ej = sums.n_ej.mean();
    p.n_ej_se = sums.n_ej.se();
    p.n_ej_predicted = ej.n_ej;
    p.packings = sums.packings.size();
    const splash::UncertaintyBands b = bands_at(law, spread, p.fr, theta, p.co, p.omega);
    p.n_ej_band_sd = std::sqrt(band_variance(b.n_ej_mean_sd, b.n_ej_bed_sd, p.packings));
    const double n_ej_error = count_error(p.n_ej_se, p.n_ej_predicted, p.impacts);
    p.n_ej_z = z_of(p.n_ej, n_ej_error, p.n_ej_predicted);
    p.n_ej_band_z = z_of(p.n_ej, n_ej_error, p.n_ej_predicted, p.n_ej_band_sd * p.n_ej_band_sd);
    p.e = sums.e.mean();
    p.e_se = sums.e.se();
    p.e_predicted = rb.e;
    p.e_z = z_of(p.e, p.e_se, p.e_predicted);
    p.e_band_z = z_of(p.e, p.e_se, p.e_predicted, band_variance(b.e_mean_sd, b.e_bed_sd, p.packings));
    p.ez = sums.ez.mean();
    p.ez_se = sums.ez.se();
    p.ez_predicted = rb.e_z;
    p.ez_z = z_of(p.ez, p.ez_se, p.ez_predicted);
    p.ez_band_z = z_of(p.ez, p.ez_se, p.ez_predicted, band_variance(b.e_z_mean_sd, b.e_z_bed_sd, p.packings));
    p.n_ej_paper = paper.bed(p.co, p.omega).ejecta(p.fr, theta).n_ej;
    p.n_ej_paper_z = z_of(p.n_ej, count_error(p.n_ej_se, p.n_ej_paper, p.impacts), p.n_ej_paper);
    out.push_back(p);
  }
}

std::string number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

}  // namespace

const char* regime_name(Regime r) {
  switch (r) {
    case Regime::below: return "below threshold";
    case Regime::near: return "near threshold";
    case Regime::far: return "far above";
  }
  return "";
}

Skill skill(const std::vector<PointCheck>& points, double PointCheck::*z, bool (*keep)(const PointCheck&)) {
  Skill s;
  std::size_t one = 0, two = 0;
  for (const auto& p : points) {
    const double value = p.*z;
    if (!std::isfinite(value) || (keep && !keep(p))) continue;
    ++s.points;
    one += std::fabs(value) <= 1.0;
    two += std::fabs(value) <= 2.0;
    s.worst = std::max(s.worst, std::fabs(value));
  }
  if (s.points > 0) {
    s.within_1 = static_cast<double>(one) / static_cast<double>(s.points);
    s.within_2 = static_cast<double>(two) / static_cast<double>(s.points);
  }
  return s;
}

CrossValidation cross_validate(const Calibration& c) {
  CrossValidation out;
  out.spread = packing_spread(c.records);
  const splash::Model paper = splash::Model::builtin("ralaiarisoa2022").with_range_policy(splash::RangePolicy::extrapolate);
  std::set<std::uint64_t> packings;
  std::set<std::pair<double, double>> beds;
  for (const auto& r : c.records) {
    packings.insert(r.packing);
    beds.insert({r.co, r.omega});
  }
  // One fold: refit on what `left_out` rejects, predict what it keeps.
  auto fold = [&](const std::string& name, auto left_out, bool pooled, std::vector<PointCheck>& into) {
    std::vector<results::ImpactRecord> training;
    std::vector<const results::ImpactRecord*> test;
    for (const auto& r : c.records) {
      if (left_out(r)) {
        test.push_back(&r);
      } else {
        training.push_back(r);
      }
    }
    try {
      predict(name, points_of(test, pooled), refit(c, training), paper, packing_spread(training), into);
    } catch (const FitError& e) {
      out.skipped.push_back(name + ": the refit without it failed: " + e.what());
    }
  };
  if (packings.size() >= 3) {
    for (std::uint64_t p : packings) {
      fold("packing " + std::to_string(p), [p](const auto& r) { return r.packing == p; }, false, out.leave_packing_out);
    }
  }
  if (c.wet && beds.size() >= 3) {
    for (const auto& [co, omega] : beds) {
      fold("bed Co = " + number(co) + ", Omega = " + number(omega),
           [co = co, omega = omega](const auto& r) { return r.co == co && r.omega == omega; }, true, out.leave_bed_out);
    }
  }
  return out;
}

void record_skill(splash::detail::ModelContents& model, const CrossValidation& v) {
  auto number = [&](const std::string& path, double x) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.4g", x);  // a share or a z: four digits say all there is
    model.provenance.push_back({"fit.validation." + path, std::strtod(buf, nullptr)});
  };
  number("spread.n_ej_relative", v.spread.n_ej_relative);
  number("spread.n_ej_poisson", v.spread.n_ej_poisson);
  number("spread.e", v.spread.e);
  number("spread.e_z", v.spread.ez);
  const std::pair<const char*, const std::vector<PointCheck>*> folds[] = {{"leave_packing_out", &v.leave_packing_out},
                                                                          {"leave_bed_out", &v.leave_bed_out}};
  const std::pair<const char*, double PointCheck::*> quantities[] = {
      {"n_ej", &PointCheck::n_ej_band_z}, {"e", &PointCheck::e_band_z}, {"e_z", &PointCheck::ez_band_z}};
  for (const auto& [fold, points] : folds) {
    if (points->empty()) continue;
    for (const auto& [quantity, z] : quantities) {
      const Skill k = skill(*points, z, [](const PointCheck& p) { return p.fr >= 20.0; });
      const std::string at = std::string(fold) + "." + quantity + ".";
      model.provenance.push_back({"fit.validation." + at + "points", static_cast<std::int64_t>(k.points)});
      number(at + "within_1", k.within_1);
      number(at + "within_2", k.within_2);
      number(at + "worst", k.worst);
    }
  }
}

}  // namespace fit
