// Splash events (include/splash/event.hpp): the sampler and the moments describe the same families.
// Every shipped model with distributions is checked the same way: over 1e5 events with a fixed seed,
// each sample mean lies within 5 standard errors of Bed::moments (standard errors from the moments'
// own variances), so do the variances (standard errors from the sample's fourth moment), and no event
// carries more energy than its impact brought. The moments are those of the families before the energy
// bound, so they are compared where the bound changed fewer than 0.1 % of the events (the event says
// when it did; docs/distributions.md gives how often per model), except COMSALT's, whose moments
// follow its bound, which binds at every saltation speed.
#include <splash/model.hpp>

#include "family_checks.hpp"
#include "refused_edits.hpp"
#include "rise_cut.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <thread>
#include <vector>

namespace {

constexpr double deg = std::numbers::pi / 180.0;

/// A model with every feature of [distributions] switched on (negative binomial, a correlation).
const char* const test_model = R"(schema = "splash-model/1"
name = "event-test"
[source]
kind = "calibration"
citation = "test"
[rebound]
A = 0.8
B = 0.5
A_z = 0.35
B_z = 0.15
[ejecta]
Fr_c0 = 12.0
alpha = 0.6
[distributions.rebound]
probability_logit = [-4.0, 2.5, -1.5]
e_cv = 0.3
angle_deg = [20.0, 2.0, 40.0]
angle_sd_deg = 30.0
e_angle_correlation = -0.6
[distributions.ejecta]
count = "negative_binomial"
count_shape = 6.0
ln_speed = [0.8, 0.15, -0.2]
ln_speed_sd = 0.5
angle_deg = [60.0, 3.0, 15.0]
angle_sd_deg = 30.0
speed_angle_correlation = -0.4
[range]
Fr = [5.0, 120.0]
theta_deg = [5.0, 90.0]
Co = [0.0, 0.0]
Omega = [0.0, 0.0]
)";

splash::Model test_event_model() { return splash::Model::from_toml(test_model, "event-test.toml"); }

/// The test model with the rise cut: ejecta must be able to rise 1 d (v_z >= sqrt(2)).
splash::Model rising_test_model() {
  std::string text = test_model;
  text.replace(text.find("name = \"event-test\""), 19, "name = \"event-test-rise\"");
  text.replace(text.find("speed_angle_correlation = -0.4"), 30, "speed_angle_correlation = -0.4\nrise = 1.0");
  return splash::Model::from_toml(text, "event-test-rise.toml");
}

std::vector<splash::Model> models_with_distributions() {
  std::vector<splash::Model> out{test_event_model(), rising_test_model()};
  for (const auto& name : splash::Model::builtin_names()) {
    splash::Model m = splash::Model::builtin(name);
    if (m.has_distributions()) out.push_back(m.with_range_policy(splash::RangePolicy::extrapolate));
  }
  return out;
}

/// Running sums of one quantity (about a reference value near the mean, so the variance keeps its digits).
struct Tally {
  double n = 0.0, sum = 0.0;
  std::vector<double> values;
  void add(double x) {
    n += 1.0;
    sum += x;
    values.push_back(x);
  }
  double mean() const { return sum / n; }
  /// Sample variance and the standard error of it, sqrt((m4 - m2^2) / n).
  std::pair<double, double> variance() const {
    const double m = mean();
    double m2 = 0.0, m4 = 0.0;
    for (double x : values) {
      const double d2 = (x - m) * (x - m);
      m2 += d2;
      m4 += d2 * d2;
    }
    m2 /= n;
    m4 /= n;
    return {m2, std::sqrt((m4 - m2 * m2) / n)};
  }
};

void expect_variance(const Tally& t, const splash::Moment& m, const char* what) {
  const auto [v, se] = t.variance();
  EXPECT_LT(std::abs(v - m.variance), 5.0 * se + 1e-12)
      << what << ": sample variance " << v << ", moments give " << m.variance << " (se " << se << ")";
}

void expect_mean(const Tally& t, const splash::Moment& m, const char* what) {
  const double se = std::sqrt(m.variance / t.n);
  EXPECT_LT(std::abs(t.mean() - m.mean), 5.0 * se + 1e-12)
      << what << ": sample mean " << t.mean() << " over " << t.n << ", moments give " << m.mean << " (se " << se << ")";
}

