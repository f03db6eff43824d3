/* C API of the splash runtime library (C99 and later; usable from Fortran through iso_c_binding).
 *
 * Conventions
 *  - Every function returns a status: SPLASH_OK (0) or an error code below. On error, outputs are
 *    left unspecified and splash_last_error() gives a message for this thread: it names the argument,
 *    its value and the valid range, or the file, line and key of a broken model file.
 *  - Handles are opaque pointers; a model and the beds made from it are independent objects (a bed
 *    keeps what it needs of its model), each freed by its own function. A handle may be used from many
 *    threads at once: all evaluation calls are read-only.
 *  - Only fixed-width types and double cross this boundary. Arrays are plain contiguous doubles with
 *    an int64_t count.
 *  - Units are dimensionless (docs/theory.md): Fr = V / sqrt(g d), in [0, 1e4]; theta in radians from the
 *    horizontal, [1e-6, pi/2]; Co = F_c^max / (m g) (Eq. 6); Omega a mass fraction in [0, 1) (Eq. 7).
 *  - Floating-point guard: every call runs with floating-point traps masked and restores the caller's
 *    floating-point environment on return, so a host built with FP traps (gfortran -ffpe-trap=...) gets
 *    an error status, never a signal, from inside the library.
 */
#ifndef SPLASH_SPLASH_H
#define SPLASH_SPLASH_H

#include <stddef.h> /* NULL: the default model, outputs a caller does not want */
#include <stdint.h>

#if defined(_WIN32)
#  if defined(SPLASH_BUILDING_SHARED)
#    define SPLASH_C_API __declspec(dllexport)
#  elif defined(SPLASH_STATIC)
#    define SPLASH_C_API
#  else
#    define SPLASH_C_API __declspec(dllimport)
#  endif
#else
#  define SPLASH_C_API __attribute__((visibility("default")))
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* Status codes. */
#define SPLASH_OK 0
#define SPLASH_ERROR_INVALID_ARGUMENT 1 /* non-finite or impossible input, null pointer, bad count */
#define SPLASH_ERROR_OUT_OF_RANGE 2     /* outside the model's calibrated range, policy "error" */
#define SPLASH_ERROR_MODEL_FILE 3       /* model file unreadable, not TOML, or not the schema */
#define SPLASH_ERROR_UNKNOWN_MODEL 4    /* no built-in model of that name */
#define SPLASH_ERROR_BUFFER_TOO_SMALL 5 /* an output too small: a string truncated (*length gives the size needed) or ejecta arrays (*ejecta_total) */
#define SPLASH_ERROR_INTERNAL 6         /* a bug: please report it with the message */

/* Policy for inputs outside a model's calibrated range (impossible inputs are always errors). */
#define SPLASH_RANGE_ERROR 0       /* return SPLASH_ERROR_OUT_OF_RANGE */
#define SPLASH_RANGE_WARN_ONCE 1   /* evaluate, print one warning per model and variable to stderr */
#define SPLASH_RANGE_EXTRAPOLATE 2 /* evaluate silently */

/* Regimes of the ejecta law. */
#define SPLASH_REGIME_COHESIONLESS 0
#define SPLASH_REGIME_COHESIVE 1

typedef struct splash_model splash_model;
typedef struct splash_bed splash_bed;

/* Mean ejecta of one impact (see splash::EjectaMean). */
typedef struct splash_ejecta_result {
  double n_ej;    /* mean number of ejected grains */
  double fr_c;    /* threshold Froude number of the bed */
  double n0;      /* slope dN_ej/dFr */
  double fr_star; /* modified Froude number */
  int32_t regime; /* SPLASH_REGIME_* */
  int32_t reserved;
} splash_ejecta_result;

/* Library version, e.g. "0.1.0" (static storage; never fails). */
SPLASH_C_API const char* splash_version(void);

/* Copies this thread's last error message into buf (NUL-terminated, truncated to size - 1 bytes) and
 * sets *length (if not null) to its full length without the NUL. buf may be null with size 0 to query
 * the length. Returns SPLASH_ERROR_BUFFER_TOO_SMALL if truncated. An empty message means no error. */
SPLASH_C_API int32_t splash_last_error(char* buf, int32_t size, int32_t* length);

