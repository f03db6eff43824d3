/* The C API from C: loading, every evaluation call against the C++ library's hand-checked values,
 * every error path with its status and message, and the floating-point guard under enabled traps. */
#define _GNU_SOURCE
#include <splash/splash.h>

#include <fenv.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int failures = 0;
static int checks = 0;

#define CHECK(cond)                                                        \
  do {                                                                     \
    ++checks;                                                              \
    if (!(cond)) {                                                         \
      ++failures;                                                          \
      fprintf(stderr, "%s:%d: check failed: %s\n", __FILE__, __LINE__, #cond); \
    }                                                                      \
  } while (0)

#define CHECK_NEAR(a, b, tol) CHECK(fabs((a) - (b)) <= (tol))

static const double deg = 3.14159265358979323846 / 180.0;

static const char* last_error(void) {
  static char buf[1024];
  splash_last_error(buf, (int32_t)sizeof buf, NULL);
  return buf;
}

static void test_default_model(void) {
  splash_model* m = NULL;
  CHECK(splash_model_open(NULL, SPLASH_RANGE_ERROR, &m) == SPLASH_OK);
  CHECK(m != NULL);
  char name[64];
  int32_t len = 0;
  CHECK(splash_model_name(m, name, (int32_t)sizeof name, &len) == SPLASH_OK);
  CHECK(strcmp(name, "ralaiarisoa2022") == 0 && len == 15);
  /* A name that does not fit, or a negative size: an error status with a message that says why. */
  char short_name[4];
  CHECK(splash_model_name(m, short_name, (int32_t)sizeof short_name, &len) == SPLASH_ERROR_BUFFER_TOO_SMALL && len == 15);
  CHECK(strcmp(short_name, "ral") == 0 && strstr(last_error(), "the buffer of 4 bytes is too small for the name 'ralaiarisoa2022'"));
  CHECK(splash_builtin_model_name(0, name, -1, &len) == SPLASH_ERROR_INVALID_ARGUMENT);
  CHECK(strcmp(last_error(), "size = -1 is invalid: a buffer's size must be >= 0") == 0);

  double e = 0, e_z = 0;
  CHECK(splash_rebound_mean(m, 10 * deg, &e, &e_z) == SPLASH_OK);
  CHECK_NEAR(e, 0.7449733120798101, 1e-14);   /* Eq. 8 */
  CHECK_NEAR(e_z, 1.5776311449430902, 1e-14); /* Eq. 9 */

  splash_ejecta_result ej;
  CHECK(splash_ejecta_mean(m, 60.0, 10 * deg, 10.0, 0.05, &ej) == SPLASH_OK); /* Fig. 10 check value */
  CHECK_NEAR(ej.fr_c, 19.362636609178416, 1e-12);
  CHECK_NEAR(ej.n0, 0.16823680268058877, 1e-13);
  CHECK_NEAR(ej.n_ej, 6.8367000862410325, 1e-11);
  CHECK(ej.regime == SPLASH_REGIME_COHESIVE);

  /* Batched calls agree with the scalar one. */
  double fr[3] = {10.0, 40.0, 60.0}, th[3] = {10 * deg, 10 * deg, 10 * deg};
  double co[3] = {10.0, 10.0, 10.0}, om[3] = {0.05, 0.05, 0.05}, out[3] = {-1, -1, -1};
  CHECK(splash_ejecta_mean_n(m, 3, fr, th, co, om, out) == SPLASH_OK);
  CHECK(out[0] == 0.0 && out[2] == ej.n_ej);
  double es[3], ezs[3];
  CHECK(splash_rebound_mean_n(m, 3, th, es, ezs) == SPLASH_OK && es[1] == e && ezs[2] == e_z);
  CHECK(splash_rebound_mean_n(m, 3, th, NULL, ezs) == SPLASH_OK);

  splash_bed* bed = NULL;
  CHECK(splash_bed_open(m, 10.0, 0.05, &bed) == SPLASH_OK);
  double fr_c = 0;
  CHECK(splash_bed_threshold(bed, &fr_c) == SPLASH_OK && fr_c == ej.fr_c);
  double bed_out[3];
  CHECK(splash_bed_ejecta_mean_n(bed, 3, fr, th, bed_out) == SPLASH_OK);
  CHECK(bed_out[2] == ej.n_ej && bed_out[1] == out[1]);
  splash_ejecta_result one;
  CHECK(splash_bed_ejecta_mean(bed, 60.0, 10 * deg, &one) == SPLASH_OK && one.n_ej == ej.n_ej);

  /* The paper's law has no bond energy: the bed's rebound is Eqs. 8-9, to the bit, batched or not. */
  double be = 0, bez = 0, bes[3], bezs[3];
  CHECK(splash_bed_rebound_mean(bed, 60.0, 10 * deg, &be, &bez) == SPLASH_OK && be == e && bez == e_z);
  CHECK(splash_bed_rebound_mean_n(bed, 3, fr, th, bes, bezs) == SPLASH_OK && bes[0] == e && bezs[2] == e_z);
  CHECK(splash_bed_rebound_mean(bed, -1.0, 10 * deg, &be, NULL) == SPLASH_ERROR_INVALID_ARGUMENT);
  CHECK(strcmp(last_error(), "Fr = -1 is invalid: the impact Froude number must be in [0, 1e4]") == 0);

  /* The bed outlives its model. */
  CHECK(splash_model_free(m) == SPLASH_OK);
  CHECK(splash_bed_ejecta_mean(bed, 60.0, 10 * deg, &one) == SPLASH_OK && one.n_ej == ej.n_ej);
  CHECK(splash_bed_free(bed) == SPLASH_OK);
  CHECK(splash_bed_free(NULL) == SPLASH_OK);
  CHECK(splash_model_free(NULL) == SPLASH_OK);
}

/* dem2d-moist's rebound loses the bonds' energy on a wet bed (docs/theory.md, "Rebound on a wet bed"):
 * e^2 = e8^2 - c X / Fr^2 with X = Co (Omega / Omega0)^(1/3), here X = 300. */
static void test_wet_rebound(void) {
  splash_model* m = NULL;
  CHECK(splash_model_open("dem2d-moist", SPLASH_RANGE_EXTRAPOLATE, &m) == SPLASH_OK);
  splash_bed* wet = NULL;
  CHECK(splash_bed_open(m, 300.0, 0.01, &wet) == SPLASH_OK);
  double e8 = 0, e = 0, e_z8 = 0, e_z = 0;
  CHECK(splash_rebound_mean(m, 10 * deg, &e8, &e_z8) == SPLASH_OK);
  CHECK(splash_bed_rebound_mean(wet, 20.0, 10 * deg, &e, &e_z) == SPLASH_OK);
  CHECK(e < 0.95 * e8 && e > 0.0);
  CHECK_NEAR(e_z / e_z8, e / e8, 1e-14); /* the rebound keeps its direction */
  CHECK(splash_bed_free(wet) == SPLASH_OK);
  CHECK(splash_model_free(m) == SPLASH_OK);
}

static void test_error_paths(const char* models_dir) {
  splash_model* m = NULL;
  CHECK(splash_model_open("ralaiarisoa2022", SPLASH_RANGE_ERROR, &m) == SPLASH_OK);
  CHECK(strcmp(last_error(), "") == 0);

  splash_ejecta_result ej;
  CHECK(splash_ejecta_mean(m, -1.0, 10 * deg, 0, 0, &ej) == SPLASH_ERROR_INVALID_ARGUMENT);
  CHECK(strcmp(last_error(), "Fr = -1 is invalid: the impact Froude number must be in [0, 1e4]") == 0);
  CHECK(splash_ejecta_mean(m, 20.0, 100.0, 0, 0, &ej) == SPLASH_ERROR_INVALID_ARGUMENT); /* degrees, not rad */
  CHECK(strstr(last_error(), "theta = 100 is invalid") != NULL);
  CHECK(splash_ejecta_mean(m, 20.0, 10 * deg, 0, 1.5, &ej) == SPLASH_ERROR_INVALID_ARGUMENT);
  CHECK(strstr(last_error(), "Omega = 1.5 is invalid") != NULL);
  CHECK(splash_ejecta_mean(m, 20.0, 10 * deg, 2000.0, 0.01, &ej) == SPLASH_ERROR_OUT_OF_RANGE);
  CHECK(strstr(last_error(), "Co = 2000 is outside the calibrated range") != NULL);
  CHECK(splash_ejecta_mean(m, 20.0, 10 * deg, 0, 0, NULL) == SPLASH_ERROR_INVALID_ARGUMENT);
  CHECK(strcmp(last_error(), "out is a null pointer") == 0);
  CHECK(splash_ejecta_mean(NULL, 20.0, 10 * deg, 0, 0, &ej) == SPLASH_ERROR_INVALID_ARGUMENT);
  CHECK(strcmp(last_error(), "model is a null pointer") == 0);

  double fr[2] = {20.0, NAN}, th[2] = {10 * deg, 10 * deg}, out[2];
  splash_bed* bed = NULL;
  CHECK(splash_bed_open(m, 0.0, 0.0, &bed) == SPLASH_OK);
  CHECK(splash_bed_ejecta_mean_n(bed, 2, fr, th, out) == SPLASH_ERROR_INVALID_ARGUMENT);
  CHECK(strstr(last_error(), "Fr[1] = nan is invalid") != NULL);
  CHECK(splash_bed_ejecta_mean_n(bed, -1, fr, th, out) == SPLASH_ERROR_INVALID_ARGUMENT);
  CHECK(splash_bed_ejecta_mean_n(bed, 0, NULL, NULL, NULL) == SPLASH_OK); /* empty batch */
  splash_bed_free(bed);

  /* A success clears the message. */
  CHECK(splash_ejecta_mean(m, 20.0, 10 * deg, 0, 0, &ej) == SPLASH_OK && strcmp(last_error(), "") == 0);
  splash_model_free(m);

  splash_model* bad = (splash_model*)0x1;
  CHECK(splash_model_open("nosuch", SPLASH_RANGE_ERROR, &bad) == SPLASH_ERROR_UNKNOWN_MODEL && bad == NULL);
  CHECK(strstr(last_error(), "model 'nosuch' is not built in") != NULL);
  CHECK(splash_model_open("/nonexistent/m.toml", SPLASH_RANGE_ERROR, &bad) == SPLASH_ERROR_MODEL_FILE);
  CHECK(strcmp(last_error(), "/nonexistent/m.toml: cannot open the model file") == 0);
  CHECK(splash_model_open(NULL, 7, &bad) == SPLASH_ERROR_INVALID_ARGUMENT);
  CHECK(splash_model_open(NULL, SPLASH_RANGE_ERROR, NULL) == SPLASH_ERROR_INVALID_ARGUMENT);

  /* A shipped file by path. */
  char path[1024];
  snprintf(path, sizeof path, "%s/beladjine2007.toml", models_dir);
  CHECK(splash_model_open(path, SPLASH_RANGE_EXTRAPOLATE, &m) == SPLASH_OK);
  CHECK(splash_ejecta_mean(m, 60.0, 40 * deg, 0, 0, &ej) == SPLASH_OK);
  CHECK_NEAR(ej.n_ej, 5.338841120426014, 1e-12);
  splash_model_free(m);

  /* Message retrieval: size query and truncation. */
  splash_ejecta_mean_n(NULL, 1, fr, th, th, th, out);
  int32_t len = 0;
  CHECK(splash_last_error(NULL, 0, &len) == SPLASH_ERROR_BUFFER_TOO_SMALL && len == 23); /* "model is a null pointer" */
  char small[6];
  CHECK(splash_last_error(small, 6, &len) == SPLASH_ERROR_BUFFER_TOO_SMALL && strcmp(small, "model") == 0);
}

static void test_builtin_list_and_units(void) {
  int32_t n = 0;
  CHECK(splash_builtin_model_count(&n) == SPLASH_OK && n >= 2);
  char name[64];
  int found = 0;
  for (int32_t i = 0; i < n; ++i) {
    CHECK(splash_builtin_model_name(i, name, (int32_t)sizeof name, NULL) == SPLASH_OK);
    found += strcmp(name, "beladjine2007") == 0 || strcmp(name, "ralaiarisoa2022") == 0;
  }
  CHECK(found == 2);
  CHECK(splash_builtin_model_name(n, name, (int32_t)sizeof name, NULL) == SPLASH_ERROR_INVALID_ARGUMENT);

  double fr = 0, co = 0;
  CHECK(splash_froude_number(2.0, 250e-6, 9.80665, &fr) == SPLASH_OK);
  CHECK_NEAR(fr, 40.39239954205104, 1e-12);
  CHECK(splash_cohesion_number(0.072, 2650.0, 250e-6, 9.80665, &co) == SPLASH_OK);
  CHECK_NEAR(co, 265.97277223031847, 1e-10);
  CHECK(splash_froude_number(2.0, 0.0, 9.80665, &fr) == SPLASH_ERROR_INVALID_ARGUMENT);
  CHECK(strlen(splash_version()) > 0);
}

/* Splash events: reproducible for a seed, a too-small buffer leaves the generator untouched, every
 * event within the energy bound, and the mean count of the moments equal to Eq. 10's N_ej. */
static void test_sampling(void) {
  splash_model* m = NULL;
  splash_bed* bed = NULL;
  splash_generator *g1 = NULL, *g2 = NULL;
  CHECK(splash_model_open("dem2d-dry", SPLASH_RANGE_ERROR, &m) == SPLASH_OK);
  int32_t has = -1;
  CHECK(splash_model_has_distributions(m, &has) == SPLASH_OK && has == 1);
  CHECK(splash_bed_open(m, 0.0, 0.0, &bed) == SPLASH_OK);
  CHECK(splash_generator_open(42, &g1) == SPLASH_OK && splash_generator_open(42, &g2) == SPLASH_OK);
  enum { n = 200, capacity = 20000 };
  double fr[n], th[n], vx[n], vz[n], vx2[n], vz2[n];
  int8_t reb[n], reb2[n], lim[n];
  int32_t count[n], count2[n];
  static double ex[capacity], ez[capacity], ex2[capacity], ez2[capacity];
  for (int i = 0; i < n; ++i) {
    fr[i] = 20.0 + 0.3 * i;
    th[i] = (10.0 + i % 80) * deg;
  }
  int64_t total = -1, total2 = -1;
  CHECK(splash_bed_sample_n(bed, g1, n, fr, th, reb, vx, vz, count, lim, 10, ex, ez, &total) ==
        SPLASH_ERROR_BUFFER_TOO_SMALL);
  CHECK(total > 10 && strstr(last_error(), "too small") != NULL);
  CHECK(splash_bed_sample_n(bed, g1, n, fr, th, reb, vx, vz, count, lim, capacity, ex, ez, &total) == SPLASH_OK);
  CHECK(splash_bed_sample_n(bed, g2, n, fr, th, reb2, vx2, vz2, count2, NULL, capacity, ex2, ez2, &total2) == SPLASH_OK);
  CHECK(total == total2 && memcmp(ex, ex2, sizeof(double) * (size_t)total) == 0);
  CHECK(memcmp(vz, vz2, sizeof vz) == 0 && memcmp(count, count2, sizeof count) == 0 && memcmp(reb, reb2, sizeof reb) == 0);
  int64_t k = 0, sum = 0, bounded = 1;
  for (int i = 0; i < n; ++i) {
    double energy = vx[i] * vx[i] + vz[i] * vz[i];
    for (int j = 0; j < count[i]; ++j, ++k) energy += ex[k] * ex[k] + ez[k] * ez[k];
    bounded &= energy <= fr[i] * fr[i] * (1.0 + 1e-12);
    sum += count[i];
  }
  CHECK(bounded && sum == total);

  splash_moments mo;
  splash_ejecta_result ej;
  CHECK(splash_bed_moments(bed, 40.0, 30 * deg, &mo) == SPLASH_OK);
  CHECK(splash_bed_ejecta_mean(bed, 40.0, 30 * deg, &ej) == SPLASH_OK);
  CHECK_NEAR(mo.ejecta_count_mean, ej.n_ej, 1e-12 * ej.n_ej);
  CHECK(mo.energy_ratio > 0.0 && mo.energy_ratio < 1.0);
  CHECK(splash_bed_moments_over(bed, SPLASH_SPEEDS_LOGNORMAL, 3.4, 0.3, 30 * deg, &mo) == SPLASH_OK);
  CHECK(splash_bed_moments_over(bed, 7, 3.4, 0.3, 30 * deg, &mo) == SPLASH_ERROR_INVALID_ARGUMENT);
  CHECK(strstr(last_error(), "family = 7") != NULL);

  /* The splash's means and fluxes per impact: the moments' means and momentum out, the rebound and the
   * ejecta apart; over arrays the scalar calls; a bad element named and nothing written. */
  splash_means me, batch[2];
  CHECK(splash_bed_moments(bed, 40.0, 30 * deg, &mo) == SPLASH_OK);
  CHECK(splash_bed_means(bed, 40.0, 30 * deg, &me) == SPLASH_OK);
  CHECK_NEAR(me.ejecta_count, mo.ejecta_count_mean, 1e-12 * me.ejecta_count);
  CHECK_NEAR(me.rebound_momentum_x + me.ejecta_momentum_x, mo.momentum_out_x, 1e-12 * 40.0);
  CHECK_NEAR(me.rebound_momentum_z + me.ejecta_momentum_z, mo.momentum_out_z, 1e-12 * 40.0);
  CHECK_NEAR((me.rebound_energy + me.ejecta_energy) / me.impact_energy, mo.energy_ratio, 1e-12);
  CHECK_NEAR(me.impact_energy, 0.5 * 40.0 * 40.0, 1e-12);
  const double mfr[2] = {40.0, 80.0}, mth[2] = {30 * deg, 10 * deg}, bad_th[2] = {30 * deg, -1.0};
  CHECK(splash_bed_means_n(bed, 2, mfr, mth, batch) == SPLASH_OK);
  CHECK(batch[0].ejecta_energy == me.ejecta_energy && batch[1].impact_energy == 0.5 * 80.0 * 80.0);
  batch[0].ejecta_count = -1.0;
  CHECK(splash_bed_means_n(bed, 2, mfr, bad_th, batch) == SPLASH_ERROR_INVALID_ARGUMENT);
  CHECK(strstr(last_error(), "theta[1]") != NULL && batch[0].ejecta_count == -1.0);
  CHECK(splash_bed_means_n(bed, -1, mfr, mth, batch) == SPLASH_ERROR_INVALID_ARGUMENT);
  CHECK(splash_bed_means_over(bed, SPLASH_SPEEDS_EXPONENTIAL, 40.0, 0.0, 30 * deg, &me) == SPLASH_OK);
  CHECK_NEAR(me.impact_energy, 40.0 * 40.0, 1e-6 * 1600.0); /* E[Fr^2] / 2 = mean^2 for an exponential */

  /* The means tabulated: at a node the bed's means; a point outside named; a bad grid refused. */
  splash_means_table* table = NULL;
  CHECK(splash_means_table_open(bed, 20.0, 80.0, 7, 10 * deg, 50 * deg, 5, &table) == SPLASH_OK && table != NULL);
  CHECK(splash_means_table_at_n(table, 2, mfr, mth, batch) == SPLASH_OK);
  CHECK(splash_bed_means(bed, 40.0, 30 * deg, &me) == SPLASH_OK);
  CHECK_NEAR(batch[0].ejecta_energy, me.ejecta_energy, 1e-12 * me.ejecta_energy); /* (40, 30 deg) is a node */
  CHECK(splash_means_table_at_n(table, 2, mfr, bad_th, batch) == SPLASH_ERROR_INVALID_ARGUMENT);
  CHECK(strstr(last_error(), "theta[1] = -1 is invalid: the table covers") != NULL);
  splash_means_table_free(table);
  CHECK(splash_means_table_open(bed, 20.0, 80.0, -3, 10 * deg, 50 * deg, 5, &table) == SPLASH_ERROR_INVALID_ARGUMENT);
  CHECK(strstr(last_error(), "fr_points = -3 is invalid") != NULL && table == NULL);

  splash_model* means_only = NULL;
  splash_bed* plain = NULL;
  CHECK(splash_model_open("beladjine2007", SPLASH_RANGE_EXTRAPOLATE, &means_only) == SPLASH_OK);
  CHECK(splash_model_has_distributions(means_only, &has) == SPLASH_OK && has == 0);
  CHECK(splash_bed_open(means_only, 0.0, 0.0, &plain) == SPLASH_OK);
  CHECK(splash_bed_sample_n(plain, g1, n, fr, th, reb, vx, vz, count, lim, capacity, ex, ez, &total) ==
        SPLASH_ERROR_INVALID_ARGUMENT);
  CHECK(strstr(last_error(), "gives means only") != NULL);
  splash_generator* stream = NULL;
  CHECK(splash_generator_split(g1, &stream) == SPLASH_OK && stream != NULL);
  splash_generator_free(stream);
  splash_bed_free(plain);
  splash_model_free(means_only);
  splash_generator_free(g1);
  splash_generator_free(g2);
  splash_bed_free(bed);
  splash_model_free(m);
}

/* A Fortran host built with -ffpe-trap=invalid,zero,overflow: bad input must come back as a status. */
static void test_floating_point_guard(void) {
  feenableexcept(FE_INVALID | FE_DIVBYZERO | FE_OVERFLOW);
  splash_model* m = NULL;
  CHECK(splash_model_open(NULL, SPLASH_RANGE_EXTRAPOLATE, &m) == SPLASH_OK);
  splash_ejecta_result ej;
  CHECK(splash_ejecta_mean(m, NAN, 10 * deg, 0, 0, &ej) == SPLASH_ERROR_INVALID_ARGUMENT);
  CHECK(splash_ejecta_mean(m, 1e4, 10 * deg, 1e299, 0.5, &ej) == SPLASH_OK); /* the largest Fr, a huge Co: valid */
  CHECK(splash_ejecta_mean(m, 1e299, 10 * deg, 0, 0, &ej) == SPLASH_ERROR_INVALID_ARGUMENT);
  CHECK(splash_ejecta_mean(m, 30.0, 10 * deg, 1e-300, 1e-300, &ej) == SPLASH_OK);
  int traps = fegetexcept();
  CHECK((traps & (FE_INVALID | FE_DIVBYZERO | FE_OVERFLOW)) == (FE_INVALID | FE_DIVBYZERO | FE_OVERFLOW));
  fedisableexcept(FE_ALL_EXCEPT);
  splash_model_free(m);
}

/* The bands through the C API are the C++ library's, and a model without them says so. */
static void test_uncertainty_bands(void) {
  splash_model* m = NULL;
  CHECK(splash_model_open("dem2d-moist", SPLASH_RANGE_ERROR, &m) == SPLASH_OK);
  int32_t has = -1;
  CHECK(splash_model_has_uncertainty_bands(m, &has) == SPLASH_OK && has == 1);
  splash_uncertainty_bands b;
  CHECK(splash_uncertainty_bands_at(m, 60.0, 10 * deg, 10.0, 0.01, &b) == SPLASH_OK);
  splash_ejecta_result ej;
  CHECK(splash_ejecta_mean(m, 60.0, 10 * deg, 10.0, 0.01, &ej) == SPLASH_OK && b.n_ej == ej.n_ej);
  CHECK(b.n_ej_mean_sd > 0.0 && b.n_ej_bed_sd > b.n_ej_mean_sd && b.e_bed_sd > b.e_mean_sd);
  CHECK(b.n_ej_mean_sd < 0.5 * b.n_ej); /* a band, not noise: under half the mean at Fr = 60 */
  splash_model_free(m);
  CHECK(splash_model_open(NULL, SPLASH_RANGE_ERROR, &m) == SPLASH_OK);
  CHECK(splash_model_has_uncertainty_bands(m, &has) == SPLASH_OK && has == 0);
  CHECK(splash_uncertainty_bands_at(m, 60.0, 10 * deg, 10.0, 0.01, &b) == SPLASH_ERROR_INVALID_ARGUMENT);
  char msg[256];
  CHECK(splash_last_error(msg, (int32_t)sizeof msg, NULL) == SPLASH_OK && strstr(msg, "states no uncertainty bands") != NULL);
  CHECK(splash_uncertainty_bands_at(NULL, 60.0, 10 * deg, 10.0, 0.01, &b) == SPLASH_ERROR_INVALID_ARGUMENT);
  splash_model_free(m);
}

/* A host's warning handler receives the range warnings (once per model and variable), stderr none. */
static int warnings_seen = 0;
static char last_warning[256];
static void count_warning(const char* message, void* user_data) {
  ++warnings_seen;
  snprintf(last_warning, sizeof last_warning, "%s", message);
  CHECK(user_data == &warnings_seen);
}

static void test_warning_handler(void) {
  splash_model* m = NULL;
  CHECK(splash_model_open("dem2d-moist", SPLASH_RANGE_WARN_ONCE, &m) == SPLASH_OK);
  CHECK(splash_set_warning_handler(count_warning, &warnings_seen) == SPLASH_OK);
  splash_ejecta_result ej;
  CHECK(splash_ejecta_mean(m, 150.0, 10 * deg, 1.0, 0.01, &ej) == SPLASH_OK);
  CHECK(splash_ejecta_mean(m, 160.0, 10 * deg, 1.0, 0.01, &ej) == SPLASH_OK); /* the same variable: said once */
  CHECK(warnings_seen == 1);
  CHECK(strstr(last_warning, "Fr = 150 is outside the calibrated range [10, 120] of model 'dem2d-moist'") == last_warning);
  CHECK(splash_set_warning_handler(NULL, NULL) == SPLASH_OK); /* back to stderr */
  splash_model_free(m);
}

int main(int argc, char** argv) {
  if (argc < 2) {
    fprintf(stderr, "usage: test_capi MODELS_DIR\n");
    return 2;
  }
  test_default_model();
  test_wet_rebound();
  test_error_paths(argv[1]);
  test_builtin_list_and_units();
  test_floating_point_guard();
  test_sampling();
  test_uncertainty_bands();
  test_warning_handler();
  printf("%d passed, %d failed\n", checks - failures, failures);
  return failures == 0 ? 0 : 1;
}