/// Checks the sample against the moments at one impact, where the energy bound changed fewer than
/// 0.1 % of the events or the moments follow the bound (COMSALT's); returns whether it compared. The
/// energy bound is checked on every event regardless.
bool check_impact(const splash::Model& model, const splash::Bed& bed, double fr, double theta, std::uint64_t seed) {
  SCOPED_TRACE("Fr = " + std::to_string(fr) + ", theta = " + std::to_string(theta / deg) + " deg");
  constexpr int events = 100000;
  splash::Generator g(seed);
  Tally rebound, e, rebound_angle, rebound_vz, count, speed, angle, vx, vz;
  // Per impact, what SplashMeans gives: the rebound's and the ejecta's momenta and kinetic energies.
  Tally rebound_px, rebound_pz, ejecta_px, ejecta_pz, rebound_energy, ejecta_energy;
  int limited = 0;
  // COMSALT's families have no rise cut.
  const double min_ejecta_vz = model.event_laws() ? bed.families(fr, theta).min_ejecta_vz : 0.0;
  for (int i = 0; i < events; ++i) {
    const splash::SplashEvent ev = bed.sample(fr, theta, g);
    limited += ev.energy_limited;
    rebound.add(ev.rebound ? 1.0 : 0.0);
    double energy = 0.0;
    if (ev.rebound) {
      e.add(ev.e);
      rebound_angle.add(std::atan2(ev.rebound_velocity.z, ev.rebound_velocity.x));
      rebound_vz.add(ev.rebound_velocity.z);
      energy += ev.e * ev.e * fr * fr;
    }
    rebound_px.add(ev.rebound ? ev.rebound_velocity.x : 0.0);
    rebound_pz.add(ev.rebound ? ev.rebound_velocity.z : 0.0);
    rebound_energy.add(0.5 * energy);
    count.add(static_cast<double>(ev.ejecta.size()));
    double px = 0.0, pz = 0.0, ejected = 0.0;
    for (const auto& v : ev.ejecta) {
      const double s2 = v.x * v.x + v.z * v.z;
      speed.add(std::sqrt(s2));
      angle.add(std::atan2(v.z, v.x));
      vx.add(v.x);
      vz.add(v.z);
      px += v.x;
      pz += v.z;
      ejected += 0.5 * s2;
      energy += s2;
      EXPECT_GE(v.z, min_ejecta_vz) << "event " << i << ": an ejectum that cannot rise";
    }
    ejecta_px.add(px);
    ejecta_pz.add(pz);
    ejecta_energy.add(ejected);
    EXPECT_LE(energy, fr * fr * (1.0 + 1e-12)) << "event " << i << " carries more energy than the impact";
  }
  if (!model.comsalt_laws() && limited > events / 1000) return false;
  const splash::EventMoments m = bed.moments(fr, theta);
  const double p = m.rebound_probability;
  expect_mean(rebound, {p, p * (1.0 - p)}, "rebound probability");
  expect_mean(e, m.e, "e");
  expect_mean(rebound_angle, m.rebound_angle, "rebound angle");
  expect_mean(rebound_vz, m.rebound_vz, "rebound v_z");
  expect_mean(count, m.ejecta_count, "ejecta count");
  expect_mean(speed, m.ejection_speed, "ejection speed");
  expect_mean(angle, m.ejection_angle, "ejection angle");
  expect_mean(vx, m.ejection_vx, "ejection v_x");
  expect_mean(vz, m.ejection_vz, "ejection v_z");
  expect_variance(e, m.e, "e");
  expect_variance(count, m.ejecta_count, "ejecta count");
  expect_variance(speed, m.ejection_speed, "ejection speed");
  expect_variance(angle, m.ejection_angle, "ejection angle");
  // The fluxes per impact, with the sample's own standard errors.
  const splash::SplashMeans means = bed.means(fr, theta);
  auto expect_flux = [](const Tally& t, double mean, const char* what) { expect_mean(t, {mean, t.variance().first}, what); };
  expect_flux(rebound_px, means.rebound_momentum.x, "rebound momentum x");
  expect_flux(rebound_pz, means.rebound_momentum.z, "rebound momentum z");
  expect_flux(ejecta_px, means.ejecta_momentum.x, "ejecta momentum x");
  expect_flux(ejecta_pz, means.ejecta_momentum.z, "ejecta momentum z");
  expect_flux(rebound_energy, means.rebound_energy, "rebound energy");
  expect_flux(ejecta_energy, means.ejecta_energy, "ejecta energy");
  return true;
}

TEST(Event, SampleMeansConvergeToTheMomentsForEveryModelWithDistributions) {
  const auto models = models_with_distributions();
  EXPECT_GE(models.size(), 2u) << "no shipped model has distributions";
  for (const auto& model : models) {
    SCOPED_TRACE(model.name());
    const splash::Bed bed = model.bed(0.0, 0.0);
    int compared = check_impact(model, bed, 40.0, 12.0 * deg, 11);
    compared += check_impact(model, bed, 60.0, 40.0 * deg, 12);
    compared += check_impact(model, bed, 120.0, 90.0 * deg, 13);
    EXPECT_GE(compared, 1) << "the energy bound changed more than 0.1 % of the events at every impact";
    if (model.comsalt_laws()) {  // its bound binds in 12 % of the events at Fr = 10 (docs/distributions.md)
      EXPECT_TRUE(check_impact(model, bed, 10.0, 30.0 * deg, 15));
    }
    if (model.cohesion_law()) {  // a wet bed moves the centres (the cohesion covariate, or COMSALT's g_eff)
      EXPECT_TRUE(check_impact(model, model.bed(3.0, 0.01), 120.0, 60.0 * deg, 14)) << "energy bound binding on the wet bed";
    }
  }
}

TEST(Event, ShippedDistributionsCarryTheirStandardErrors) {
  // A predictor's errors are an array in the file, read back per coefficient.
  const splash::Model dry = splash::Model::builtin("dem2d-dry");
  const auto se = dry.uncertainty("distributions.ejecta.ln_speed[1]");
  ASSERT_TRUE(se.has_value());
  EXPECT_GT(*se, 0.0);
  EXPECT_LT(*se, std::abs(dry.event_laws()->ln_speed.c_ln_fr));  // the Fr dependence of speeds is resolved
  EXPECT_FALSE(dry.uncertainty("distributions.ejecta.ln_speed[3]").has_value());  // no cohesion term: dry
  EXPECT_TRUE(splash::Model::builtin("dem2d-moist").uncertainty("distributions.ejecta.ln_speed[3]").has_value());
}

TEST(Event, EveryFamilyOfEveryShippedModelIsConsistent) {
  // The checks every family passes (family_checks.hpp), on the families each model's events are drawn
  // from at a grazing and a steep impact, on a dry bed and (for a cohesive model) a wet one.
  auto check_bed = [](const splash::Bed& bed) {
    SCOPED_TRACE("Co = " + std::to_string(bed.co()));
    for (const auto& [fr, theta] : {std::pair{40.0, 12.0 * deg}, std::pair{25.0, 70.0 * deg}}) {
      const splash::EventFamilies f = bed.families(fr, theta);
      EXPECT_GT(f.rebound_probability, 0.0);
      EXPECT_LE(f.rebound_probability, 1.0);
      // The moments' and the sampler's e (closed forms of the truncated normal) are Boost.Math's family.
      const splash::EventMoments m = bed.moments(fr, theta);
      EXPECT_NEAR(splash::mean(f.e), m.e.mean, 1e-12);
      EXPECT_NEAR(splash::variance(f.e), m.e.variance, 1e-12);
      family_checks::expect_continuous_family(f.e, 0.0, 1.0, "e");
      family_checks::expect_continuous_family(f.rebound_angle, 0.0, family_checks::pi, "rebound angle");
      family_checks::expect_continuous_family(f.ejection_speed, 0.0, family_checks::inf, "ejection speed");
      family_checks::expect_continuous_family(f.ejection_angle, 0.0, family_checks::pi, "ejection angle");
      std::visit([](const auto& count) { family_checks::expect_count_family(count, "count"); }, f.count);
      EXPECT_EQ(std::visit([](const auto& count) { return splash::mean(count); }, f.count), bed.ejecta(fr, theta).n_ej);
    }
  };
  // COMSALT's: the families before their clips, and the speed's at the mean e.
  auto check_comsalt_bed = [](const splash::Bed& bed) {
    SCOPED_TRACE("Co = " + std::to_string(bed.co()));
    for (const auto& [fr, theta] : {std::pair{40.0, 12.0 * deg}, std::pair{25.0, 70.0 * deg}}) {
      const splash::ComsaltFamilies f = bed.comsalt_families(fr, theta);
      EXPECT_GT(f.rebound_probability, 0.0);
      EXPECT_LE(f.rebound_probability, 1.0);
      family_checks::expect_continuous_family(f.e_squared, -family_checks::inf, family_checks::inf, "e^2");
      family_checks::expect_continuous_family(f.rebound_angle, 0.0, family_checks::inf, "rebound angle");
      family_checks::expect_continuous_family(f.ejection_angle, 0.0, family_checks::inf, "ejection angle");
      const double e = bed.moments(fr, theta).e.mean;
      family_checks::expect_continuous_family(f.ejection_speed(e), 0.0, family_checks::inf, "ejection speed");
      EXPECT_EQ(f.ejecta_count_mean, bed.ejecta(fr, theta).n_ej);
    }
  };
  for (const auto& model : models_with_distributions()) {
    SCOPED_TRACE(model.name());
    const auto check = model.comsalt_laws() ? +check_comsalt_bed : +check_bed;
    check(model.bed(0.0, 0.0));
    if (model.cohesion_law()) check(model.bed(30.0, 0.01));
  }
  EXPECT_THROW(splash::Model::builtin("dem2d-dry").bed(0.0, 0.0).families(0.0, 0.3), splash::Error);
}