/* Receives the library's warnings (an input outside a model's calibrated range under
 * SPLASH_RANGE_WARN_ONCE): the message, without a "splash: warning:" prefix, and user_data. */
typedef void (*splash_warning_handler)(const char* message, void* user_data);
/* Sends every warning of the process to handler (a host's log; Python's package routes them to its
 * warnings module), or back to the default, one line on stderr, for null. Thread-safe; the handler is
 * called from the evaluating thread and must not call back into this function. Never fails. */
SPLASH_C_API int32_t splash_set_warning_handler(splash_warning_handler handler, void* user_data);

/* For a language binding that checks arguments of its own (the Fortran module's array sizes): makes
 * `message` (NUL-terminated; null for none) this thread's last error and returns
 * SPLASH_ERROR_INVALID_ARGUMENT, so the host reads it as it reads the library's. */
SPLASH_C_API int32_t splash_report_invalid_argument(const char* message);

/* Number of models compiled into the library, and the name of the i-th (0-based), as for
 * splash_last_error. */
SPLASH_C_API int32_t splash_builtin_model_count(int32_t* count);
SPLASH_C_API int32_t splash_builtin_model_name(int32_t index, char* buf, int32_t size, int32_t* length);

/* Opens a model: a built-in name ("ralaiarisoa2022", "beladjine2007"), a path to a model file (contains
 * '/' or ends in .toml), or null/"" for the built-in default. range_policy is a SPLASH_RANGE_* value. */
SPLASH_C_API int32_t splash_model_open(const char* name_or_path, int32_t range_policy, splash_model** model);
/* Frees a model (null is allowed and does nothing). */
SPLASH_C_API int32_t splash_model_free(splash_model* model);
/* The model's name, as for splash_last_error. */
SPLASH_C_API int32_t splash_model_name(const splash_model* model, char* buf, int32_t size, int32_t* length);

/* Rebound means (Eqs. 8-9) at one angle, or over n angles (e or e_z may be null to skip), on a bed
 * without bridges: a dry bed, or a model without a bond energy. On a wet bed: splash_bed_rebound_mean. */
SPLASH_C_API int32_t splash_rebound_mean(const splash_model* model, double theta, double* e, double* e_z);
SPLASH_C_API int32_t splash_rebound_mean_n(const splash_model* model, int64_t n, const double* theta, double* e,
                                           double* e_z);

/* Ejecta mean of one impact (Eqs. 10-11, 22-30). */
SPLASH_C_API int32_t splash_ejecta_mean(const splash_model* model, double fr, double theta, double co,
                                        double omega, splash_ejecta_result* out);
/* N_ej over n impacts, each with its own bed (co, omega arrays of length n). */
SPLASH_C_API int32_t splash_ejecta_mean_n(const splash_model* model, int64_t n, const double* fr,
                                          const double* theta, const double* co, const double* omega,
                                          double* n_ej);

/* A bed-bound evaluator: what depends on (Co, Omega) alone is computed once. */
SPLASH_C_API int32_t splash_bed_open(const splash_model* model, double co, double omega, splash_bed** bed);
SPLASH_C_API int32_t splash_bed_free(splash_bed* bed);
/* Threshold Froude number of the bed. */
SPLASH_C_API int32_t splash_bed_threshold(const splash_bed* bed, double* fr_c);
SPLASH_C_API int32_t splash_bed_ejecta_mean(const splash_bed* bed, double fr, double theta, splash_ejecta_result* out);
/* N_ej over n impacts on the bed: the hot loop of a host code. */
SPLASH_C_API int32_t splash_bed_ejecta_mean_n(const splash_bed* bed, int64_t n, const double* fr,
                                              const double* theta, double* n_ej);
/* Rebound means of one impact on the bed, or of n impacts (e or e_z may be null to skip): Eqs. 8-9
 * less the energy of the bridges broken, e^2 = e8^2 - c Co (Omega/Omega0)^(1/3) / Fr^2, no lower than
 * min(e8, e_floor) (docs/theory.md, "Rebound on a wet bed"); splash_rebound_mean's for a dry bed or a
 * model without a bond energy. Fr in [0, 1e4], theta in [1e-6, pi/2] rad; errors as for the ejecta. */
