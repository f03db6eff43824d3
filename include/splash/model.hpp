// A splash model: one parameter set of the laws (laws.hpp) with its provenance and calibrated range,
// loaded from a model file (docs/model-format.md) or from the copies compiled into the library.
//
// A Model is immutable and cheap to copy (it shares its parameters); every const member is safe to call
// from many threads at once. For the hot loop of a transport code, bind the bed once with Model::bed():
// a Bed precomputes everything that depends only on (Co, Omega).
#ifndef SPLASH_MODEL_HPP
#define SPLASH_MODEL_HPP

#include <splash/errors.hpp>
#include <splash/event.hpp>
#include <splash/export.hpp>
#include <splash/laws.hpp>
#include <splash/sampling.hpp>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace splash {

/// Closed interval [lo, hi].
struct Interval {
  double lo = 0.0;
  double hi = 0.0;
  bool contains(double x) const noexcept { return x >= lo && x <= hi; }
};

/// The inputs over which a model's parameters were measured or fitted.
struct CalibratedRange {
  Interval fr;     ///< impact Froude number
  Interval theta;  ///< impact angle, radians (the file gives degrees)
  Interval co;     ///< cohesion number
  Interval omega;  ///< liquid content, a fraction
};

/// Where a model's numbers come from (the file's [source] table).
struct ModelSource {
  std::string kind;      ///< "publication", "experiment" or "calibration"
  std::string citation;  ///< human-readable reference or run description
  std::string doi;       ///< empty when there is none
  /// Every other entry of [source] (provenance of a calibration: tool, campaign, hash, date, DEM
  /// parameters), flattened to "key" / "sub.key" in key order: strings as they are, numbers as the
  /// shortest text that reads back to the same value, arrays as TOML writes them ("[ 1, 2, 3 ]").
  std::vector<std::pair<std::string, std::string>> details;
};

/// Mean rebound of the incident grain (Eqs. 8-9).
struct ReboundMean {
  double e = 0.0;    ///< |v_out| / |v_in|
  double e_z = 0.0;  ///< v_out,z / |v_in,z|
};

/// Which branch of the ejecta law applied.
enum class Regime : std::int32_t {
  cohesionless = 0,  ///< Co <= Co_c(Omega), Omega = 0, or a model without a cohesion law: Eqs. 10-11
  cohesive = 1       ///< Co > Co_c(Omega): Eqs. 22-23
};

/// Mean ejecta of one impact, with the quantities that produced it.
struct EjectaMean {
  double n_ej = 0.0;     ///< mean number of ejected grains, N0 max(0, Fr - Fr_c) (or its smooth onset, EjectaLaw)
  double fr_c = 0.0;     ///< threshold Froude number for this bed and angle
  double n0 = 0.0;       ///< slope dN_ej/dFr for this bed and angle (far above Fr_c, for a smooth onset)
  double fr_star = 0.0;  ///< modified Froude number (Eq. 26 as corrected in docs/theory.md)
  Regime regime = Regime::cohesionless;
};

/// The uncertainty of a calibrated model's means at one impact, as two bands (standard deviations;
/// docs/theory.md, "Two bands"):
///   - the mean band: how well the calibration knows the mean over bed realisations (packings) at this
///     point: the fitted parameters' covariance propagated to the mean, and the finite number of
///     packings the law rests on. The band a transport code wants for a bed surface large enough to
///     average over many realisations, or to judge whether two models differ.
///   - the bed band: where one bed realisation's mean may lie (the mean band and the packings' spread
///     together). The band to set against one DEM bed, one wind-tunnel sample, one small patch.
/// A wide mean band outside the calibrated range is the model saying it extrapolates. Units: N_ej in
/// grains per impact, e and e_z dimensionless (ratios of speeds); every sd >= 0.
struct UncertaintyBands {
  double n_ej = 0.0, e = 0.0, e_z = 0.0;                    ///< the means (Model::ejecta, Model::rebound)
  double n_ej_mean_sd = 0.0, e_mean_sd = 0.0, e_z_mean_sd = 0.0;  ///< the mean band
  double n_ej_bed_sd = 0.0, e_bed_sd = 0.0, e_z_bed_sd = 0.0;     ///< the bed band (>= the mean band)
};

class Bed;
namespace detail {
struct ImpactAverage;  // the moments' and means' shared sums (src/events/moments.cpp)
}