TEST(Event, TheCohesionCovariateIsEq31sBondEnergy) {
  // chi = ln(1 + n xi Co / 2) = 2 ln(Fr_c / Fr_c0) of Eq. 31 with the energetic estimate's defaults.
  const splash::EnergeticEstimate est;
  for (double co : {0.5, 5.0, 100.0, 1000.0}) {
    for (double omega : {1e-4, 0.01, 0.1}) {
      const double expected = 2.0 * std::log(splash::energetic_critical_froude(est, co, omega) / est.fr_c0);
      EXPECT_NEAR(splash::cohesion_covariate(co, omega), expected, 1e-12) << co << " " << omega;
    }
  }
  EXPECT_EQ(splash::cohesion_covariate(100.0, 0.0), 0.0);  // no liquid, no bridges
  EXPECT_EQ(splash::cohesion_covariate(0.0, 0.01), 0.0);
  EXPECT_THROW(splash::cohesion_covariate(-1.0, 0.01), splash::Error);
}

TEST(Event, ThePapersModelCarriesTheMoistDemDistributions) {
  // ralaiarisoa2022.toml copies dem2d-moist's [distributions] (the paper gives means only): a refit of
  // dem2d-moist must be copied over too.
  const splash::EventLaws* paper = splash::Model::builtin("ralaiarisoa2022").event_laws();
  const splash::EventLaws* dem = splash::Model::builtin("dem2d-moist").event_laws();
  ASSERT_TRUE(paper && dem);
  auto same = [](const splash::LinearPredictor& a, const splash::LinearPredictor& b) {
    return a.c0 == b.c0 && a.c_ln_fr == b.c_ln_fr && a.c_sin == b.c_sin && a.c_cohesion == b.c_cohesion;
  };
  EXPECT_TRUE(same(paper->rebound_logit, dem->rebound_logit));
  EXPECT_TRUE(same(paper->rebound_angle_deg, dem->rebound_angle_deg));
  EXPECT_TRUE(same(paper->ln_speed, dem->ln_speed));
  EXPECT_TRUE(same(paper->ejection_angle_deg, dem->ejection_angle_deg));
  EXPECT_EQ(paper->e_cv, dem->e_cv);
  EXPECT_EQ(paper->rebound_angle_sd_deg, dem->rebound_angle_sd_deg);
  EXPECT_EQ(paper->count, dem->count);
  EXPECT_EQ(paper->ln_speed_sd, dem->ln_speed_sd);
  EXPECT_EQ(paper->ejection_angle_sd_deg, dem->ejection_angle_sd_deg);
  EXPECT_EQ(paper->speed_angle_correlation, dem->speed_angle_correlation);
  EXPECT_EQ(paper->ejecta_rise, dem->ejecta_rise);
}

/// E[v_z] of the ejecta that rise (v_z >= min_vz) and the share that does, by a midpoint rule on a
/// fine grid of (ln speed, angle) with the families' own densities: independent of rise_cut.hpp.
std::pair<double, double> brute_force_rising_ejecta(const splash::EventFamilies& f, double rho) {
  constexpr int n = 3000;
  const double pi = family_checks::pi, mu = f.ejection_speed.mu, sigma = f.ejection_speed.sigma;
  const double sd_given_speed = f.ejection_angle.sigma * std::sqrt(1.0 - rho * rho);
  double rising = 0.0, vz = 0.0, all = 0.0;
  for (int i = 0; i < n; ++i) {
    const double z = -8.0 + 16.0 * (i + 0.5) / n, speed = std::exp(mu + sigma * z), pz = std::exp(-0.5 * z * z);
    const splash::TruncatedNormal angle{f.ejection_angle.mu + rho * f.ejection_angle.sigma * z, sd_given_speed, 0.0, pi};
    all += pz;
    for (int j = 0; j < n; ++j) {
      const double a = pi * (j + 0.5) / n, v = speed * std::sin(a);
      if (v < f.min_ejecta_vz) continue;
      const double w = pz * splash::pdf(angle, a) * (pi / n);
      rising += w;
      vz += w * v;
    }
  }
  return {vz / rising, rising / all};
}

