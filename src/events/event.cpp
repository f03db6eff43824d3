// The splash-event sampler (Bed::sample): the families of event.hpp drawn with the library's
// generator. One template draws an event into either a SplashEvent or an EventBatch, so the scalar and
// the batched call give the same draws.
#include <splash/model.hpp>

#include "comsalt_draws.hpp"
#include "distributions/draws.hpp"
#include "ejecta_draws.hpp"
#include "event_sinks.hpp"
#include "event_laws.hpp"
#include "family_kinds.hpp"
#include "elementary.hpp"
#include "model/model_impl.hpp"
#include "validate.hpp"

#include <bit>
#include <cmath>

namespace splash {
namespace {

/// How many candidates an ejectum may take in all, those that do not rise included
/// (EventLaws::ejecta_rise; of those that rise, detail::energy_redraws may exceed the energy left):
/// wherever dem2d-dry ejects, at least 35 % of its candidates rise (near its threshold at 10 deg; 47 %
/// at the benchmark's impact), so 64 miss together with odds of 1.1e-12 at worst
/// (Event.TheRiseCutsRedrawsRarelyRunOut holds every shipped model below 1e-11).
constexpr int ejectum_draws = 64;

/// One event of an impact with validated fr > 0, theta and mean ejecta count n_mean on a bed of
/// covariates `bed`, into `sink`.
template <typename Sink>
void draw_event(const detail::ModelData& model, const detail::BedCovariates& bed, double fr, double theta, double n_mean, Generator& g,
                Sink& sink) {
  const EventLaws& laws = *model.event_laws();
  const detail::ImpactCentres c = detail::impact_centres(model, fr, theta, bed);
  double energy = fr * fr;  // kinetic energy in units of m g d / 2
  double energy_left = 1.0;  // the fraction of it left in the bed
  if (g.uniform() < c.rebound_probability) {
    const double e = c.e_sd > 0.0 ? detail::truncated_normal(c.e_mean, c.e_sd, 0.0, 1.0, g) : c.e_mean;
    const double z = c.e_sd > 0.0 ? (e - c.e_mean) / c.e_sd : 0.0;  // e's standardised parent normal
    const double rho = laws.e_angle_correlation;
    const double angle = detail::truncated_normal(c.rebound_angle + rho * c.rebound_angle_sd * z,
                                                  c.rebound_angle_sd * model.rebound_angle_sd_given_e, 0.0, detail::pi_hi, g);
    const double speed = e * fr;
    const detail::SinCos direction = detail::sincos_half_turn(angle);
    sink.rebound(e, speed * direction.cos, speed * direction.sin);
    energy -= speed * speed;
    energy_left = 1.0 - e * e;
  }
  // Eq. 11 event by event: the ejecta follow the energy the rebound left in the bed.
  const double n_event = c.energy_left_mean > 0.0 ? n_mean * energy_left / c.energy_left_mean : n_mean;
  const double n = laws.count == CountFamily::poisson
                       ? detail::poisson(n_event, g)
                       : (n_event > 0.0 ? detail::poisson(detail::standard_gamma(model.count_gamma, g) *
                                                              (n_event * model.inv_count_shape), g)
                                        : 0.0);
  const double rho = laws.speed_angle_correlation;
  // The standardised ln speed at which an ejectum reaches min_ejecta_vz straight up: below it nothing
  // rises (-infinity without a cut).
  const detail::EjectaParent parent{c.ln_speed,
                                    laws.ln_speed_sd,
                                    c.ejection_angle,
                                    rho * c.ejection_angle_sd,
                                    c.ejection_angle_sd * model.ejection_angle_sd_given_speed,
                                    (model.ln_min_ejecta_vz - c.ln_speed) * model.inv_ln_speed_sd,
                                    model.min_ejecta_vz};
  constexpr int lanes = detail::EjectaCandidates::lanes;
  const bool cut = model.min_ejecta_vz > 0.0;
  detail::EjectaCandidates candidates;
  candidates.count = 0;
  int next = 0;  // the first candidate not yet taken
  bool limited = false;
  for (double k = 0.0; k < n; k += 1.0) {
    bool drawn = false;
    for (int attempts = 0, energy_misses = 0; attempts < ejectum_draws && energy_misses < detail::energy_redraws;) {
      if (next == candidates.count) {
        // With a cut about half the candidates rise: a whole block. Without, as many as are left to eject.
        const int count = cut || n - k >= lanes ? lanes : static_cast<int>(n - k);
        detail::draw_ejecta_candidates(parent, count, g, candidates);
        next = 0;
      }
      // Straight to the next candidate that rises: no branch on each refused one.
      const unsigned rising = candidates.rising >> next;
      if (rising == 0) {
        attempts += candidates.count - next;
        next = candidates.count;
        continue;
      }
      const int skipped = std::countr_zero(rising);
      const int l = next + skipped;
      attempts += skipped + 1;
      next = l + 1;
      if (attempts > ejectum_draws) break;
      if (candidates.speed_squared[l] > energy) {
        limited = true;
        ++energy_misses;
        continue;
      }
      sink.ejectum(candidates.vx[l], candidates.vz[l]);
      energy -= candidates.speed_squared[l];
      drawn = true;
      break;
    }
    if (!drawn) {  // the energy left cannot launch another grain that rises
      limited = true;
      break;
    }
  }
  if (limited) sink.energy_limited();
}

}  // namespace

template <typename Sink>
void detail::SplashKind::draw(const BedCovariates& bed, double fr, double theta, double n_mean, Generator& g,
                              Sink& sink) const {
  draw_event(model, bed, fr, theta, n_mean, g, sink);
}

template <typename Sink>
void detail::ComsaltKind::draw(const BedCovariates&, double fr, double, double n_mean, Generator& g, Sink& sink) const {
  draw_comsalt_event(laws, fr, n_mean, g, sink);
}

namespace {

/// An event of the model's family into `sink`; none for a grain at rest, which has not hit the bed.
template <typename Sink>
void draw_any_event(const detail::ModelData& model, const detail::BedCovariates& bed, double fr, double theta, double n_mean, Generator& g,
                    Sink& sink) {
  if (fr == 0.0) return;
  detail::visit_family_kind(model, [&](const auto& kind) { kind.draw(bed, fr, theta, n_mean, g, sink); });
}

/// The mean ejecta count of an impact whose families are asked for, after Bed::sample's checks (a
/// model that samples, valid inputs under the range policy) and Fr > 0.
double family_count_mean(const Bed& bed, const Model::Impl& model, double fr, double theta) {
  detail::require_distributions(model);
  const double n_mean = bed.ejecta(fr, theta).n_ej;  // checks the inputs and applies the range policy
  if (fr == 0.0) detail::throw_invalid("Fr", -1, fr, "an impact at rest (Fr = 0) has no splash to draw from");
  return n_mean;
}

}  // namespace

EventFamilies Bed::families(double fr, double theta) const {
  const double n_mean = family_count_mean(*this, *model_, fr, theta);
  if (model_->data.comsalt_laws()) {
    throw Error("model '" + model_->data.name + "' draws from COMSALT's families: Bed::comsalt_families gives them");
  }
  const EventLaws& laws = *model_->data.event_laws();
  const detail::ImpactCentres c = detail::impact_centres(model_->data, fr, theta, {chi_, bond_});
  EventFamilies f;
  f.rebound_probability = c.rebound_probability;
  f.min_ejecta_vz = model_->data.min_ejecta_vz;
  // e's spread vanishes only where Eq. 8 gives e = 0 (A = B at normal incidence): a point mass at 0.
  f.e = {c.e_mean, c.e_sd > 0.0 ? c.e_sd : 1e-300, 0.0, 1.0};
  f.rebound_angle = {c.rebound_angle, c.rebound_angle_sd, 0.0, detail::pi_hi};
  if (laws.count == CountFamily::poisson) {
    f.count = Poisson{n_mean};
  } else {
    f.count = NegativeBinomial{n_mean, laws.count_shape};
  }
  f.ejection_speed = {c.ln_speed, laws.ln_speed_sd};
  f.ejection_angle = {c.ejection_angle, c.ejection_angle_sd, 0.0, detail::pi_hi};
  return f;
}

ComsaltFamilies Bed::comsalt_families(double fr, double theta) const {
  const double n_mean = family_count_mean(*this, *model_, fr, theta);
  if (!model_->data.comsalt_laws()) {
    throw Error("model '" + model_->data.name + "' does not draw from COMSALT's families: Bed::families gives its own");
  }
  const ComsaltLaws& laws = *model_->data.comsalt_laws();
  constexpr double rad = detail::radians_per_degree;
  ComsaltFamilies f;
  f.rebound_probability = detail::comsalt_rebound_probability(laws, fr);
  f.e_squared = {laws.e_squared_mean, laws.e_squared_sd};
  f.e_squared_lo = laws.e_squared_lo;
  f.e_squared_hi = laws.e_squared_hi;
  f.rebound_angle = {laws.rebound_angle_mean_deg * rad};
  f.ejection_angle = {laws.ejection_angle_mean_deg * rad};
  f.angle_lo = laws.angle_lo_deg * rad;
  f.angle_hi = laws.angle_hi_deg * rad;
  f.ejecta_count_mean = n_mean;
  f.ejection_speed_scale = laws.ejection_speed_scale;
  return f;
}

SplashEvent Bed::sample(double fr, double theta, Generator& g) const {
  SplashEvent event;
  sample(fr, theta, g, event);
  return event;
}

void Bed::sample(double fr, double theta, Generator& g, SplashEvent& event) const {
  detail::require_distributions(*model_);
  const double n_mean = ejecta(fr, theta).n_ej;  // checks the inputs and applies the range policy
  event.rebound = false;
  event.e = 0.0;
  event.rebound_velocity = {};
  event.ejecta.clear();  // keeps its capacity
  event.energy_limited = false;
  detail::EventSink sink{event};
  draw_any_event(model_->data, {chi_, bond_}, fr, theta, n_mean, g, sink);
}

void Bed::sample(std::size_t n, const double* fr, const double* theta, Generator& g, EventBatch& out) const {
  detail::require_distributions(*model_);
  std::vector<double> n_mean(n);
  ejecta(n, fr, theta, n_mean.data());  // checks every input before anything is drawn
  out.rebound.assign(n, 0);
  out.rebound_vx.assign(n, 0.0);
  out.rebound_vz.assign(n, 0.0);
  out.ejecta_begin.assign(n + 1, 0);
  out.ejecta_vx.clear();
  out.ejecta_vz.clear();
  out.energy_limited.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    detail::BatchSink sink{out, i};
    draw_any_event(model_->data, {chi_, bond_}, fr[i], theta[i], n_mean[i], g, sink);
    out.ejecta_begin[i + 1] = static_cast<std::int64_t>(out.ejecta_vx.size());
  }
}

}  // namespace splash