/// Errors of every evaluation below (rebound, ejecta, bed): splash::Error for an impossible input
/// (non-finite, Fr < 0, theta outside (0, pi/2], Co < 0, Omega outside [0, 1)), naming the argument,
/// its value and the valid range; splash::OutOfRangeError for an input outside the calibrated range
/// under RangePolicy::error (the other policies evaluate, warn_once printing one line to stderr per
/// model and variable).
class SPLASH_API Model {
 public:
  /// The built-in default, the paper's laws ("ralaiarisoa2022"); needs no file.
  static Model builtin();
  /// A model compiled into the library, by name (see builtin_names()). Throws Error for an unknown name.
  static Model builtin(std::string_view name);
  /// Names of the models compiled into the library (every file shipped in models/).
  static std::vector<std::string> builtin_names();
  /// Parses a model file. Throws ModelFileError naming the file, line and key of the first problem.
  static Model from_file(const std::string& path);
  /// Parses model text; `origin` names it in error messages (e.g. a path).
  static Model from_toml(std::string_view text, const std::string& origin);
  /// A path (contains '/' or ends in ".toml") is read from disk; anything else is a built-in name.
  static Model load(std::string_view name_or_path);

  /// A copy that applies `policy` to inputs outside the calibrated range (default: warn_once).
  Model with_range_policy(RangePolicy policy) const;
  RangePolicy range_policy() const noexcept;

  const std::string& name() const noexcept;
  const std::string& description() const noexcept;
  /// Where the model was loaded from: a path, or "builtin:NAME".
  const std::string& origin() const noexcept;
  const ModelSource& source() const noexcept;
  const CalibratedRange& range() const noexcept;
  const ReboundLaw& rebound_law() const noexcept;
  const EjectaLaw& ejecta_law() const noexcept;
  /// The cohesion law, or nullopt for a model calibrated on dry beds only (its ejecta law then ignores
  /// Co and Omega, under the range policy).
  std::optional<CohesionLaw> cohesion_law() const;
  /// The distributions of a splash event (the file's [distributions]), or null for a model that gives
  /// means only or draws COMSALT's families (comsalt_laws()).
  const EventLaws* event_laws() const noexcept;
  /// The COMSALT families (a [distributions] section with family = "kok-renno-2009"), or null.
  const ComsaltLaws* comsalt_laws() const noexcept;
  /// Whether the model can sample events and give their moments: event_laws() or comsalt_laws() is
  /// set. Without either (a model of means only) Bed::sample and Bed::moments throw Error.
  bool has_distributions() const noexcept;
  /// Standard error of a parameter by its key path in the file (e.g. "ejecta.alpha", or
  /// "distributions.rebound.angle_deg[1]" for one coefficient of a predictor), if the file gives one.
  std::optional<double> uncertainty(std::string_view key) const;

  /// Whether the model states its uncertainty bands (a calibration's [uncertainty.band]).
  bool has_uncertainty_bands() const noexcept;
  /// The means and their two bands at one impact (inputs as ejecta() below, the range policy applied).
  /// Throws Error for a model that states no bands (has_uncertainty_bands()).
  UncertaintyBands uncertainty_bands(double fr, double theta, double co, double omega) const;

  /// Rebound means at angle theta (radians, [1e-6, pi/2]) of Eqs. 8-9, on a bed without bridges: a dry
  /// bed, or any bed of a model without a bond energy (ReboundLaw). On a wet bed, Bed::rebound.
  ReboundMean rebound(double theta) const;
  /// Rebound means over n angles; outputs may be null to skip them.
  void rebound(std::size_t n, const double* theta, double* e, double* e_z) const;

  /// Ejecta mean of one impact (Fr in [0, 1e4], theta in [1e-6, pi/2] rad, Co >= 0, Omega in [0, 1)).
  EjectaMean ejecta(double fr, double theta, double co, double omega) const;
  /// N_ej over n impacts whose bed changes at every impact. Every element is validated; on a bad one
  /// this throws Error naming its index, and the contents of n_ej are then unspecified.
  void ejecta(std::size_t n, const double* fr, const double* theta, const double* co, const double* omega,
              double* n_ej) const;

  /// Binds the bed's (Co, Omega): a precomputed evaluator for impacts on that bed.
  Bed bed(double co, double omega) const;

  /// Internal: the library builds Models through the factories above.
  struct Impl;
  explicit Model(std::shared_ptr<const Impl> impl);

 private:
  std::shared_ptr<const Impl> impl_;
};

/// Ejecta laws bound to one bed (Co, Omega): Fr_c and the cohesion factor of N0 are computed once.
/// Immutable and thread-safe like Model; it keeps its model alive.
class SPLASH_API Bed {
 public:
  double co() const noexcept { return co_; }
  double omega() const noexcept { return omega_; }
  /// Threshold Froude number of this bed, Fr_c0 times its cohesion factor; a law whose threshold depends
  /// on the angle (EjectaLaw::threshold_angle_exponent, cohesive_threshold_angle_shift) gives it at
  /// e = 0, and EjectaMean::fr_c at the impact's angle.
  double fr_c() const noexcept { return fr_c_; }
  Regime regime() const noexcept { return factors_.cohesive ? Regime::cohesive : Regime::cohesionless; }