TEST(Event, TheRiseCutDrawsEjectaThatRiseAndKeepsTheCountsMean) {
  // With ejecta_rise = 1 d an ejectum needs v_z >= sqrt(2): the moments' E[v_z] of the ejecta is that
  // of the families cut there, which an independent integration gives to 1e-4 (the grid's error);
  // the count keeps Eq. 10's mean (grains that rise are what it counts); check_impact asserts the cut
  // on every sampled ejectum.
  const splash::Model model = rising_test_model().with_range_policy(splash::RangePolicy::extrapolate);
  const splash::Bed bed = model.bed(0.0, 0.0);
  const double rho = model.event_laws()->speed_angle_correlation;
  for (const auto& [fr, theta] : {std::pair{15.0, 10.0 * deg}, std::pair{40.0, 12.0 * deg}, std::pair{80.0, 60.0 * deg}}) {
    SCOPED_TRACE("Fr = " + std::to_string(fr));
    const splash::EventFamilies f = bed.families(fr, theta);
    EXPECT_DOUBLE_EQ(f.min_ejecta_vz, std::sqrt(2.0));
    const auto [vz, share] = brute_force_rising_ejecta(f, rho);
    EXPECT_LT(share, 0.99);  // the cut removes something at each of these impacts
    const splash::EventMoments m = bed.moments(fr, theta);
    EXPECT_NEAR(m.ejection_vz.mean / vz, 1.0, 1e-4);
    EXPECT_GT(m.ejection_vz.mean, std::sqrt(2.0));
    EXPECT_NEAR(m.ejecta_count.mean, bed.ejecta(fr, theta).n_ej, 1e-12);
  }
  // Without the cut (the same model otherwise) the mean v_z is lower: the cut is what moved it.
  EXPECT_LT(test_event_model().bed(0.0, 0.0).moments(40.0, 12.0 * deg).ejection_vz.mean,
            bed.moments(40.0, 12.0 * deg).ejection_vz.mean);
}

TEST(Event, ARiseFewEjectaReachStopsTheEventAtItsCandidateBudget) {
  // A cut at 200 d (v_z >= 20 sqrt(g d)) that the test model's ejecta (median speed near 4) almost
  // never reach: each ejectum then runs through its 64 candidates, most blocks of eight without one
  // that rises, and the event stops short, flagged. Every ejectum that is kept rises; the sampler
  // ends; the count falls far below Eq. 10's.
  std::string text = test_model;
  text.replace(text.find("speed_angle_correlation = -0.4"), 30, "speed_angle_correlation = -0.4\nrise = 200.0");
  const splash::Bed bed = splash::Model::from_toml(text, "event-test-high-rise.toml").bed(0.0, 0.0);
  const double fr = 40.0, theta = 12.0 * deg, min_vz = std::sqrt(400.0);
  splash::Generator g(8);
  int kept = 0, limited = 0;
  for (int i = 0; i < 2000; ++i) {
    const splash::SplashEvent ev = bed.sample(fr, theta, g);
    for (const auto& v : ev.ejecta) EXPECT_GE(v.z, min_vz) << "event " << i;
    kept += static_cast<int>(ev.ejecta.size());
    limited += ev.energy_limited;
  }
  const double n_ej = bed.ejecta(fr, theta).n_ej;
  EXPECT_GT(n_ej, 1.0);
  EXPECT_LT(kept, 0.05 * 2000 * n_ej) << "the cut let through more than it can";
  EXPECT_GT(limited, 1500) << "events that stopped short must say so";
}

TEST(Event, TheEnergyBoundHoldsWhereItBinds) {
  // Just above the threshold at normal incidence the rebound leaves little energy: the bound must cut
  // the ejecta, never the event's energy balance (checked in check_impact's loop).
  const splash::Bed bed = test_event_model().bed(0.0, 0.0);
  splash::Generator g(5);
  for (int i = 0; i < 100000; ++i) {
    const double fr = 12.5 + 0.001 * i;
    const splash::SplashEvent ev = bed.sample(fr, 90.0 * deg, g);
    double energy = ev.rebound ? ev.e * ev.e * fr * fr : 0.0;
    for (const auto& v : ev.ejecta) energy += v.x * v.x + v.z * v.z;
    ASSERT_LE(energy, fr * fr * (1.0 + 1e-12)) << "event " << i;
  }
}

TEST(Event, TheSameSeedGivesTheSameEventsAndBatchesEqualScalarCalls) {
  const splash::Bed bed = test_event_model().bed(0.0, 0.0);
  std::vector<double> fr, theta;
  for (int i = 0; i < 500; ++i) {
    fr.push_back(5.0 + 0.2 * i);
    theta.push_back((10.0 + (i % 80)) * deg);
  }
  splash::Generator g1(42), g2(42);
  splash::EventBatch batch;
  bed.sample(fr.size(), fr.data(), theta.data(), g1, batch);
  ASSERT_EQ(batch.size(), fr.size());
  for (std::size_t i = 0; i < fr.size(); ++i) {
    const splash::SplashEvent ev = bed.sample(fr[i], theta[i], g2);
    ASSERT_EQ(ev.rebound, batch.rebound[i] != 0) << i;
    ASSERT_EQ(ev.rebound_velocity.x, batch.rebound_vx[i]) << i;
    ASSERT_EQ(ev.rebound_velocity.z, batch.rebound_vz[i]) << i;
    ASSERT_EQ(ev.ejecta.size(), batch.ejecta_count(i)) << i;
    ASSERT_EQ(ev.energy_limited, batch.energy_limited[i] != 0) << i;
    for (std::size_t k = 0; k < ev.ejecta.size(); ++k) {
      ASSERT_EQ(ev.ejecta[k].x, batch.ejecta_vx[batch.ejecta_begin[i] + k]);
      ASSERT_EQ(ev.ejecta[k].z, batch.ejecta_vz[batch.ejecta_begin[i] + k]);
    }
  }
  EXPECT_GT(batch.ejecta_vx.size(), 1000u);  // the comparison covered many ejecta
  EXPECT_EQ(g1.next(), g2.next());           // and both consumed the same draws
}

