// The C boundary of the splash events: generators, batched sampling with a caller's buffers, moments.
#include "c_api_support.hpp"

#include <algorithm>
#include <limits>
#include <string>
#include <vector>

namespace {

using splash::c_api::guarded;
using splash::c_api::require;
using splash::c_api::require_count;

void to_c(const splash::Moment& m, double& mean, double& var) {
  mean = m.mean;
  var = m.variance;
}

void to_c(const splash::EventMoments& m, splash_moments& out) {
  out.rebound_probability = m.rebound_probability;
  to_c(m.e, out.e_mean, out.e_var);
  to_c(m.rebound_angle, out.rebound_angle_mean, out.rebound_angle_var);
  to_c(m.rebound_vx, out.rebound_vx_mean, out.rebound_vx_var);
  to_c(m.rebound_vz, out.rebound_vz_mean, out.rebound_vz_var);
  to_c(m.ejecta_count, out.ejecta_count_mean, out.ejecta_count_var);
  to_c(m.ejection_speed, out.ejection_speed_mean, out.ejection_speed_var);
  to_c(m.ejection_angle, out.ejection_angle_mean, out.ejection_angle_var);
  to_c(m.ejection_vx, out.ejection_vx_mean, out.ejection_vx_var);
  to_c(m.ejection_vz, out.ejection_vz_mean, out.ejection_vz_var);
  out.ejecta_vz_flux = m.ejecta_vz_flux;
  out.energy_ratio = m.energy_ratio;
  out.momentum_in_x = m.momentum_in.x;
  out.momentum_in_z = m.momentum_in.z;
  out.momentum_out_x = m.momentum_out.x;
  out.momentum_out_z = m.momentum_out.z;
}

void to_c(const splash::SplashMeans& m, splash_means& out) {
  out.rebound_probability = m.rebound_probability;
  out.rebound_vx = m.rebound_velocity.x;
  out.rebound_vz = m.rebound_velocity.z;
  out.ejecta_count = m.ejecta_count;
  out.ejecta_vx = m.ejecta_velocity.x;
  out.ejecta_vz = m.ejecta_velocity.z;
  out.rebound_momentum_x = m.rebound_momentum.x;
  out.rebound_momentum_z = m.rebound_momentum.z;
  out.ejecta_momentum_x = m.ejecta_momentum.x;
  out.ejecta_momentum_z = m.ejecta_momentum.z;
  out.rebound_energy = m.rebound_energy;
  out.ejecta_energy = m.ejecta_energy;
  out.impact_momentum_x = m.impact_momentum.x;
  out.impact_momentum_z = m.impact_momentum.z;
  out.impact_energy = m.impact_energy;
}

splash::ImpactSpeeds to_speeds(int32_t family, double a, double b) {
  switch (family) {
    case SPLASH_SPEEDS_LOGNORMAL: return splash::LogNormal{a, b};
    case SPLASH_SPEEDS_TRUNCATED_NORMAL: return splash::TruncatedNormal{a, b, 0.0, std::numeric_limits<double>::infinity()};
    case SPLASH_SPEEDS_EXPONENTIAL: return splash::Exponential{a};
    default:
      throw splash::Error("family = " + std::to_string(family) +
                          " is invalid: use SPLASH_SPEEDS_LOGNORMAL (0), SPLASH_SPEEDS_TRUNCATED_NORMAL (1) or "
                          "SPLASH_SPEEDS_EXPONENTIAL (2)");
  }
}

}  // namespace

