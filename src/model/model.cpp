// Model and Bed: loading, the calibrated-range policy, and the evaluators (scalar and batched).
#include <splash/model.hpp>

#include "elementary.hpp"
#include "laws/law_kernels.hpp"
#include "model_impl.hpp"
#include "validate.hpp"
#include "warning_sink.hpp"

#include <cmath>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>

namespace splash {
namespace {

using detail::evaluate_ejecta;
using detail::ModelData;

std::shared_ptr<const Model::Impl> make_impl(ModelData data) {
  auto impl = std::make_shared<Model::Impl>();
  impl->data = std::move(data);
  return impl;
}

// ---- calibrated range ------------------------------------------------------------------------------

enum class Variable { fr, theta, co, omega };

const char* variable_name(Variable v) {
  switch (v) {
    case Variable::fr: return "Fr";
    case Variable::theta: return "theta";
    case Variable::co: return "Co";
    case Variable::omega: return "Omega";
  }
  return "?";
}

const Interval& interval_of(const CalibratedRange& range, Variable v) {
  switch (v) {
    case Variable::fr: return range.fr;
    case Variable::theta: return range.theta;
    case Variable::co: return range.co;
    case Variable::omega: return range.omega;
  }
  return range.fr;
}

std::atomic<bool>& warned_flag(detail::RangeWarnings& warned, Variable v) {
  switch (v) {
    case Variable::fr: return warned.fr;
    case Variable::theta: return warned.theta;
    case Variable::co: return warned.co;
    case Variable::omega: return warned.omega;
  }
  return warned.fr;
}

/// Applies the model's policy to one out-of-range value.
void out_of_range(const Model::Impl& impl, Variable v, double value, std::ptrdiff_t index) {
  if (impl.policy == RangePolicy::extrapolate) return;
  const Interval& iv = interval_of(impl.data.range, v);
  const bool is_angle = v == Variable::theta;
  const double scale = is_angle ? 90.0 / detail::half_pi : 1.0;
  const char* unit = is_angle ? " deg" : "";
  const std::string text = detail::argument_name(variable_name(v), index) + " = " +
                           detail::format_number(value * scale) + unit + " is outside the calibrated range [" +
                           detail::format_number(iv.lo * scale) + ", " + detail::format_number(iv.hi * scale) +
                           "]" + unit + " of model '" + impl.data.name + "'";
  if (impl.policy == RangePolicy::error) {
    throw OutOfRangeError(text + " (range policy 'error'; choose 'warn_once' or 'extrapolate' to evaluate anyway)");
  }
  if (!warned_flag(*impl.warned, v).exchange(true)) {
    detail::emit_warning(text + "; extrapolating (said once per model and variable)");
  }
}

/// An angle converted from the range's degrees may differ from the caller's by an ulp.
constexpr double angle_slack = 1e-12;

bool in_range(const CalibratedRange& range, Variable v, double value) {
  const Interval& iv = interval_of(range, v);
  const double slack = v == Variable::theta ? angle_slack : 0.0;
  return Interval{iv.lo - slack, iv.hi + slack}.contains(value);
}

void check_range(const Model::Impl& impl, Variable v, double value, std::ptrdiff_t index = -1) {
  if (!in_range(impl.data.range, v, value)) out_of_range(impl, v, value, index);
}

CohesionFactors bed_factors(const Model::Impl& impl, double co, double omega) {
  if (!impl.data.cohesion) return {};
  return detail::cohesion(*impl.data.cohesion, co, omega);
}

struct BedLoopResult {
  int invalid;  ///< some input is not a valid Fr or angle
  int outside;  ///< some input is outside the calibrated range
};

/// The hot loop of Bed::ejecta, for the paper's hinge (Eq. 10). One pass without branches over local copies of the parameters (so the
/// compiler need not assume n_ej aliases them); validity and range flags are accumulated and the
/// caller looks up the offending element afterwards. It vectorises, and is cloned for AVX2 and
/// AVX-512 with the best chosen at load time; contraction into FMA is off (CMakeLists.txt), so every
/// clone gives the same bits as the scalar path. docs/performance.md has its rate.
__attribute__((target_clones("avx512f", "avx2", "default")))
BedLoopResult bed_loop(const ModelData& data, double n0_factor, double fr_c, std::size_t n, const double* fr,
                       const double* theta, double* n_ej) {
  const ReboundLaw rebound = data.rebound;
  const EjectaLaw ejecta = data.ejecta;
  const Interval fr_range = data.range.fr;
  const double theta_lo = data.range.theta.lo - angle_slack;
  const double theta_hi = data.range.theta.hi + angle_slack;
  int invalid = 0;
  int outside = 0;
#pragma omp simd reduction(| : invalid, outside)
  for (std::size_t i = 0; i < n; ++i) {
    const double f = fr[i];
    const double t = theta[i];
    invalid |= !detail::valid_froude(f) | !detail::valid_angle(t);
    outside |= (f < fr_range.lo) | (f > fr_range.hi) | (t < theta_lo) | (t > theta_hi);
    const double e = detail::restitution(rebound, detail::sin_impact_angle(t));
    n_ej[i] = detail::linear_ejecta(detail::slope_cohesionless(ejecta, e) * n0_factor, f, fr_c);
  }
  return {invalid, outside};
}

/// The bed's cohesion factors, after checking (Co, Omega) and applying the range policy.
CohesionFactors checked_bed_factors(const Model::Impl& impl, double co, double omega) {
  detail::check_cohesion(co);
  detail::check_liquid(omega);
  check_range(impl, Variable::co, co);
  check_range(impl, Variable::omega, omega);
  return bed_factors(impl, co, omega);
}

/// One impact on a bed, after checking (Fr, theta) and applying the range policy.
EjectaMean checked_ejecta(const Model::Impl& impl, const CohesionFactors& factors, double fr, double theta) {
  detail::check_froude(fr);
  detail::check_angle(theta);
  check_range(impl, Variable::fr, fr);
  check_range(impl, Variable::theta, theta);
  return evaluate_ejecta(impl.data, factors, fr, theta);
}

/// Cache of parsed built-in models: parsed on first use, then shared.
const Model* find_builtin(std::string_view name) {
  static std::mutex mutex;
  static std::map<std::string, Model, std::less<>> cache;
  std::lock_guard lock(mutex);
  if (auto it = cache.find(name); it != cache.end()) return &it->second;
  for (std::size_t i = 0; i < detail::builtin_model_count; ++i) {
    const auto& b = detail::builtin_model_texts[i];
    if (name == b.name) {
      ModelData data = detail::parse_model(b.text, std::string("builtin:") + b.file);
      data.origin = std::string("builtin:") + b.name;
      return &cache.emplace(std::string(name), Model(make_impl(std::move(data)))).first->second;
    }
  }
  return nullptr;
}

}  // namespace

// ---- loading ---------------------------------------------------------------------------------------

Model::Model(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}

Model Model::builtin() { return builtin("ralaiarisoa2022"); }

Model Model::builtin(std::string_view name) {
  if (const Model* m = find_builtin(name)) return *m;
  std::string list;
  for (const auto& n : builtin_names()) list += (list.empty() ? "" : ", ") + n;
  throw UnknownModelError("model '" + std::string(name) + "' is not built in (built-in models: " + list +
              "; give a path to load a model file)");
}

std::vector<std::string> Model::builtin_names() {
  std::vector<std::string> names;
  for (std::size_t i = 0; i < detail::builtin_model_count; ++i) names.emplace_back(detail::builtin_model_texts[i].name);
  return names;
}

Model Model::from_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ModelFileError(path, 0, "", "cannot open the model file");
  std::ostringstream text;
  text << in.rdbuf();
  return from_toml(text.str(), path);
}