SPLASH_C_API int32_t splash_bed_rebound_mean(const splash_bed* bed, double fr, double theta, double* e, double* e_z);
SPLASH_C_API int32_t splash_bed_rebound_mean_n(const splash_bed* bed, int64_t n, const double* fr,
                                               const double* theta, double* e, double* e_z);

/* The means and their two uncertainty bands at one impact, standard deviations (splash::UncertaintyBands;
 * docs/theory.md, "Two bands"): the mean band, for the mean over bed realisations, and the bed band,
 * for one realisation's mean (one DEM packing, one wind-tunnel bed). */
typedef struct splash_uncertainty_bands {
  double n_ej, e, e_z;                         /* the means */
  double n_ej_mean_sd, e_mean_sd, e_z_mean_sd; /* the mean band */
  double n_ej_bed_sd, e_bed_sd, e_z_bed_sd;    /* the bed band (>= the mean band) */
} splash_uncertainty_bands;

/* *has = 1 when the model states its uncertainty bands (a calibration's [uncertainty.band]), else 0. */
SPLASH_C_API int32_t splash_model_has_uncertainty_bands(const splash_model* model, int32_t* has);
/* The bands at one impact (inputs as splash_ejecta_mean); SPLASH_ERROR_INVALID_ARGUMENT for a model
 * without them. */
SPLASH_C_API int32_t splash_uncertainty_bands_at(const splash_model* model, double fr, double theta, double co,
                                                 double omega, splash_uncertainty_bands* out);

/* ---- Splash events (include/splash/event.hpp; docs/distributions.md) --------------------------------
 * Velocities are in units of sqrt(g d): x along the impact's horizontal motion, z up. Models without
 * distributions (splash_model_has_distributions gives 0) return SPLASH_ERROR_INVALID_ARGUMENT. */

/* A random generator (xoshiro256**, seeded through splitmix64): the same seed gives the same events on
 * every platform. Not thread-safe: give each thread its own (open with different seeds, or split). */
typedef struct splash_generator splash_generator;
SPLASH_C_API int32_t splash_generator_open(uint64_t seed, splash_generator** generator);
SPLASH_C_API int32_t splash_generator_free(splash_generator* generator);
/* A generator for another stream, seeded from this one's next draw (this one advances). */
SPLASH_C_API int32_t splash_generator_split(splash_generator* generator, splash_generator** stream);

/* Whether the model has distributions, i.e. can sample (1) or gives means only (0). */
SPLASH_C_API int32_t splash_model_has_distributions(const splash_model* model, int32_t* has);

/* n events on the bed, drawn in order with `generator` (so the same as n calls with n = 1).
 * Per event i: rebound[i] 0 or 1, rebound_vx/vz[i] (0 without a rebound), ejecta_count[i]; the ejecta
 * of all events follow one another in ejecta_vx/vz (event 0's first). energy_limited[i] (may be null)
 * is 1 where the energy bound changed the event. The ejecta arrays hold ejecta_capacity values; if
 * the events have more ejecta, the call returns SPLASH_ERROR_BUFFER_TOO_SMALL with *ejecta_total the
 * number needed and the generator NOT advanced, so a second call with larger arrays gives the same
 * events. Otherwise *ejecta_total is the number written. */
SPLASH_C_API int32_t splash_bed_sample_n(const splash_bed* bed, splash_generator* generator, int64_t n,
                                         const double* fr, const double* theta, int8_t* rebound, double* rebound_vx,
                                         double* rebound_vz, int32_t* ejecta_count, int8_t* energy_limited,
                                         int64_t ejecta_capacity, double* ejecta_vx, double* ejecta_vz,
                                         int64_t* ejecta_total);

/* Means and variances of the event of one impact (see splash::EventMoments): rebound quantities per
 * rebound, ejection quantities per ejected grain; angles in radians; momenta in m sqrt(g d). */
typedef struct splash_moments {
  double rebound_probability;
  double e_mean, e_var;
  double rebound_angle_mean, rebound_angle_var;
  double rebound_vx_mean, rebound_vx_var, rebound_vz_mean, rebound_vz_var;
  double ejecta_count_mean, ejecta_count_var;
  double ejection_speed_mean, ejection_speed_var;
  double ejection_angle_mean, ejection_angle_var;
  double ejection_vx_mean, ejection_vx_var, ejection_vz_mean, ejection_vz_var;
  double ejecta_vz_flux; /* E[N] E[v_z] */
  double energy_ratio;   /* E[kinetic energy out] / kinetic energy in */
  double momentum_in_x, momentum_in_z, momentum_out_x, momentum_out_z;
} splash_moments;
SPLASH_C_API int32_t splash_bed_moments(const splash_bed* bed, double fr, double theta, splash_moments* out);