TEST(Event, AReusedEventIsTheEventDrawnAfresh) {
  // sample(fr, theta, g, event) replaces everything of the event it is given: a rebound with many
  // ejecta followed by impacts without either leaves no trace of the first.
  const splash::Bed bed = test_event_model().bed(0.0, 0.0);
  splash::Generator g1(7), g2(7);
  splash::SplashEvent reused;
  int changed_state = 0;
  for (int i = 0; i < 400; ++i) {
    const double fr = i % 2 ? 80.0 : 1.0, theta = (10.0 + (i % 80)) * deg;  // many ejecta, then none
    const splash::SplashEvent fresh = bed.sample(fr, theta, g1);
    const bool had_ejecta = !reused.ejecta.empty(), had_rebound = reused.rebound;
    bed.sample(fr, theta, g2, reused);
    changed_state += (had_ejecta && fresh.ejecta.empty()) || (had_rebound && !fresh.rebound);
    ASSERT_EQ(reused.rebound, fresh.rebound) << i;
    ASSERT_EQ(reused.e, fresh.e) << i;
    ASSERT_EQ(reused.rebound_velocity.x, fresh.rebound_velocity.x) << i;
    ASSERT_EQ(reused.rebound_velocity.z, fresh.rebound_velocity.z) << i;
    ASSERT_EQ(reused.energy_limited, fresh.energy_limited) << i;
    ASSERT_EQ(reused.ejecta.size(), fresh.ejecta.size()) << i;
    for (std::size_t k = 0; k < fresh.ejecta.size(); ++k) {
      ASSERT_EQ(reused.ejecta[k].x, fresh.ejecta[k].x);
      ASSERT_EQ(reused.ejecta[k].z, fresh.ejecta[k].z);
    }
  }
  EXPECT_GT(changed_state, 50) << "the loop must go from events with ejecta or a rebound to events without";
}

TEST(Event, ThreadsWithAGeneratorEachDrawWhatTheyWouldAlone) {
  // One Bed shared by four threads, each with its own generator: the events of each equal those its
  // generator gives alone, so a run depends on the seeds, not on the threads.
  const splash::Bed bed = splash::Model::builtin("dem2d-dry").bed(0.0, 0.0);
  const std::vector<double> fr(20000, 40.0), theta(20000, 12.0 * deg);
  auto run = [&](std::uint64_t seed, splash::EventBatch& out) {
    splash::Generator g(seed);
    bed.sample(fr.size(), fr.data(), theta.data(), g, out);
  };
  std::vector<splash::EventBatch> parallel(4), alone(4);
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < 4; ++t) threads.emplace_back(run, 100 + t, std::ref(parallel[t]));
  for (auto& t : threads) t.join();
  for (std::size_t t = 0; t < 4; ++t) {
    run(100 + t, alone[t]);
    EXPECT_EQ(parallel[t].ejecta_vx, alone[t].ejecta_vx) << "thread " << t;
    EXPECT_EQ(parallel[t].rebound_vz, alone[t].rebound_vz) << "thread " << t;
  }
  EXPECT_NE(parallel[0].ejecta_vx, parallel[1].ejecta_vx);
}

TEST(Event, MeansAreTheMomentsMeansAndTheirFluxes) {
  // SplashMeans against EventMoments of the same impact: the means are the moments' (the same sums),
  // the momenta their products, the momenta together the moments' momentum out, the energies together
  // the moments' energy ratio; the rebound's energy from its velocity moments (quadrature over the
  // rebound angle) equals P Fr^2 E[e^2] / 2 from e's closed forms.
  for (const auto& model : models_with_distributions()) {
    SCOPED_TRACE(model.name());
    const splash::Bed bed = model.with_range_policy(splash::RangePolicy::extrapolate).bed(0.0, 0.0);
    for (const auto& [fr, theta] : {std::pair{40.0, 12.0 * deg}, std::pair{90.0, 35.0 * deg}}) {
      const splash::EventMoments m = bed.moments(fr, theta);
      const splash::SplashMeans a = bed.means(fr, theta);
      const double p = m.rebound_probability, n = m.ejecta_count.mean;
      EXPECT_DOUBLE_EQ(a.rebound_probability, p);
      EXPECT_DOUBLE_EQ(a.rebound_velocity.x, m.rebound_vx.mean);
      EXPECT_DOUBLE_EQ(a.rebound_velocity.z, m.rebound_vz.mean);
      EXPECT_DOUBLE_EQ(a.ejecta_count, n);
      EXPECT_DOUBLE_EQ(a.ejecta_velocity.x, m.ejection_vx.mean);
      EXPECT_DOUBLE_EQ(a.ejecta_velocity.z, m.ejection_vz.mean);
      EXPECT_NEAR(a.rebound_momentum.x, p * m.rebound_vx.mean, 1e-12 * fr);
      EXPECT_NEAR(a.ejecta_momentum.z, n * m.ejection_vz.mean, 1e-12 * fr);
      EXPECT_NEAR(a.rebound_momentum.x + a.ejecta_momentum.x, m.momentum_out.x, 1e-12 * fr);
      EXPECT_NEAR(a.rebound_momentum.z + a.ejecta_momentum.z, m.momentum_out.z, 1e-12 * fr);
      EXPECT_DOUBLE_EQ(a.impact_energy, 0.5 * fr * fr);
      EXPECT_DOUBLE_EQ(a.impact_momentum.x, m.momentum_in.x);
      EXPECT_NEAR((a.rebound_energy + a.ejecta_energy) / a.impact_energy, m.energy_ratio, 1e-12);
      const double e2 = m.e.variance + m.e.mean * m.e.mean;
      EXPECT_NEAR(a.rebound_energy, 0.5 * p * fr * fr * e2, 1e-6 * a.rebound_energy);
      EXPECT_LT(a.rebound_energy + a.ejecta_energy, a.impact_energy);  // the bed takes the rest
    }
  }
}

TEST(Event, MeansOverArraysAreTheScalarCallsAndCheckEveryElementFirst) {
  const splash::Bed bed = test_event_model().bed(0.0, 0.0);
  const double fr[] = {30.0, 60.0, 90.0}, theta[] = {10.0 * deg, 20.0 * deg, 40.0 * deg};
  splash::SplashMeans out[3];
  bed.means(3, fr, theta, out);
  for (int i = 0; i < 3; ++i) {
    const splash::SplashMeans one = bed.means(fr[i], theta[i]);
    EXPECT_EQ(out[i].ejecta_energy, one.ejecta_energy);
    EXPECT_EQ(out[i].rebound_momentum.x, one.rebound_momentum.x);
  }
  const double bad_theta[] = {10.0 * deg, 2.0, 40.0 * deg};  // 2 rad is beyond pi/2
  splash::SplashMeans untouched[3];
  untouched[0].ejecta_count = -1.0;
  try {
    bed.means(3, fr, bad_theta, untouched);
    ADD_FAILURE() << "theta = 2 rad was taken";
  } catch (const splash::Error& e) {
    EXPECT_NE(std::string(e.what()).find("theta[1]"), std::string::npos) << e.what();
  }
  EXPECT_EQ(untouched[0].ejecta_count, -1.0) << "an element was written before the bad one was found";
}