  /// Rebound means of one impact on this bed (Fr in [0, 1e4], theta in [1e-6, pi/2] rad): Eqs. 8-9 less
  /// the energy of the bridges broken, down to its floor (ReboundLaw); Model::rebound's on a dry bed or for a
  /// model without a bond energy. Inputs are checked as by ejecta().
  ReboundMean rebound(double fr, double theta) const;
  /// Rebound means over n impacts on this bed; outputs may be null to skip them. Every element is
  /// validated; on a bad one this throws Error naming its index.
  void rebound(std::size_t n, const double* fr, const double* theta, double* e, double* e_z) const;
  /// The bed's bond covariate X = Co (Omega / Omega0)^(1/3) (bond_covariate), 0 for a dry bed or a
  /// model without a cohesion law.
  double bond_covariate() const noexcept { return bond_; }

  /// Ejecta mean of one impact on this bed.
  EjectaMean ejecta(double fr, double theta) const;
  /// N_ej over n impacts on this bed: the hot loop. Every element is validated; on a bad one this
  /// throws Error naming its index, and the contents of n_ej are then unspecified.
  void ejecta(std::size_t n, const double* fr, const double* theta, double* n_ej) const;

  /// One splash event of an impact (Fr in [0, 1e4], theta in [1e-6, pi/2] rad) drawn with `g` (event.hpp gives
  /// the families and the energy bound). Inputs are checked as by ejecta(); throws Error when the model
  /// has no [distributions]. Reproducible: the same generator state gives the same event, on every
  /// platform whose libm gives the same exp, log, sin and cos (docs/distributions.md). Thread-safe with
  /// one generator per thread.
  SplashEvent sample(double fr, double theta, Generator& g) const;
  /// The same event into `event`, whose previous contents are replaced: a caller drawing one impact at
  /// a time keeps one SplashEvent and its ejecta's storage, instead of an allocation per event.
  void sample(double fr, double theta, Generator& g, SplashEvent& event) const;
  /// n events into `out` (resized; its previous contents are dropped), drawn in order with `g`, so the
  /// same as n scalar calls. Every element is checked first; on a bad one this throws Error naming its
  /// index and draws nothing.
  void sample(std::size_t n, const double* fr, const double* theta, Generator& g, EventBatch& out) const;
  /// The families the event of one impact (Fr > 0) is drawn from. Same checks and errors as sample();
  /// throws Error for a model with COMSALT's families, which comsalt_families() gives.
  EventFamilies families(double fr, double theta) const;
  /// The COMSALT families of one impact (Fr > 0); throws Error for a model with other families.
  ComsaltFamilies comsalt_families(double fr, double theta) const;
  /// Means and variances of the event of one impact (EventMoments), from the families' closed forms
  /// and Boost.Math quadrature: before the energy bound, which changes few events (docs/distributions.md),
  /// except for COMSALT's families, whose moments follow its summed-speed bound. Same checks and errors
  /// as sample().
  EventMoments moments(double fr, double theta) const;
  /// The same averaged over impacts at angle theta whose Froude numbers follow `fr` (rebound moments
  /// weighted by the rebound probability, ejecta moments by the ejecta count: per rebound and per
  /// ejected grain, as for one impact). Throws Error for a truncated normal reaching below Fr = 0, and
  /// for a family with more than 1e-9 of its impacts above Fr = 1e4 (the largest Fr taken). Moments
  /// that overflow (a model file's values far beyond a fit's) throw Error rather than return.
  EventMoments moments(const ImpactSpeeds& fr, double theta) const;
  /// The splash's means and fluxes per impact (SplashMeans) at one impact, from the same computation as
  /// moments() (so as costly: tens of microseconds; tabulate them for a per-cell call). Same checks and
  /// errors as moments().
  SplashMeans means(double fr, double theta) const;
  /// The same averaged over impacts at angle theta whose Froude numbers follow `fr`: per impact of the
  /// distribution (the rebound's momentum is E[P v], not P E[v]). Same checks and errors as
  /// moments(const ImpactSpeeds&, double).
  SplashMeans means(const ImpactSpeeds& fr, double theta) const;
  /// n impacts' means into `out` (n elements), as n scalar calls. Every element is checked first; on a
  /// bad one this throws Error naming its index and writes nothing.
  void means(std::size_t n, const double* fr, const double* theta, SplashMeans* out) const;

 private:
  detail::ImpactAverage impact_average(double fr, double theta, double n_mean) const;
  detail::ImpactAverage speeds_average(const ImpactSpeeds& fr, double theta) const;
  friend class Model;
  Bed(std::shared_ptr<const Model::Impl> model, double co, double omega, CohesionFactors factors, double fr_c);
  std::shared_ptr<const Model::Impl> model_;
  double co_;
  double omega_;
  CohesionFactors factors_;
  double fr_c_;
  double chi_;  ///< cohesion_covariate(co, omega), for the distributions
  double bond_;  ///< bond_covariate(co, omega), for the rebound
};

}  // namespace splash

#endif