Model Model::from_toml(std::string_view text, const std::string& origin) {
  return Model(make_impl(detail::parse_model(text, origin)));
}

Model Model::load(std::string_view name_or_path) {
  const bool is_path = name_or_path.find('/') != std::string_view::npos ||
                       (name_or_path.size() > 5 && name_or_path.substr(name_or_path.size() - 5) == ".toml");
  return is_path ? from_file(std::string(name_or_path)) : builtin(name_or_path);
}

Model Model::with_range_policy(RangePolicy policy) const {
  auto impl = std::make_shared<Impl>();
  impl->data = impl_->data;
  impl->policy = policy;
  return Model(std::move(impl));
}

RangePolicy Model::range_policy() const noexcept { return impl_->policy; }
const std::string& Model::name() const noexcept { return impl_->data.name; }
const std::string& Model::description() const noexcept { return impl_->data.description; }
const std::string& Model::origin() const noexcept { return impl_->data.origin; }
const ModelSource& Model::source() const noexcept { return impl_->data.source; }
const CalibratedRange& Model::range() const noexcept { return impl_->data.range; }
const ReboundLaw& Model::rebound_law() const noexcept { return impl_->data.rebound; }
const EjectaLaw& Model::ejecta_law() const noexcept { return impl_->data.ejecta; }
std::optional<CohesionLaw> Model::cohesion_law() const { return impl_->data.cohesion; }
const EventLaws* Model::event_laws() const noexcept {
  return impl_->data.event_laws();
}
const ComsaltLaws* Model::comsalt_laws() const noexcept { return impl_->data.comsalt_laws(); }
bool Model::has_distributions() const noexcept { return impl_->data.has_distributions(); }

