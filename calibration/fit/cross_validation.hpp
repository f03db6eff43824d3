// How well a calibration predicts impacts it was not fitted on (issue: predictive laws). Each fold
// refits the laws without part of the data and predicts it: leave one packing out (the left-out
// packing's point means against the law fitted on the others) and leave one bed out (a wet bed's point
// means, pooled over its packings, against the law fitted on the other beds). Per point, z = (DEM
// mean - prediction) / the DEM mean's standard error (for a count whose impacts all gave the same
// number, the Poisson error of the prediction): the prediction as if it had no uncertainty of its own
// and the packings no spread. The paper's law is scored on the same points beside it. The band z
// sets the point against the band the fold's model states (Model::uncertainty_bands): what a user of
// the model would take its prediction's uncertainty to be.
#ifndef FIT_CROSS_VALIDATION_HPP
#define FIT_CROSS_VALIDATION_HPP

#include "packing_spread.hpp"
#include "results/records.hpp"

#include "model_contents.hpp"  // src/internal

#include <cstdint>
#include <string>
#include <vector>

namespace fit {

struct Calibration;

/// Where a point lies on the law's ejecta line: below its threshold, near it (Fr < 1.5 Fr_c), far above.
enum class Regime { below, near, far };
const char* regime_name(Regime r);

/// One left-out point: a (packing or all packings, Co, Omega, theta, Fr) and its three means.
struct PointCheck {
  std::string fold;            ///< "packing 2", "bed Co = 10, Omega = 0.01"
  std::uint64_t packing = 0;   ///< the left-out packing; 0 for a bed's points pooled over packings
  double co = 0.0, omega = 0.0, theta_deg = 0.0, fr = 0.0;
  std::size_t impacts = 0, rebounds = 0;
  Regime regime = Regime::far;  ///< of the prediction
  /// N_ej, e, e_z: the DEM's mean, its standard error, the prediction and z (NaN where a point has
  /// fewer than two rebounds, or a mean without spread).
  double n_ej = 0.0, n_ej_se = 0.0, n_ej_predicted = 0.0, n_ej_z = 0.0;
  double e = 0.0, e_se = 0.0, e_predicted = 0.0, e_z = 0.0;
  double ez = 0.0, ez_se = 0.0, ez_predicted = 0.0, ez_z = 0.0;
  double n_ej_paper = 0.0, n_ej_paper_z = 0.0;  ///< the paper's law (ralaiarisoa2022) on the same point
  /// z against the fold's model's bands (Model::uncertainty_bands): its mean band, and the packings'
  /// spread over the packings behind the point's mean; for a model without bands, the fold's training
  /// packings' spread alone. n_ej_band_sd: that band's sd for N_ej.
  double n_ej_band_z = 0.0, e_band_z = 0.0, ez_band_z = 0.0;
  double n_ej_band_sd = 0.0;
  std::size_t packings = 1;  ///< packings behind the point's mean
};

/// The z of one quantity over a set of points.
struct Skill {
  std::size_t points = 0;
  double within_1 = 0.0, within_2 = 0.0;  ///< shares with |z| <= 1 and <= 2
  double worst = 0.0;                     ///< largest |z|
};
/// Skill of `z` over the points that have it and satisfy `keep`.
Skill skill(const std::vector<PointCheck>& points, double PointCheck::*z, bool (*keep)(const PointCheck&) = nullptr);

struct CrossValidation {
  std::vector<PointCheck> leave_packing_out;  ///< empty with fewer than three packings
  std::vector<PointCheck> leave_bed_out;      ///< wet calibrations with three beds or more
  std::vector<std::string> skipped;           ///< folds whose refit failed, and why
  PackingSpread spread;                       ///< over every packing of the calibration
};

/// Refits `c`'s laws fold by fold (no bootstrap) and predicts what each fold left out.
CrossValidation cross_validate(const Calibration& c);

/// Records the cross-validated skill in the model's provenance ([source.fit.validation],
/// docs/model-format.md): the packings' spread, and for each kind of fold and each of N_ej, e and e_z
/// the share of points with Fr >= 20 within 1 and 2 of the model's band, and the worst.
void record_skill(splash::detail::ModelContents& model, const CrossValidation& v);

}  // namespace fit

#endif