extern "C" {

int32_t splash_generator_open(uint64_t seed, splash_generator** generator) {
  return guarded([&] {
    splash_generator*& out = require(generator, "generator");
    out = nullptr;
    out = new splash_generator{splash::Generator(seed)};
  });
}

int32_t splash_generator_free(splash_generator* generator) {
  delete generator;
  return SPLASH_OK;
}

int32_t splash_generator_split(splash_generator* generator, splash_generator** stream) {
  return guarded([&] {
    splash_generator*& out = require(stream, "stream");
    out = nullptr;
    out = new splash_generator{require(generator, "generator").generator.split()};
  });
}

int32_t splash_model_has_distributions(const splash_model* model, int32_t* has) {
  return guarded([&] { require(has, "has") = require(model, "model").model.has_distributions() ? 1 : 0; });
}

int32_t splash_bed_sample_n(const splash_bed* bed, splash_generator* generator, int64_t n, const double* fr,
                            const double* theta, int8_t* rebound, double* rebound_vx, double* rebound_vz,
                            int32_t* ejecta_count, int8_t* energy_limited, int64_t ejecta_capacity, double* ejecta_vx,
                            double* ejecta_vz, int64_t* ejecta_total) {
  return guarded([&]() -> void {
    const splash_bed& b = require(bed, "bed");
    splash::Generator& g = require(generator, "generator").generator;
    int64_t& total = require(ejecta_total, "ejecta_total");
    require_count(n);
    if (ejecta_capacity < 0) {
      throw splash::Error("ejecta_capacity = " + std::to_string(ejecta_capacity) + " is invalid: must be >= 0");
    }
    total = 0;
    if (n == 0) return;
    // Drawn with a copy of the generator into this thread's batch, committed only if the caller's
    // arrays hold the result: a retry with larger arrays gives the same events.
    thread_local splash::EventBatch batch;
    splash::Generator trial = g;
    b.bed.sample(static_cast<std::size_t>(n), &require(fr, "fr"), &require(theta, "theta"), trial, batch);
    total = static_cast<int64_t>(batch.ejecta_vx.size());
    if (total > ejecta_capacity) {
      splash::c_api::last_error = "ejecta_capacity = " + std::to_string(ejecta_capacity) + " is too small: these " +
                                  std::to_string(n) + " events have " + std::to_string(total) + " ejecta";
      throw splash::c_api::BufferTooSmall{};
    }
    require(rebound, "rebound");
    require(rebound_vx, "rebound_vx");
    require(rebound_vz, "rebound_vz");
    require(ejecta_count, "ejecta_count");
    if (total > 0) {
      require(ejecta_vx, "ejecta_vx");
      require(ejecta_vz, "ejecta_vz");
    }
    for (std::size_t i = 0; i < batch.size(); ++i) {
      rebound[i] = static_cast<int8_t>(batch.rebound[i]);
      rebound_vx[i] = batch.rebound_vx[i];
      rebound_vz[i] = batch.rebound_vz[i];
      ejecta_count[i] = static_cast<int32_t>(batch.ejecta_count(i));
      if (energy_limited) energy_limited[i] = static_cast<int8_t>(batch.energy_limited[i]);
    }
    std::copy(batch.ejecta_vx.begin(), batch.ejecta_vx.end(), ejecta_vx);
    std::copy(batch.ejecta_vz.begin(), batch.ejecta_vz.end(), ejecta_vz);
    g = trial;
  });
}

int32_t splash_bed_moments(const splash_bed* bed, double fr, double theta, splash_moments* out) {
  return guarded([&] { to_c(require(bed, "bed").bed.moments(fr, theta), require(out, "out")); });
}

int32_t splash_bed_moments_over(const splash_bed* bed, int32_t family, double a, double b, double theta,
                                splash_moments* out) {
  return guarded([&] { to_c(require(bed, "bed").bed.moments(to_speeds(family, a, b), theta), require(out, "out")); });
}

int32_t splash_bed_means(const splash_bed* bed, double fr, double theta, splash_means* out) {
  return guarded([&] { to_c(require(bed, "bed").bed.means(fr, theta), require(out, "out")); });
}

int32_t splash_bed_means_over(const splash_bed* bed, int32_t family, double a, double b, double theta,
                              splash_means* out) {
  return guarded([&] { to_c(require(bed, "bed").bed.means(to_speeds(family, a, b), theta), require(out, "out")); });
}

int32_t splash_bed_means_n(const splash_bed* bed, int64_t n, const double* fr, const double* theta, splash_means* out) {
  return guarded([&]() -> void {
    const splash_bed& b = require(bed, "bed");
    require_count(n);
    if (n == 0) return;
    std::vector<splash::SplashMeans> means(static_cast<std::size_t>(n));
    b.bed.means(means.size(), &require(fr, "fr"), &require(theta, "theta"), means.data());
    splash_means* o = &require(out, "out");
    for (std::size_t i = 0; i < means.size(); ++i) to_c(means[i], o[i]);
  });
}

int32_t splash_means_table_open(const splash_bed* bed, double fr_min, double fr_max, int64_t fr_points,
                                double theta_min, double theta_max, int64_t theta_points, splash_means_table** table) {
  return guarded([&] {
    splash_means_table*& out = require(table, "table");
    out = nullptr;
    auto points = [](int64_t n, const char* name) {  // 0 and 1 the table refuses itself
      if (n < 0) throw splash::Error(std::string(name) + " = " + std::to_string(n) + " is invalid: must be >= 2");
      return static_cast<std::size_t>(n);
    };
    out = new splash_means_table{splash::MeansTable(require(bed, "bed").bed, fr_min, fr_max, points(fr_points, "fr_points"),
                                                    theta_min, theta_max, points(theta_points, "theta_points"))};
  });
}

int32_t splash_means_table_free(splash_means_table* table) {
  delete table;
  return SPLASH_OK;
}

int32_t splash_means_table_at_n(const splash_means_table* table, int64_t n, const double* fr, const double* theta,
                                splash_means* out) {
  return guarded([&]() -> void {
    const splash::MeansTable& t = require(table, "table").table;
    require_count(n);
    if (n == 0) return;
    std::vector<splash::SplashMeans> means(static_cast<std::size_t>(n));
    t(means.size(), &require(fr, "fr"), &require(theta, "theta"), means.data());
    splash_means* o = &require(out, "out");
    for (std::size_t i = 0; i < means.size(); ++i) to_c(means[i], o[i]);
  });
}

}  // extern "C"