TEST(Event, MeansOverANarrowSpeedDistributionAreThoseOfItsCentre) {
  const splash::Bed bed = test_event_model().bed(0.0, 0.0);
  const splash::SplashMeans one = bed.means(30.0, 25.0 * deg);
  const splash::SplashMeans avg = bed.means(splash::TruncatedNormal{30.0, 1e-4, 0.0, 1e9}, 25.0 * deg);
  EXPECT_NEAR(avg.rebound_momentum.x, one.rebound_momentum.x, 1e-5);
  EXPECT_NEAR(avg.ejecta_momentum.z, one.ejecta_momentum.z, 1e-5);
  EXPECT_NEAR(avg.rebound_energy, one.rebound_energy, 1e-3);
  EXPECT_NEAR(avg.ejecta_energy, one.ejecta_energy, 1e-3);
  EXPECT_NEAR(avg.impact_energy, one.impact_energy, 1e-3);
}

TEST(Event, MomentsOverANarrowSpeedDistributionAreThoseOfItsCentre) {
  // A truncated normal of sd 1e-4 around Fr = 30: the averaged moments must equal the one-impact moments.
  const splash::Bed bed = test_event_model().bed(0.0, 0.0);
  const splash::EventMoments one = bed.moments(30.0, 25.0 * deg);
  const splash::EventMoments avg = bed.moments(splash::TruncatedNormal{30.0, 1e-4, 0.0, 1e9}, 25.0 * deg);
  EXPECT_NEAR(avg.rebound_probability, one.rebound_probability, 1e-6);
  EXPECT_NEAR(avg.e.mean, one.e.mean, 1e-6);
  EXPECT_NEAR(avg.ejecta_count.mean, one.ejecta_count.mean, 1e-4);
  EXPECT_NEAR(avg.ejecta_count.variance, one.ejecta_count.variance, 1e-3);
  EXPECT_NEAR(avg.ejection_vz.mean, one.ejection_vz.mean, 1e-6);
  EXPECT_NEAR(avg.energy_ratio, one.energy_ratio, 1e-6);
}

TEST(Event, MomentsOverASpeedDistributionMatchSampledImpacts) {
  // Fr log-normal (median 50, log sd 0.3, so that the energy bound rarely binds): draw Fr, then the
  // event; the averaged moments are the population's, per rebound and per ejected grain.
  const splash::Bed bed = test_event_model().with_range_policy(splash::RangePolicy::extrapolate).bed(0.0, 0.0);
  const splash::LogNormal speeds{std::log(50.0), 0.3};
  const double theta = 15.0 * deg;
  const splash::EventMoments m = bed.moments(speeds, theta);
  const splash::SplashMeans means = bed.means(speeds, theta);
  splash::Generator g(9);
  Tally count, e, vz, rebound_px, ejecta_energy, impact_energy;
  for (int i = 0; i < 200000; ++i) {
    const double fr = splash::sample(speeds, g);
    const splash::SplashEvent ev = bed.sample(fr, theta, g);
    count.add(static_cast<double>(ev.ejecta.size()));
    if (ev.rebound) e.add(ev.e);
    rebound_px.add(ev.rebound ? ev.rebound_velocity.x : 0.0);
    double energy = 0.0;
    for (const auto& v : ev.ejecta) {
      vz.add(v.z);
      energy += 0.5 * (v.x * v.x + v.z * v.z);
    }
    ejecta_energy.add(energy);
    impact_energy.add(0.5 * fr * fr);
  }
  expect_mean(count, m.ejecta_count, "ejecta count");
  expect_mean(e, m.e, "e");
  expect_mean(vz, m.ejection_vz, "ejection v_z");
  // The means per impact of the population: E[P v_x], not P E[v_x] at the mean speed.
  expect_mean(rebound_px, {means.rebound_momentum.x, rebound_px.variance().first}, "rebound momentum x");
  expect_mean(ejecta_energy, {means.ejecta_energy, ejecta_energy.variance().first}, "ejecta energy");
  expect_mean(impact_energy, {means.impact_energy, impact_energy.variance().first}, "impact energy");
}

/// The count's mean and variance, the rebound probability and e's mean per rebound over impacts whose
/// Fr follows `speeds`, from one-impact moments by composite Simpson in s over [s_lo, s_hi] cut at the
/// bed's threshold (fr_of and density_of: Fr and the density of s, up to a constant).
template <typename Fr, typename Density>
std::array<double, 4> mixture_by_simpson(const splash::Bed& bed, double theta, double s_lo, double s_hi, double s_c,
                                         Fr&& fr_of, Density&& density_of) {
  double weight = 0.0, n1 = 0.0, n2 = 0.0, p = 0.0, pe = 0.0;
  for (const auto& [a, b] : {std::pair{s_lo, std::fmin(s_c, s_hi)}, std::pair{std::fmax(s_c, s_lo), s_hi}}) {
    if (!(b > a)) continue;
    const int intervals = 2000;
    const double h = (b - a) / intervals;
    for (int i = 0; i <= intervals; ++i) {
      const double s = a + i * h;
      const double w = h / 3.0 * (i == 0 || i == intervals ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0)) * density_of(s);
      const double fr = fr_of(s);
      if (!(w > 0.0) || fr <= 0.0) continue;
      const splash::EventMoments m = bed.moments(fr, theta);
      weight += w;
      n1 += w * m.ejecta_count.mean;
      n2 += w * (m.ejecta_count.variance + m.ejecta_count.mean * m.ejecta_count.mean);
      p += w * m.rebound_probability;
      pe += w * m.rebound_probability * m.e.mean;
    }
  }
  const double mean = n1 / weight;
  return {mean, n2 / weight - mean * mean, p / weight, pe / p};
}

