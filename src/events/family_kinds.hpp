// The family kinds of a splash event, and the one place that dispatches on them. A model's families
// (ModelContents::families) are this project's (EventLaws) or COMSALT's (ComsaltLaws); each kind
// draws an event (event.cpp) and gives one impact's raw moments (moments.cpp, comsalt_moments.cpp).
// A new kind is a laws struct in event.hpp, an alternative of the variant, a kind here with its draw
// and raw, and its reader and writer (model_file.cpp, model_writer.cpp).
#ifndef SPLASH_EVENTS_FAMILY_KINDS_HPP
#define SPLASH_EVENTS_FAMILY_KINDS_HPP

#include "impact_raw.hpp"
#include "model/model_impl.hpp"

#include <splash/sampling.hpp>

#include <stdexcept>
#include <type_traits>
#include <utility>
#include <variant>

namespace splash::detail {

/// What a bed gives the families beyond Fr and theta: the cohesion covariate chi of the regressions
/// (cohesion_covariate) and the bond covariate of the rebound law (ReboundLaw; 0 on a dry bed).
struct BedCovariates {
  double chi = 0.0;
  double bond = 0.0;
};

/// This project's families (docs/distributions.md): regressions on ln Fr, sin theta and the bed's
/// cohesion covariate chi, with the energy bound and the rise cut.
struct SplashKind {
  const ModelData& model;  ///< its EventLaws and the sampler's constants derived from them
  /// One event of a validated impact (fr > 0, n_mean its mean ejecta count) into `sink`.
  template <typename Sink>
  void draw(const BedCovariates& bed, double fr, double theta, double n_mean, Generator& g, Sink& sink) const;
  ImpactRaw raw(const BedCovariates& bed, double fr, double theta, double n_mean) const;
};

/// COMSALT's families (Kok and Renno 2009): they depend on Fr and the mean count alone.
struct ComsaltKind {
  const ComsaltLaws& laws;
  template <typename Sink>
  void draw(const BedCovariates& bed, double fr, double theta, double n_mean, Generator& g, Sink& sink) const;
  ImpactRaw raw(const BedCovariates& bed, double fr, double theta, double n_mean) const;
};

/// `visitor(kind)` with the model's family kind. A model without distributions is refused before
/// (require_distributions), so meeting one here is a bug.
template <class Visitor>
decltype(auto) visit_family_kind(const ModelData& model, Visitor&& visitor) {
  using Result = decltype(visitor(std::declval<const SplashKind&>()));
  return std::visit(
      [&](const auto& laws) -> Result {
        using Laws = std::decay_t<decltype(laws)>;
        if constexpr (std::is_same_v<Laws, EventLaws>) {
          return visitor(SplashKind{model});
        } else if constexpr (std::is_same_v<Laws, ComsaltLaws>) {
          return visitor(ComsaltKind{laws});
        } else {
          throw std::logic_error("model '" + model.name + "' has no distributions to draw from");
        }
      },
      model.families);
}

}  // namespace splash::detail

#endif
