// What a Model holds. Shared by the model file parser (model_file.cpp), the evaluators (model.cpp)
// and the C API.
#ifndef SPLASH_SRC_MODEL_IMPL_HPP
#define SPLASH_SRC_MODEL_IMPL_HPP

#include <splash/model.hpp>

#include "distributions/draws.hpp"
#include "elementary.hpp"
#include "laws/law_kernels.hpp"
#include "model_contents.hpp"

#include <atomic>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace splash {

namespace detail {

/// The parameter set read from a model file (validated once at load), with the constants its sampler
/// derives from it.
struct ModelData : ModelContents {
  std::string origin;
  /// e's truncation at 0, standardised, is -1 / e_cv at every impact (e's sd is e_cv times its centre):
  /// its terms are the model's constants, computed once here instead of at every event.
  NormalEnd e_floor;
  double min_ejecta_vz = 0.0;  ///< sqrt(2 ejecta_rise) of the distributions (EventLaws), sqrt(g d)
  double ln_min_ejecta_vz = -HUGE_VAL;  ///< its logarithm (-infinity without a cut)
  // Per-model constants of the event sampler, so that an event divides and takes square roots less (the
  // divisions were a chain of some ten per event): the count's gamma, reciprocals, sqrt(1 - rho^2).
  GammaShape count_gamma{};      ///< gamma_shape(count_shape), negative binomial only
  double inv_count_shape = 0.0;  ///< 1 / count_shape (negative binomial)
  double inv_ln_speed_sd = 0.0;  ///< 1 / ln_speed_sd
  /// sqrt(1 - rho^2) of e_angle_correlation and of speed_angle_correlation: by how much an angle's sd
  /// shrinks given e or the ln speed.
  double rebound_angle_sd_given_e = 1.0, ejection_angle_sd_given_speed = 1.0;
};

/// Parses and validates model text (TOML, schema splash-model/1). Throws ModelFileError.
ModelData parse_model(std::string_view text, const std::string& origin);

/// Ejecta of one impact once the bed's factors are known (validated inputs, no range policy): the
/// threshold at the impact's angle, the slope and the law's onset.
inline EjectaMean evaluate_ejecta(const ReboundLaw& rebound, const EjectaLaw& ejecta, const CohesionFactors& factors,
                                  double fr, double theta) {
  const double e = restitution(rebound, sin_impact_angle(theta));
  EjectaMean out;
  const BedThreshold at = threshold_on_bed(ejecta, factors.fr_c_factor, e);
  out.fr_c = at.threshold;
  out.n0 = slope_cohesionless(ejecta, e) * factors.n0_factor;
  out.n_ej = ejecta_with_onset(ejecta, out.n0, fr, out.fr_c, at.onset_reference);
  out.fr_star = fr * factors.n0_factor;
  out.regime = factors.cohesive ? Regime::cohesive : Regime::cohesionless;
  return out;
}
inline EjectaMean evaluate_ejecta(const ModelData& data, const CohesionFactors& factors, double fr, double theta) {
  return evaluate_ejecta(data.rebound, data.ejecta, factors, fr, theta);
}

/// Which calibrated-range warnings a model has already printed (one per variable).
struct RangeWarnings {
  std::atomic<bool> fr{false};
  std::atomic<bool> theta{false};
  std::atomic<bool> co{false};
  std::atomic<bool> omega{false};
};

/// Text of the model files compiled into the library (generated from models/*.toml by CMake).
struct BuiltinModelText {
  const char* name;
  const char* file;
  const char* text;
};
extern const BuiltinModelText builtin_model_texts[];
extern const std::size_t builtin_model_count;

}  // namespace detail

struct Model::Impl {
  detail::ModelData data;
  RangePolicy policy = RangePolicy::warn_once;
  std::shared_ptr<detail::RangeWarnings> warned = std::make_shared<detail::RangeWarnings>();
};

}  // namespace splash

#endif