std::optional<double> Model::uncertainty(std::string_view key) const {
  for (const auto& [k, v] : impl_->data.uncertainties) {
    if (k == key) return v;
  }
  return std::nullopt;
}

// ---- rebound ---------------------------------------------------------------------------------------

ReboundMean Model::rebound(double theta) const {
  detail::check_angle(theta);
  check_range(*impl_, Variable::theta, theta);
  const double s = detail::sin_impact_angle(theta);
  return {detail::restitution(impl_->data.rebound, s), detail::vertical_restitution(impl_->data.rebound, s)};
}

void Model::rebound(std::size_t n, const double* theta, double* e, double* e_z) const {
  for (std::size_t i = 0; i < n; ++i) {
    detail::check_angle(theta[i], "theta", static_cast<std::ptrdiff_t>(i));
    check_range(*impl_, Variable::theta, theta[i], static_cast<std::ptrdiff_t>(i));
    const double s = detail::sin_impact_angle(theta[i]);
    if (e) e[i] = detail::restitution(impl_->data.rebound, s);
    if (e_z) e_z[i] = detail::vertical_restitution(impl_->data.rebound, s);
  }
}

// ---- ejecta, bed changing at every impact -----------------------------------------------------------

EjectaMean Model::ejecta(double fr, double theta, double co, double omega) const {
  // The checks and formulas of bed() and Bed::ejecta(), without building a Bed (and copying the
  // model's shared pointer) for a single impact.
  const CohesionFactors f = checked_bed_factors(*impl_, co, omega);
  return checked_ejecta(*impl_, f, fr, theta);
}

void Model::ejecta(std::size_t n, const double* fr, const double* theta, const double* co, const double* omega,
                   double* n_ej) const {
  const Impl& impl = *impl_;
  for (std::size_t i = 0; i < n; ++i) {
    const auto index = static_cast<std::ptrdiff_t>(i);
    detail::check_froude(fr[i], "Fr", index);
    detail::check_angle(theta[i], "theta", index);
    detail::check_cohesion(co[i], "Co", index);
    detail::check_liquid(omega[i], "Omega", index);
    check_range(impl, Variable::fr, fr[i], index);
    check_range(impl, Variable::theta, theta[i], index);
    check_range(impl, Variable::co, co[i], index);
    check_range(impl, Variable::omega, omega[i], index);
    const CohesionFactors f = bed_factors(impl, co[i], omega[i]);
    n_ej[i] = evaluate_ejecta(impl.data, f, fr[i], theta[i]).n_ej;
  }
}

