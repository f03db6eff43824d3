// The C boundary: every C++ exception becomes a status code and a per-thread message, and every call
// runs under a floating-point guard so that hosts with FP traps enabled never receive a signal.
#include "c_api_support.hpp"

#include <splash/units.hpp>
#include <splash/version.hpp>

#include <algorithm>
#include <cstring>
#include <string>

namespace splash::c_api {
thread_local std::string last_error;
}  // namespace splash::c_api

namespace {

using splash::c_api::guarded;
using splash::c_api::last_error;
using splash::c_api::require;
using splash::c_api::require_count;

int32_t copy_string(const std::string& text, char* buf, int32_t size, int32_t* length) {
  if (length) *length = static_cast<int32_t>(text.size());
  if (size < 0) return SPLASH_ERROR_INVALID_ARGUMENT;
  if (!buf || size == 0) return text.empty() ? SPLASH_OK : SPLASH_ERROR_BUFFER_TOO_SMALL;
  const std::size_t n = std::min<std::size_t>(text.size(), static_cast<std::size_t>(size) - 1);
  std::memcpy(buf, text.data(), n);
  buf[n] = '\0';
  return n < text.size() ? SPLASH_ERROR_BUFFER_TOO_SMALL : SPLASH_OK;
}

/// copy_string for a name: a failure also says why in the error message (splash_last_error's own
/// copy must not, or reading a message in pieces would overwrite it).
int32_t copy_name(const std::string& name, char* buf, int32_t size, int32_t* length) {
  const int32_t status = copy_string(name, buf, size, length);
  if (status == SPLASH_ERROR_INVALID_ARGUMENT) {
    last_error = "size = " + std::to_string(size) + " is invalid: a buffer's size must be >= 0";
  } else if (status == SPLASH_ERROR_BUFFER_TOO_SMALL) {
    last_error = "the buffer of " + std::to_string(size) + " bytes is too small for the name '" + name + "' (" +
                 std::to_string(name.size() + 1) + " bytes with its terminating zero); it holds the name's start";
  }
  return status;
}

splash::RangePolicy to_policy(int32_t policy) {
  switch (policy) {
    case SPLASH_RANGE_ERROR: return splash::RangePolicy::error;
    case SPLASH_RANGE_WARN_ONCE: return splash::RangePolicy::warn_once;
    case SPLASH_RANGE_EXTRAPOLATE: return splash::RangePolicy::extrapolate;
    default:
      throw splash::Error("range_policy = " + std::to_string(policy) +
                          " is invalid: use SPLASH_RANGE_ERROR (0), SPLASH_RANGE_WARN_ONCE (1) or "
                          "SPLASH_RANGE_EXTRAPOLATE (2)");
  }
}

void to_c(const splash::EjectaMean& in, splash_ejecta_result& out) {
  out.n_ej = in.n_ej;
  out.fr_c = in.fr_c;
  out.n0 = in.n0;
  out.fr_star = in.fr_star;
  out.regime = static_cast<int32_t>(in.regime);
  out.reserved = 0;
}

}  // namespace