TEST(Event, MomentsOverSpeedDistributionsEqualIntegralsOfOneImpactsMoments) {
  // Each family of impact speeds against an independent integral of the one-impact moments: Simpson's
  // rule on 2 x 2000 intervals, in ln Fr for the log-normal, in Fr for the truncated normal, and in
  // s = sqrt(Fr / mean) for the exponential (whose ln Fr terms are singular at Fr = 0), each cut at
  // the threshold Fr_c. The count's variance over an exponential is where integrating in u = F(Fr)
  // was 0.3 % off; the bound here is 1e-6 relative.
  const splash::Bed bed = test_event_model().with_range_policy(splash::RangePolicy::extrapolate).bed(0.0, 0.0);
  const double theta = 20.0 * deg, fr_c = bed.fr_c();
  const auto expect_equal = [&](const splash::ImpactSpeeds& speeds, const std::array<double, 4>& ref,
                                const char* what) {
    const splash::EventMoments m = bed.moments(speeds, theta);
    const double got[] = {m.ejecta_count.mean, m.ejecta_count.variance, m.rebound_probability, m.e.mean};
    const char* names[] = {"count mean", "count variance", "rebound probability", "e mean"};
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(got[k], ref[k], 1e-6 * std::fabs(ref[k])) << what << ": " << names[k];
  };
  const double mu = std::log(40.0), sigma = 0.6;
  expect_equal(splash::LogNormal{mu, sigma},
               mixture_by_simpson(bed, theta, mu - 9.0 * sigma, mu + 9.0 * sigma, std::log(fr_c),
                                  [](double s) { return std::exp(s); },
                                  [&](double s) { return std::exp(-0.5 * std::pow((s - mu) / sigma, 2)); }),
               "log-normal");
  expect_equal(splash::TruncatedNormal{30.0, 12.0, 5.0, 200.0},
               mixture_by_simpson(bed, theta, 5.0, 30.0 + 9.0 * 12.0, fr_c, [](double s) { return s; },
                                  [](double s) { return std::exp(-0.5 * std::pow((s - 30.0) / 12.0, 2)); }),
               "truncated normal");
  // Truncated six sd above its centre: the mass sits in the first few Fr above the cut.
  expect_equal(splash::TruncatedNormal{10.0, 5.0, 40.0, HUGE_VAL},
               mixture_by_simpson(bed, theta, 40.0, 80.0, fr_c, [](double s) { return s; },
                                  [](double s) { return std::exp(18.0 - 0.5 * std::pow((s - 10.0) / 5.0, 2)); }),
               "truncated normal's tail");
  const double mean = 25.0;
  expect_equal(splash::Exponential{mean},
               mixture_by_simpson(bed, theta, 0.0, std::sqrt(60.0), std::sqrt(fr_c / mean),
                                  [&](double s) { return mean * s * s; },
                                  [](double s) { return 2.0 * s * std::exp(-s * s); }),
               "exponential");
}

TEST(Event, UncorrelatedSpeedsHaveTheLogNormalsClosedForm) {
  // With rho = 0 the speed is log-normal: E[v] = exp(mu + sigma^2 / 2), and a rebound angle centred on
  // 90 deg and independent of e has E[cos] = 0 by symmetry.
  std::string text = test_model;
  text.replace(text.find("-0.4"), 4, "0.0");
  text.replace(text.find("e_angle_correlation = -0.6"), 26, "e_angle_correlation = 0.0");
  text.replace(text.find("angle_deg = [20.0, 2.0, 40.0]"), 29, "angle_deg = [90.0, 0.0, 0.0]");
  const splash::Bed bed = splash::Model::from_toml(text, "uncorrelated.toml").bed(0.0, 0.0);
  const double fr = 30.0, theta = 30.0 * deg;
  const double mu = 0.8 + 0.15 * std::log(fr) - 0.2 * std::sin(theta);
  const splash::EventMoments m = bed.moments(fr, theta);
  EXPECT_NEAR(m.ejection_speed.mean, std::exp(mu + 0.125), 1e-12);
  EXPECT_NEAR(m.ejection_speed.variance, (std::exp(0.25) - 1.0) * std::exp(2.0 * mu + 0.25), 1e-10);
  EXPECT_NEAR(m.rebound_angle.mean, 90.0 * deg, 1e-9);
  EXPECT_NEAR(m.rebound_vx.mean, 0.0, 1e-9);
}

TEST(Event, TheRiseCutsRedrawsRarelyRunOut) {
  // The sampler draws an ejectum up to 64 times before the event stops ejecting (event.cpp). Over the
  // calibrated range of every shipped model with a rise cut, wherever it ejects, the share of draws
  // that rise (rise_cut.hpp, the moments' integral) must keep 64 misses below 1e-11 (what event.cpp,
  // event.hpp and docs/distributions.md say).
  int cut_models = 0;
  for (const auto& name : splash::Model::builtin_names()) {
    const splash::Model model = splash::Model::builtin(name).with_range_policy(splash::RangePolicy::extrapolate);
    if (!model.event_laws() || model.event_laws()->ejecta_rise == 0.0) continue;
    ++cut_models;
    SCOPED_TRACE(name);
    const splash::CalibratedRange& range = model.range();
    const splash::Bed bed = model.bed(range.co.hi, range.omega.hi);
    const double rho = model.event_laws()->speed_angle_correlation;
    double lowest = 1.0;
    for (double fr = range.fr.lo; fr <= range.fr.hi; fr += 0.25) {
      for (double theta = range.theta.lo; theta <= range.theta.hi + 1e-12; theta += 1.0 * deg) {
        if (bed.ejecta(fr, theta).n_ej <= 0.0) continue;
        const splash::EventFamilies f = bed.families(fr, theta);
        const double mu = f.ejection_speed.mu, sigma = f.ejection_speed.sigma;
        const double share = splash::detail::rising_fraction(
            splash::detail::ejectum_pair(mu, sigma, f.ejection_angle.mu, f.ejection_angle.sigma, rho, f.min_ejecta_vz),
            [&](double z) { return std::exp(mu + sigma * z); });
        lowest = std::fmin(lowest, share);
      }
    }
    EXPECT_LT(std::pow(1.0 - lowest, 64), 1e-11) << "lowest share that rises " << lowest;
    std::printf("%s: lowest share of ejecta draws that rise %.3f, 64 misses %.2g\n", name.c_str(), lowest,
                std::pow(1.0 - lowest, 64));
  }
  EXPECT_GE(cut_models, 1);
}

