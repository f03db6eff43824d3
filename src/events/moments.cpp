// Moments of the splash event (Bed::moments): closed forms where the families have them (the count,
// the log-normal speed, e's truncated normal), Gauss-Legendre quadrature (Boost.Math's nodes) where they
// do not (the truncated angles, the speed-angle correlation, the ejecta's rise cut, rise_cut.hpp, an
// average over impact speeds).
//
// Each impact's moments are first gathered as raw moments E[X], E[X^2] with the weight that averages
// them over impacts: the rebound probability for rebound quantities, the mean ejecta count for
// quantities per ejected grain.
#include <splash/model.hpp>

#include "event_laws.hpp"
#include "family_kinds.hpp"
#include "impact_raw.hpp"
#include "model/model_impl.hpp"
#include "rise_cut.hpp"
#include "validate.hpp"

#include <cmath>
#include <vector>

namespace splash {
namespace {

using detail::AngleRaw;
using detail::ImpactRaw;
using detail::integrate;
using detail::Raw;

// Panels of 20 Gauss-Legendre nodes: over an angle's window, and over each piece of an impact-speed
// distribution (either side of Fr_c). With rise_cut.hpp's two over z, every moment of the shipped
// models is within 4.7e-8 (one impact) and 3.6e-8 (over speeds) of 16, 8 and 16 panels; two over the
// speeds would be 6e-6 off (docs/performance.md).
constexpr int angle_panels = 1;
constexpr int speed_panels = 4;

/// An angle's normal(mu, sd) truncated to (0, pi), restricted to the window where it rises: its raw
/// moments there, and `share`, the window's part of the truncated normal (closed form). The quadrature
/// spans the normal's mass within 9 sd, which holds all but 2e-19.
AngleRaw angle_in_window(double mu, double sd, detail::RiseWindow window, double& share) {
  AngleRaw r;
  share = detail::window_share(mu, sd, window);
  if (!(share > 0.0)) return r;
  const double lo = std::fmax(window.lo, mu - 9.0 * sd), hi = std::fmin(window.hi, mu + 9.0 * sd);
  if (lo >= hi) {  // all of the mass beyond one end: the truncated normal sits on that end
    const double a = mu <= window.lo ? window.lo : window.hi;
    r.angle = {a, a * a};
    r.cos = {std::cos(a), std::cos(a) * std::cos(a)};
    r.sin = {std::sin(a), std::sin(a) * std::sin(a)};
    return r;
  }
  double mass = 0.0;
  integrate(lo, hi, angle_panels, [&](double a, double w) {
    const double z = (a - mu) / sd;
    const double density = w * std::exp(-0.5 * z * z);
    const double c = std::cos(a), s = std::sin(a);
    mass += density;
    r.angle.add({a, a * a}, density);
    r.cos.add({c, c * c}, density);
    r.sin.add({s, s * s}, density);
  });
  r.angle.scale(1.0 / mass);
  r.cos.scale(1.0 / mass);
  r.sin.scale(1.0 / mass);
  return r;
}

/// Raw moments of a rise-cut pair (rise_cut.hpp: a magnitude x(z), an angle correlated with z) over
/// the draws that rise: of x, the angle, x cos(angle) and x sin(angle).
struct PairRaw {
  Raw x, x_cos, x_sin;
  AngleRaw angle;
};

template <typename X>
PairRaw rising_pair_raw(const detail::RisingPair& p, X&& x_of) {
  PairRaw r;
  const double sd = p.angle_sd_given_z();
  double mass = 0.0;
  detail::for_each_z_node(p.z_lo, p.z_hi, p.z_cut, [&](double z, double w) {
    const double x = x_of(z);
    double share = 0.0;
    const AngleRaw a = angle_in_window(p.angle_centre_given(z), sd, detail::rise_window(x, p.min_vz), share);
    const double density = w * share;
    if (!(density > 0.0)) return;
    mass += density;
    r.x.add({x, x * x}, density);
    r.angle.add(a, density);
    r.x_cos.add({x * a.cos.m1, x * x * a.cos.m2}, density);
    r.x_sin.add({x * a.sin.m1, x * x * a.sin.m2}, density);
  });
  if (mass > 0.0) {
    for (Raw* q : {&r.x, &r.x_cos, &r.x_sin, &r.angle.angle, &r.angle.cos, &r.angle.sin}) q->scale(1.0 / mass);
  }
  return r;
}

/// Raw moments of one impact with Fr > 0 under this project's families (EventLaws).
ImpactRaw splash_impact_raw(const detail::ModelData& model, const detail::BedCovariates& bed, double fr, double theta,
                            double n_mean) {
  ImpactRaw r;
  const EventLaws& laws = *model.event_laws();
  const detail::ImpactCentres c = detail::impact_centres(model, fr, theta, bed);

  // Rebound: e = e_mean + e_sd z on [0, 1] (its moments closed forms), its angle correlated with z (a
  // pair without a cut).
  r.probability = c.rebound_probability;
  r.e = {c.e.m1, c.e.m2};
  if (c.e_sd > 0.0) {
    const detail::RisingPair pair{-c.e_mean / c.e_sd, (1.0 - c.e_mean) / c.e_sd, -HUGE_VAL, c.rebound_angle,
                                  c.rebound_angle_sd, laws.e_angle_correlation, 0.0};
    const PairRaw reb = rising_pair_raw(pair, [&](double z) { return c.e_mean + c.e_sd * z; });
    r.rebound_angle = reb.angle;
    r.rebound_vx = reb.x_cos;
    r.rebound_vz = reb.x_sin;
  } else {  // e fixed: the angle is its own truncated normal
    double share = 0.0;
    r.rebound_angle = angle_in_window(c.rebound_angle, c.rebound_angle_sd, detail::RiseWindow{0.0, detail::pi_hi}, share);
    r.rebound_vx = {c.e_mean * r.rebound_angle.cos.m1, r.e.m2 * r.rebound_angle.cos.m2};
    r.rebound_vz = {c.e_mean * r.rebound_angle.sin.m1, r.e.m2 * r.rebound_angle.sin.m2};
  }
  r.rebound_vx.m1 *= fr;
  r.rebound_vx.m2 *= fr * fr;
  r.rebound_vz.m1 *= fr;
  r.rebound_vz.m2 *= fr * fr;

  // Count: given the event's energy left in the bed (1 - e^2, or 1 without a rebound) its mean is
  // lambda = N_ej (1 - e^2) / E[1 - e^2]; E[N^2] = E[lambda] + E[lambda^2] (1 + 1/k for the negative
  // binomial).
  const double p = c.rebound_probability;
  const double left2 = p * (1.0 - 2.0 * c.e.m2 + c.e.m4) + (1.0 - p);  // E[(1 - e^2)^2]
  const double lambda2 = c.energy_left_mean > 0.0 ? n_mean * n_mean * left2 / (c.energy_left_mean * c.energy_left_mean)
                                                  : n_mean * n_mean;
  const double dispersion = laws.count == CountFamily::negative_binomial ? 1.0 + 1.0 / laws.count_shape : 1.0;
  r.count = {n_mean, n_mean + lambda2 * dispersion};
  r.count_mean = n_mean;

  // An ejectum that rises: ln(speed) = mu + sigma z, the angle correlated with z (event.hpp). Without
  // the cut its speed moments are the log-normal's closed forms.
  const double sigma = laws.ln_speed_sd;
  const PairRaw ej = rising_pair_raw(
      detail::ejectum_pair(c.ln_speed, sigma, c.ejection_angle, c.ejection_angle_sd, laws.speed_angle_correlation,
                           model.min_ejecta_vz),
      [&](double z) { return std::exp(c.ln_speed + sigma * z); });
  r.speed = model.min_ejecta_vz > 0.0 ? ej.x
                         : Raw{std::exp(c.ln_speed + 0.5 * sigma * sigma), std::exp(2.0 * c.ln_speed + 2.0 * sigma * sigma)};
  r.ejection_angle = ej.angle;
  r.ejection_vx = ej.x_cos;
  r.ejection_vz = ej.x_sin;

  r.energy_out = r.probability * fr * fr * r.e.m2 + n_mean * r.speed.m2;
  r.momentum_out_x = r.probability * r.rebound_vx.m1 + n_mean * r.ejection_vx.m1;
  r.momentum_out_z = r.probability * r.rebound_vz.m1 + n_mean * r.ejection_vz.m1;
  return r;
}

/// Raw moments of one impact (Fr >= 0) under the model's families, with the impact's own.
ImpactRaw impact_raw(const detail::ModelData& model, const detail::BedCovariates& bed, double fr, double theta, double n_mean) {
  ImpactRaw r;
  if (fr > 0.0) {
    r = detail::visit_family_kind(model, [&](const auto& kind) { return kind.raw(bed, fr, theta, n_mean); });
  }
  r.fr_cos = fr * std::cos(theta);
  r.fr_sin = fr * std::sin(theta);
  r.energy_in = fr * fr;
  return r;
}

}  // namespace

namespace detail {

/// Accumulates impacts with weights (a quadrature over impact speeds), then gives their moments.
struct ImpactAverage {
  double weight = 0.0, probability = 0.0, count_mean = 0.0;
  ImpactRaw sum;
  void add(const ImpactRaw& r, double w) {
    weight += w;
    const double wp = w * r.probability, wn = w * r.count_mean;
    probability += wp;
    count_mean += wn;
    sum.e.add(r.e, wp);
    sum.rebound_angle.add(r.rebound_angle, wp);
    sum.rebound_vx.add(r.rebound_vx, wp);
    sum.rebound_vz.add(r.rebound_vz, wp);
    sum.count.add(r.count, w);
    sum.speed.add(r.speed, wn);
    sum.ejection_angle.add(r.ejection_angle, wn);
    sum.ejection_vx.add(r.ejection_vx, wn);
    sum.ejection_vz.add(r.ejection_vz, wn);
    sum.fr_cos += w * r.fr_cos;
    sum.fr_sin += w * r.fr_sin;
    sum.energy_in += w * r.energy_in;
    sum.energy_out += w * r.energy_out;
    sum.momentum_out_x += w * r.momentum_out_x;
    sum.momentum_out_z += w * r.momentum_out_z;
  }
  EventMoments moments() const {
    auto per = [](Raw r, double total) {
      if (total > 0.0) r.scale(1.0 / total);
      return r.moment();
    };
    EventMoments m;
    m.rebound_probability = probability / weight;
    m.e = per(sum.e, probability);
    m.rebound_angle = per(sum.rebound_angle.angle, probability);
    m.rebound_vx = per(sum.rebound_vx, probability);
    m.rebound_vz = per(sum.rebound_vz, probability);
    m.ejecta_count = per(sum.count, weight);
    m.ejection_speed = per(sum.speed, count_mean);
    m.ejection_angle = per(sum.ejection_angle.angle, count_mean);
    m.ejection_vx = per(sum.ejection_vx, count_mean);
    m.ejection_vz = per(sum.ejection_vz, count_mean);
    m.ejecta_vz_flux = m.ejecta_count.mean * m.ejection_vz.mean;
    m.energy_ratio = sum.energy_in > 0.0 ? sum.energy_out / sum.energy_in : 0.0;
    m.momentum_in = {sum.fr_cos / weight, -sum.fr_sin / weight};
    m.momentum_out = {sum.momentum_out_x / weight, sum.momentum_out_z / weight};
    require_finite(m);
    return m;
  }