extern "C" {

const char* splash_version(void) { return SPLASH_VERSION_STRING; }

int32_t splash_last_error(char* buf, int32_t size, int32_t* length) {
  return copy_string(last_error, buf, size, length);
}

int32_t splash_set_warning_handler(splash_warning_handler handler, void* user_data) {
  splash::set_warning_handler(handler, user_data);
  return SPLASH_OK;
}

int32_t splash_report_invalid_argument(const char* message) {
  last_error = message ? message : "invalid argument";
  return SPLASH_ERROR_INVALID_ARGUMENT;
}

int32_t splash_builtin_model_count(int32_t* count) {
  return guarded([&] { require(count, "count") = static_cast<int32_t>(splash::Model::builtin_names().size()); });
}

int32_t splash_builtin_model_name(int32_t index, char* buf, int32_t size, int32_t* length) {
  std::string name;
  const int32_t status = guarded([&] {
    const auto names = splash::Model::builtin_names();
    if (index < 0 || static_cast<std::size_t>(index) >= names.size()) {
      throw splash::Error("index = " + std::to_string(index) + " is invalid: built-in models are numbered 0 to " +
                          std::to_string(names.size() - 1));
    }
    name = names[static_cast<std::size_t>(index)];
  });
  return status == SPLASH_OK ? copy_name(name, buf, size, length) : status;
}

int32_t splash_model_open(const char* name_or_path, int32_t range_policy, splash_model** model) {
  return guarded([&] {
    splash_model*& out = require(model, "model");
    out = nullptr;
    const splash::RangePolicy policy = to_policy(range_policy);
    const bool default_model = !name_or_path || name_or_path[0] == '\0';
    splash::Model m = default_model ? splash::Model::builtin() : splash::Model::load(name_or_path);
    out = new splash_model{m.with_range_policy(policy)};
  });
}

int32_t splash_model_free(splash_model* model) {
  delete model;
  return SPLASH_OK;
}

int32_t splash_model_name(const splash_model* model, char* buf, int32_t size, int32_t* length) {
  std::string name;
  const int32_t status = guarded([&] { name = require(model, "model").model.name(); });
  return status == SPLASH_OK ? copy_name(name, buf, size, length) : status;
}

int32_t splash_rebound_mean(const splash_model* model, double theta, double* e, double* e_z) {
  return guarded([&] {
    const splash::ReboundMean r = require(model, "model").model.rebound(theta);
    if (e) *e = r.e;
    if (e_z) *e_z = r.e_z;
  });
}

int32_t splash_rebound_mean_n(const splash_model* model, int64_t n, const double* theta, double* e, double* e_z) {
  return guarded([&] {
    const splash_model& m = require(model, "model");
    require_count(n);
    if (n == 0) return;
    m.model.rebound(static_cast<std::size_t>(n), &require(theta, "theta"), e, e_z);
  });
}

int32_t splash_ejecta_mean(const splash_model* model, double fr, double theta, double co, double omega,
                           splash_ejecta_result* out) {
  return guarded([&] { to_c(require(model, "model").model.ejecta(fr, theta, co, omega), require(out, "out")); });
}

int32_t splash_ejecta_mean_n(const splash_model* model, int64_t n, const double* fr, const double* theta,
                             const double* co, const double* omega, double* n_ej) {
  return guarded([&] {
    const splash_model& m = require(model, "model");
    require_count(n);
    if (n == 0) return;
    m.model.ejecta(static_cast<std::size_t>(n), &require(fr, "fr"), &require(theta, "theta"), &require(co, "co"),
                   &require(omega, "omega"), &require(n_ej, "n_ej"));
  });
}

int32_t splash_bed_open(const splash_model* model, double co, double omega, splash_bed** bed) {
  return guarded([&] {
    splash_bed*& out = require(bed, "bed");
    out = nullptr;
    out = new splash_bed{require(model, "model").model.bed(co, omega)};
  });
}

int32_t splash_bed_free(splash_bed* bed) {
  delete bed;
  return SPLASH_OK;
}

int32_t splash_bed_threshold(const splash_bed* bed, double* fr_c) {
  return guarded([&] { require(fr_c, "fr_c") = require(bed, "bed").bed.fr_c(); });
}

int32_t splash_model_has_uncertainty_bands(const splash_model* model, int32_t* has) {
  return guarded([&] { require(has, "has") = require(model, "model").model.has_uncertainty_bands() ? 1 : 0; });
}

int32_t splash_uncertainty_bands_at(const splash_model* model, double fr, double theta, double co, double omega,
                                    splash_uncertainty_bands* out) {
  return guarded([&] {
    const splash::UncertaintyBands b = require(model, "model").model.uncertainty_bands(fr, theta, co, omega);
    require(out, "out") = {b.n_ej,         b.e,         b.e_z,         b.n_ej_mean_sd, b.e_mean_sd,
                           b.e_z_mean_sd, b.n_ej_bed_sd, b.e_bed_sd, b.e_z_bed_sd};
  });
}

int32_t splash_bed_ejecta_mean(const splash_bed* bed, double fr, double theta, splash_ejecta_result* out) {
  return guarded([&] { to_c(require(bed, "bed").bed.ejecta(fr, theta), require(out, "out")); });
}

int32_t splash_bed_ejecta_mean_n(const splash_bed* bed, int64_t n, const double* fr, const double* theta,
                                 double* n_ej) {
  return guarded([&] {
    const splash_bed& b = require(bed, "bed");
    require_count(n);
    if (n == 0) return;
    b.bed.ejecta(static_cast<std::size_t>(n), &require(fr, "fr"), &require(theta, "theta"), &require(n_ej, "n_ej"));
  });
}

int32_t splash_bed_rebound_mean(const splash_bed* bed, double fr, double theta, double* e, double* e_z) {
  return guarded([&] {
    const splash::ReboundMean r = require(bed, "bed").bed.rebound(fr, theta);
    if (e) *e = r.e;
    if (e_z) *e_z = r.e_z;
  });
}

int32_t splash_bed_rebound_mean_n(const splash_bed* bed, int64_t n, const double* fr, const double* theta, double* e,
                                  double* e_z) {
  return guarded([&] {
    const splash_bed& b = require(bed, "bed");
    require_count(n);
    if (n == 0) return;
    b.bed.rebound(static_cast<std::size_t>(n), &require(fr, "fr"), &require(theta, "theta"), e, e_z);
  });
}

int32_t splash_froude_number(double speed_m_s, double diameter_m, double gravity_m_s2, double* fr) {
  return guarded([&] { require(fr, "fr") = splash::froude_number(speed_m_s, diameter_m, gravity_m_s2); });
}

int32_t splash_cohesion_number(double surface_tension_n_m, double density_kg_m3, double diameter_m,
                               double gravity_m_s2, double* co) {
  return guarded([&] {
    require(co, "co") = splash::cohesion_number(surface_tension_n_m, density_kg_m3, diameter_m, gravity_m_s2);
  });
}

}  // extern "C"