TEST(Event, ErrorsNameTheProblem) {
  const splash::Bed means_only = splash::Model::builtin("beladjine2007").bed(0.0, 0.0);
  splash::Generator g(1);
  try {
    means_only.sample(20.0, 0.3, g);
    FAIL() << "a model without distributions sampled";
  } catch (const splash::Error& e) {
    EXPECT_NE(std::string(e.what()).find("gives means only"), std::string::npos) << e.what();
  }
  const splash::Bed bed = test_event_model().bed(0.0, 0.0);
  const double fr[] = {20.0, -1.0};
  const double theta[] = {0.3, 0.3};
  splash::EventBatch batch;
  try {
    bed.sample(2, fr, theta, g, batch);
    FAIL() << "a negative Froude number sampled";
  } catch (const splash::Error& e) {
    EXPECT_NE(std::string(e.what()).find("Fr[1]"), std::string::npos) << e.what();
  }
  EXPECT_THROW(bed.moments(splash::TruncatedNormal{20.0, 5.0, -1.0, 100.0}, 0.3), splash::Error);
}

TEST(Event, TheLargestImpactsTakenGiveFiniteMomentsAndEventsThatFitInMemory) {
  // Fr <= 1e4 and theta >= 1e-6 rad (validate.hpp) bound every event: N_ej grows like Fr, so the
  // count stays a few thousand grains, and e_z = A_z / sin(theta) - B_z stays finite.
  constexpr double max_fr = 1e4, min_theta = 1e-6;
  for (const auto& shipped : models_with_distributions()) {
    SCOPED_TRACE(shipped.name());
    const splash::Model model = shipped.with_range_policy(splash::RangePolicy::extrapolate);
    for (const splash::Bed& bed : {model.bed(0.0, 0.0), model.bed(1000.0, 0.01)}) {
      for (double theta : {min_theta, 12.0 * deg, 90.0 * deg}) {
        const splash::EventMoments m = bed.moments(max_fr, theta);  // throws if any moment overflowed
        EXPECT_LT(m.ejecta_count.mean + 10.0 * std::sqrt(m.ejecta_count.variance), 1e5) << theta;
        splash::Generator g(3);
        EXPECT_LT(bed.sample(max_fr, theta, g).ejecta.size(), 100000u) << theta;
      }
      splash::Generator g(3);
      EXPECT_THROW(bed.sample(std::nextafter(max_fr, 2.0 * max_fr), 0.3, g), splash::Error);
      EXPECT_THROW(bed.sample(20.0, std::nextafter(min_theta, 0.0), g), splash::Error);
    }
    EXPECT_TRUE(std::isfinite(model.rebound(min_theta).e_z));
  }
}

TEST(Event, MomentsThatWouldOverflowAreAnErrorAndSoIsASpeedDistributionBeyondTheLargestFr) {
  // Every coefficient within its bound (ln_speed's: 20), the bed beyond any the model was fitted on:
  // the cohesion covariate of Co = 1e300 is 690, and e^(20 x 690) overflows.
  std::string huge_speeds = test_model;
  const std::string ln_speed = "ln_speed = [0.8, 0.15, -0.2]";
  huge_speeds.replace(huge_speeds.find(ln_speed), ln_speed.size(), "ln_speed = [0.8, 0.15, -0.2, 20.0]");
  const splash::Model model = splash::Model::from_toml(huge_speeds, "huge.toml").with_range_policy(splash::RangePolicy::extrapolate);
  try {
    model.bed(1e300, 0.5).moments(40.0, 0.3);
    FAIL() << "moments of a mean ejection speed of e^13800 were returned";
  } catch (const splash::Error& e) {
    EXPECT_NE(std::string(e.what()).find("the event's moments overflow"), std::string::npos) << e.what();
  }
  const splash::Bed bed = test_event_model().bed(0.0, 0.0);
  EXPECT_NO_THROW(bed.moments(splash::LogNormal{std::log(30.0), 0.3}, 0.3));
  try {
    bed.moments(splash::LogNormal{std::log(30.0), 40.0}, 0.3);
    FAIL() << "a log-normal with sigma = 40 was integrated";
  } catch (const splash::Error& e) {
    EXPECT_NE(std::string(e.what()).find("of its impacts above Fr = 1e4, the largest impact Froude number the laws take"), std::string::npos)
        << e.what();
  }
}

TEST(Event, ModelFilesWithBrokenDistributionsAreRefused) {
  expect_each_edit_refused(
      test_model,
      {
          {"angle_sd_deg = 30.0\ne_angle", "angle_sd_deg = -3.0\ne_angle", "angle_sd_deg"},
          {"e_angle_correlation = -0.6", "", "e_angle_correlation"},
          {"probability_logit = [-4.0, 2.5, -1.5]", "probability_logit = [-4.0, 2.5]", "three or four numbers"},
          {"count = \"negative_binomial\"", "count = \"geometric\"", "unknown count family"},
          {"speed_angle_correlation = -0.4", "speed_angle_correlation = 1.0", "in (-1, 1)"},
          {"count_shape = 6.0\n", "", "count_shape"},
          {"e_cv = 0.3", "e_cv = 0.3\nspread = 1", "unknown key"},
          {"speed_angle_correlation = -0.4", "speed_angle_correlation = -0.4\nrise = -1.0", "rise"},
          // Values far beyond any fit, each refused with its line (issue reproducers):
          {"ln_speed = [0.8, 0.15, -0.2]", "ln_speed = [1e308, 0.15, -0.2]", "distributions.ejecta.ln_speed: value 1e+308 is out of range: must be in [-20, 20]"},
          {"speed_angle_correlation = -0.4", "speed_angle_correlation = -0.4\nrise = 1e300", "must be in [0, 1000] (grain diameters)"},
          {"angle_sd_deg = 30.0\ne_angle", "angle_sd_deg = 1e300\ne_angle", "must be in (0, 1000] degrees"},
          {"ln_speed_sd = 0.5", "ln_speed_sd = 1e-300", "must be in [1e-6, 10]"},
          {"e_cv = 0.3", "e_cv = 1e9", "must be in (0, 10]"},
          {"count_shape = 6.0", "count_shape = 1e300", "must be in (0, 1e12]"},
          {"probability_logit = [-4.0, 2.5, -1.5]", "probability_logit = [-4.0, 2e3, -1.5]", "must be in [-1000, 1000]"},
          {"[distributions.rebound]", "[distributions]\nfamily = \"dem\"\n[distributions.rebound]", "unknown distribution family"},
      });
}

}  // namespace