  SplashMeans means() const {
    SplashMeans m;
    auto per = [](double x, double total) { return total > 0.0 ? x / total : 0.0; };
    m.rebound_probability = probability / weight;
    m.rebound_velocity = {per(sum.rebound_vx.m1, probability), per(sum.rebound_vz.m1, probability)};
    m.ejecta_count = sum.count.m1 / weight;
    m.ejecta_velocity = {per(sum.ejection_vx.m1, count_mean), per(sum.ejection_vz.m1, count_mean)};
    m.rebound_momentum = {sum.rebound_vx.m1 / weight, sum.rebound_vz.m1 / weight};
    m.ejecta_momentum = {sum.ejection_vx.m1 / weight, sum.ejection_vz.m1 / weight};
    // |v|^2 = v_x^2 + v_z^2 of the rebound (e Fr times a direction), and the ejecta's E[speed^2].
    m.rebound_energy = 0.5 * (sum.rebound_vx.m2 + sum.rebound_vz.m2) / weight;
    m.ejecta_energy = 0.5 * sum.speed.m2 / weight;
    m.impact_momentum = {sum.fr_cos / weight, -sum.fr_sin / weight};
    m.impact_energy = 0.5 * sum.energy_in / weight;
    bool finite = true;
    for (double x : {m.rebound_probability, m.rebound_velocity.x, m.rebound_velocity.z, m.ejecta_count, m.ejecta_velocity.x,
                     m.ejecta_velocity.z, m.rebound_energy, m.ejecta_energy}) {
      finite = finite && std::isfinite(x);
    }
    if (!finite) throw_overflow();
    return m;
  }