// ---- ejecta on one bed -----------------------------------------------------------------------------

Bed Model::bed(double co, double omega) const {
  const CohesionFactors f = checked_bed_factors(*impl_, co, omega);
  return Bed(impl_, co, omega, f, impl_->data.ejecta.fr_c0 * f.fr_c_factor);
}

Bed::Bed(std::shared_ptr<const Model::Impl> model, double co, double omega, CohesionFactors factors, double fr_c)
    : model_(std::move(model)),
      co_(co),
      omega_(omega),
      factors_(factors),
      fr_c_(fr_c),
      chi_(cohesion_covariate(co, omega)),
      bond_(model_->data.cohesion ? detail::bond_covariate(co, omega, model_->data.cohesion->omega0) : 0.0) {}

ReboundMean Bed::rebound(double fr, double theta) const {
  detail::check_froude(fr);
  detail::check_angle(theta);
  check_range(*model_, Variable::fr, fr);
  check_range(*model_, Variable::theta, theta);
  const double s = detail::sin_impact_angle(theta);
  const ReboundLaw& law = model_->data.rebound;
  return {detail::restitution_bonded(law, s, fr, bond_), detail::vertical_restitution_bonded(law, s, fr, bond_)};
}

void Bed::rebound(std::size_t n, const double* fr, const double* theta, double* e, double* e_z) const {
  const ReboundLaw& law = model_->data.rebound;
  for (std::size_t i = 0; i < n; ++i) {
    const auto index = static_cast<std::ptrdiff_t>(i);
    detail::check_froude(fr[i], "Fr", index);
    detail::check_angle(theta[i], "theta", index);
    check_range(*model_, Variable::fr, fr[i], index);
    check_range(*model_, Variable::theta, theta[i], index);
    const double s = detail::sin_impact_angle(theta[i]);
    if (e) e[i] = detail::restitution_bonded(law, s, fr[i], bond_);
    if (e_z) e_z[i] = detail::vertical_restitution_bonded(law, s, fr[i], bond_);
  }
}

EjectaMean Bed::ejecta(double fr, double theta) const { return checked_ejecta(*model_, factors_, fr, theta); }

void Bed::ejecta(std::size_t n, const double* fr, const double* theta, double* n_ej) const {
  const Model::Impl& impl = *model_;
  const BedLoopResult flags = bed_loop(impl.data, factors_.n0_factor, fr_c_, n, fr, theta, n_ej);
  if (flags.invalid) {
    for (std::size_t i = 0; i < n; ++i) {
      detail::check_froude(fr[i], "Fr", static_cast<std::ptrdiff_t>(i));
      detail::check_angle(theta[i], "theta", static_cast<std::ptrdiff_t>(i));
    }
  }
  if (flags.outside && impl.policy != RangePolicy::extrapolate) {
    for (std::size_t i = 0; i < n; ++i) {
      check_range(impl, Variable::fr, fr[i], static_cast<std::ptrdiff_t>(i));
      check_range(impl, Variable::theta, theta[i], static_cast<std::ptrdiff_t>(i));
    }
  }
  // A smooth onset or an angle-dependent threshold takes logarithms and powers that libm computes a
  // call at a time: the vectorised pass above gave the validity and range flags, and this one the counts.
  if (!detail::is_hinge(impl.data.ejecta)) {
    for (std::size_t i = 0; i < n; ++i) n_ej[i] = evaluate_ejecta(impl.data, factors_, fr[i], theta[i]).n_ej;
  }
}

}  // namespace splash