/* Distributions of impact Froude numbers for splash_bed_moments_over. */
#define SPLASH_SPEEDS_LOGNORMAL 0        /* a = mu, b = sigma of ln Fr */
#define SPLASH_SPEEDS_TRUNCATED_NORMAL 1 /* a = mu, b = sigma, truncated to Fr >= 0 */
#define SPLASH_SPEEDS_EXPONENTIAL 2      /* a = the mean (b unused) */
/* The moments averaged over impacts at angle theta whose Froude numbers follow the family. */
SPLASH_C_API int32_t splash_bed_moments_over(const splash_bed* bed, int32_t family, double a, double b, double theta,
                                             splash_moments* out);

/* What a continuum code integrates of the splash, per impact (see splash::SplashMeans): the rebound and
 * the ejecta apart. Velocities in sqrt(g d) (the rebound's given a rebound, the ejecta's per ejected
 * grain); momenta per impact in m sqrt(g d) and kinetic energies per impact in m g d, m the impactor's
 * mass; x along the impact's horizontal motion, z upwards. As costly as splash_bed_moments. */
typedef struct splash_means {
  double rebound_probability;
  double rebound_vx, rebound_vz;
  double ejecta_count;
  double ejecta_vx, ejecta_vz;
  double rebound_momentum_x, rebound_momentum_z; /* rebound_probability * rebound velocity */
  double ejecta_momentum_x, ejecta_momentum_z;   /* ejecta_count * ejecta velocity */
  double rebound_energy, ejecta_energy;          /* P E[|v|^2] / 2 and E[N] E[|v|^2] / 2 */
  double impact_momentum_x, impact_momentum_z, impact_energy;
} splash_means;
SPLASH_C_API int32_t splash_bed_means(const splash_bed* bed, double fr, double theta, splash_means* out);
/* The same averaged over impacts at angle theta whose Froude numbers follow the family, per impact. */
SPLASH_C_API int32_t splash_bed_means_over(const splash_bed* bed, int32_t family, double a, double b, double theta,
                                           splash_means* out);
/* n impacts (fr[i], theta[i]) into out[0..n-1]; every element is checked first, and on a bad one the
 * call fails naming its index and writes nothing. */
SPLASH_C_API int32_t splash_bed_means_n(const splash_bed* bed, int64_t n, const double* fr, const double* theta,
                                        splash_means* out);

/* splash_means tabulated on one bed over a grid uniform in Fr and theta (radians) and interpolated
 * bilinearly (see splash::MeansTable): building costs fr_points * theta_points calls of
 * splash_bed_means, a lookup about 40 ns. Its errors: a grid with min >= max or fewer than 2 points,
 * Fr or angles out of their ranges; a lookup outside the grid names the point. */
typedef struct splash_means_table splash_means_table;
SPLASH_C_API int32_t splash_means_table_open(const splash_bed* bed, double fr_min, double fr_max, int64_t fr_points,
                                             double theta_min, double theta_max, int64_t theta_points,
                                             splash_means_table** table);
SPLASH_C_API int32_t splash_means_table_free(splash_means_table* table);
/* n lookups into out[0..n-1]; every point is checked first (a bad one named by its index, nothing written). */
SPLASH_C_API int32_t splash_means_table_at_n(const splash_means_table* table, int64_t n, const double* fr,
                                             const double* theta, splash_means* out);

/* Dimensional helpers (SI in, dimensionless out): Fr = V / sqrt(g d); Co = 6 Gamma / (rho_p d^2 g). */
SPLASH_C_API int32_t splash_froude_number(double speed_m_s, double diameter_m, double gravity_m_s2, double* fr);
SPLASH_C_API int32_t splash_cohesion_number(double surface_tension_n_m, double density_kg_m3, double diameter_m,
                                            double gravity_m_s2, double* co);

#ifdef __cplusplus
}
#endif

#endif