  /// Inputs within their bounds give finite moments for every fitted model; a model file's values
  /// far beyond any fit (a mean ln speed of 700) may not, and that is an error, not a result.
  static void require_finite(const EventMoments& m) {
    const Moment moments[] = {m.e, m.rebound_angle, m.rebound_vx, m.rebound_vz, m.ejecta_count, m.ejection_speed,
                              m.ejection_angle, m.ejection_vx, m.ejection_vz};
    bool finite = std::isfinite(m.rebound_probability) && std::isfinite(m.ejecta_vz_flux) &&
                  std::isfinite(m.energy_ratio) && std::isfinite(m.momentum_out.x) && std::isfinite(m.momentum_out.z);
    for (const Moment& q : moments) finite = finite && std::isfinite(q.mean) && std::isfinite(q.variance);
    if (!finite) throw_overflow();
  }

  [[noreturn]] static void throw_overflow() {
    throw Error("the event's moments overflow at this impact: the model's [distributions] values lie far "
                "beyond what a fit gives (docs/model-format.md gives their bounds)");
  }
};

}  // namespace detail

namespace {

using Average = detail::ImpactAverage;

/// An impact-speed family in the variable where its density is smooth and falls fast: Fr = fr_of(x)
/// for x in [lo, hi], with density proportional to density(x) (a normal's z, an exponential's t). In
/// u = F(Fr), the variable this replaced, the quantile's tail made the integrand grow without bound at
/// u = 1 and Gauss-Legendre converge slowly: the count's variance over an exponential was 0.3 % off.
struct SpeedVariable {
  enum class Kind { log_normal, normal, exponential } kind;
  double a, b;    // Fr = exp(a + b x), a + b x, or b x
  double lo, hi;  // all but some 1e-19 of the mass
  double x_ref;   // where the density is largest on [lo, hi]: taken relative to it there (no underflow)
  double fr_of(double x) const {
    return kind == Kind::log_normal ? std::exp(a + b * x) : (kind == Kind::normal ? a + b * x : b * x);
  }
  double x_of(double fr) const {
    return kind == Kind::log_normal ? (std::log(fr) - a) / b : (kind == Kind::normal ? (fr - a) / b : fr / b);
  }
  double density(double x) const {
    return kind == Kind::exponential ? std::exp(x_ref - x) : std::exp(0.5 * (x_ref * x_ref - x * x));
  }
};

/// A standard normal's z restricted to [z_lo, z_hi]: the part that holds all but some exp(-44) = 8e-20
/// of its mass there (within 9.4 of 0, or, for a range beyond 0, from its near end to where the density
/// has fallen by exp(-44)).
SpeedVariable normal_variable(SpeedVariable::Kind kind, double a, double b, double z_lo, double z_hi) {
  constexpr double tail = 44.0, reach = 9.380831519646859;  // reach = sqrt(2 tail)
  double lo = std::fmax(z_lo, -reach), hi = std::fmin(z_hi, reach);
  if (z_lo >= 0.0) {  // z^2 / 2 - z_lo^2 / 2 reaches the tail at sqrt(z_lo^2 + 2 tail)
    lo = z_lo;
    hi = std::fmin(z_hi, std::sqrt(z_lo * z_lo + 2.0 * tail));
  } else if (z_hi <= 0.0) {
    hi = z_hi;
    lo = std::fmax(z_lo, -std::sqrt(z_hi * z_hi + 2.0 * tail));
  }
  const double x_ref = lo > 0.0 ? lo : (hi < 0.0 ? hi : 0.0);
  return {kind, a, b, lo, hi, x_ref};
}

SpeedVariable speed_variable(const LogNormal& d) {
  return normal_variable(SpeedVariable::Kind::log_normal, d.mu, d.sigma, -HUGE_VAL, HUGE_VAL);
}
SpeedVariable speed_variable(const TruncatedNormal& d) {
  return normal_variable(SpeedVariable::Kind::normal, d.mu, d.sigma, (d.lo - d.mu) / d.sigma, (d.hi - d.mu) / d.sigma);
}
SpeedVariable speed_variable(const Exponential& d) {
  return {SpeedVariable::Kind::exponential, 0.0, d.mean, 0.0, 44.0 + 2.0 * std::log(44.0), 0.0};  // t^2 e^-t < 1e-19
}

}  // namespace

detail::ImpactRaw detail::SplashKind::raw(const BedCovariates& bed, double fr, double theta, double n_mean) const {
  return splash_impact_raw(model, bed, fr, theta, n_mean);
}

detail::ImpactAverage Bed::impact_average(double fr, double theta, double n_mean) const {
  Average average;
  average.add(impact_raw(model_->data, {chi_, bond_}, fr, theta, n_mean), 1.0);
  return average;
}

detail::ImpactAverage Bed::speeds_average(const ImpactSpeeds& fr, double theta) const {
  detail::require_distributions(*model_);
  Model(model_).rebound(theta);  // checks the angle and applies the range policy to it
  if (const auto* t = std::get_if<TruncatedNormal>(&fr); t && !(t->lo >= 0.0)) {
    detail::throw_invalid("TruncatedNormal.lo", -1, t->lo, "impact Froude numbers must be >= 0");
  }
  std::visit([](const auto& d) { cdf(d, 0.0); }, fr);  // checks the family's parameters, naming the bad one
  const SpeedVariable x = std::visit([](const auto& d) { return speed_variable(d); }, fr);
  // Beyond the largest Fr the laws take, an impact's event has no bound (validate.hpp): a family with
  // more than a negligible share of its impacts there is refused, not integrated.
  const double beyond = 1.0 - std::visit([](const auto& d) { return cdf(d, detail::max_froude); }, fr);
  if (!(beyond <= 1e-9)) {
    throw Error("the impact speeds' distribution puts " + detail::format_number(beyond) +
                " of its impacts above Fr = 1e4, the largest impact Froude number the laws take: narrow it");
  }
  // Cut at the threshold at this angle, where a hinge has its kink, so that each piece is smooth and
  // Gauss-Legendre converges fast.
  const double e = detail::restitution(model_->data.rebound, detail::sin_impact_angle(theta));
  const double fr_c = detail::threshold_on_bed(model_->data.ejecta, factors_.fr_c_factor, e).threshold;
  const double x_c = fr_c > 0.0 && fr_c < HUGE_VAL ? x.x_of(fr_c) : -HUGE_VAL;
  Average average;
  for (const auto& [a, b] : {std::pair{x.lo, std::fmin(x_c, x.hi)}, std::pair{std::fmax(x_c, x.lo), x.hi}}) {
    if (!(b > a)) continue;
    integrate(a, b, speed_panels, [&](double xi, double w) {
      const double f = x.fr_of(xi);
      // The tails of the speed distribution may leave the calibrated range: not an input error.
      const double n_mean = detail::evaluate_ejecta(model_->data, factors_, f, theta).n_ej;
      average.add(impact_raw(model_->data, {chi_, bond_}, f, theta, n_mean), w * x.density(xi));
    });
  }
  return average;
}

EventMoments Bed::moments(double fr, double theta) const {
  detail::require_distributions(*model_);
  // ejecta() checks the inputs and applies the range policy.
  return impact_average(fr, theta, ejecta(fr, theta).n_ej).moments();
}

EventMoments Bed::moments(const ImpactSpeeds& fr, double theta) const { return speeds_average(fr, theta).moments(); }

SplashMeans Bed::means(double fr, double theta) const {
  detail::require_distributions(*model_);
  return impact_average(fr, theta, ejecta(fr, theta).n_ej).means();
}

SplashMeans Bed::means(const ImpactSpeeds& fr, double theta) const { return speeds_average(fr, theta).means(); }

void Bed::means(std::size_t n, const double* fr, const double* theta, SplashMeans* out) const {
  detail::require_distributions(*model_);
  std::vector<double> n_mean(n);
  ejecta(n, fr, theta, n_mean.data());  // checks every element, naming a bad one's index, before any is written
  for (std::size_t i = 0; i < n; ++i) out[i] = impact_average(fr[i], theta[i], n_mean[i]).means();
}

}  // namespace splash
