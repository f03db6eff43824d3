#include "calibration.hpp"

#include "least_squares.hpp"  // FitError
#include "results/tables.hpp"

#include <algorithm>
#include <iterator>
#include <map>

namespace fit {
namespace {

using RecordsByPacking = std::map<std::uint64_t, std::vector<results::ImpactRecord>>;

template <class Fit, class FitOne>
PackingFits<Fit> fit_each_packing(const RecordsByPacking& by_packing, FitOne fit_one) {
  PackingFits<Fit> out;
  if (by_packing.size() < 2) return out;
  for (const auto& [seed, mine] : by_packing) {
    try {
      out.fits.push_back(fit_one(mine));
      out.seeds.push_back(seed);
    } catch (const FitError& e) {  // e.g. a packing whose impacts have not run yet
      out.skipped.push_back("packing seed " + std::to_string(seed) + ": no fit of its own (" + std::to_string(mine.size()) +
                            " impacts): " + e.what());
    }
  }
  return out;
}

/// The packings' spread in the ensemble's series laws (Eqs. 13-14, 20-21), for each series that three
/// packings or more have fits of.
void add_series_spread(CohesiveFit& f, const PackingFits<CohesiveFit>& packings) {
  for (auto& s : f.series) {
    if (!s.fr_c || !s.n0) continue;
    std::vector<BrokenPowerLaw> fr_c, n0;
    for (const auto& p : packings.fits) {
      for (const auto& q : p.series) {
        if (q.variable != s.variable || q.fixed != s.fixed || !q.fr_c || !q.n0) continue;
        fr_c.push_back(*q.fr_c);
        n0.push_back(*q.n0);
      }
    }
    for (auto [law, laws] : {std::pair{&*s.fr_c, &fr_c}, std::pair{&*s.n0, &n0}}) {
      add_packing_spread(*law, *laws, {&BrokenPowerLaw::plateau, &BrokenPowerLaw::x_c, &BrokenPowerLaw::exponent});
    }
  }
}

/// The rise the campaigns counted ejecta by ([measurement] rise), which the distributions' rise cut
/// takes over so that they draw what the DEM counts; campaigns that count differently cannot be pooled.
double common_rise(const std::vector<FittedRun>& runs) {
  const double rise = runs.front().run.rise;
  for (const auto& r : runs) {
    if (r.run.rise != rise) {
      throw results::ResultsError("campaigns " + runs.front().run.campaign + " and " + r.run.campaign +
                                  " count ejecta at different rises ([measurement] rise): their distributions cannot be pooled");
    }
  }
  return rise;
}

/// The distributions about the fitted rebound (its bond energy on wet beds, of reference content omega0).
void fit_distributions(Calibration& c, const splash::ReboundLaw& rebound, double omega0) {
  try {
    c.events = fit_events(c.records, rebound, omega0, common_rise(c.runs));
  } catch (const FitError& e) {
    c.events_problem = e.what();
  }
}

void calibrate_dry(Calibration& c, const RecordsByPacking& by_packing, int bootstrap) {
  const FittedRun& run = c.runs.front();
  for (const auto& bed : run.run.beds) {
    if (bed.k_n != run.run.beds.front().k_n || bed.dt != run.run.beds.front().dt) {
      throw results::ResultsError(run.folder + ": its beds differ in stiffness; a dry fit pools beds of one stiffness only");
    }
  }
  DryFit f = fit_dry(c.records, bootstrap, run.run.seed);
  c.dry_packings = fit_each_packing<DryFit>(by_packing, [](const auto& r) { return fit_dry(r, 0); });
  add_packing_spread(f, c.dry_packings.fits, {&DryFit::A, &DryFit::B, &DryFit::A_z, &DryFit::B_z, &DryFit::fr_c, &DryFit::alpha});
  fit_distributions(c, splash::ReboundLaw{f.A.value, f.B.value, f.A_z.value, f.B_z.value}, splash::CohesionLaw{}.omega0);
  c.dry = std::move(f);
}

void calibrate_wet(Calibration& c, const RecordsByPacking& by_packing, int bootstrap, WetLaw law) {
  CohesiveFit f = fit_cohesive(c.records, bootstrap, c.runs.front().run.seed, law);
  c.wet_packings = fit_each_packing<CohesiveFit>(by_packing, [law](const auto& r) { return fit_cohesive(r, 0, 1, law); });
  const auto& packings = c.wet_packings.fits;
  add_packing_spread(f, packings,
                     {&CohesiveFit::A, &CohesiveFit::B, &CohesiveFit::A_z, &CohesiveFit::B_z, &CohesiveFit::fr_c0,
                      &CohesiveFit::alpha, &CohesiveFit::co_c0, &CohesiveFit::beta_frc, &CohesiveFit::beta_n0});
  if (f.bond_energy.value > 0.0) add_packing_spread(f, packings, {&CohesiveFit::bond_energy});
  // The floor's spread only where every packing's rebounds have one (0 means none bound there).
  if (f.e_floor.value > 0.0 && std::all_of(packings.begin(), packings.end(), [](const auto& p) { return p.e_floor.value > 0.0; })) {
    add_packing_spread(f, packings, {&CohesiveFit::e_floor});
  }
  if (law == WetLaw::smooth) add_packing_spread(f, packings, {&CohesiveFit::onset_width, &CohesiveFit::gamma});
  // The Omega exponents' spread over the packings whose beds vary in Omega: a packing without such
  // beds keeps the paper's values, which are no sample of it.
  std::vector<CohesiveFit> with_omega;
  std::copy_if(packings.begin(), packings.end(), std::back_inserter(with_omega), [](const auto& p) { return p.omega_fitted; });
  add_packing_spread(f, with_omega, {&CohesiveFit::delta_frc, &CohesiveFit::delta_n0});
  // N0's own break has a spread only where every fit has one (0 means the law's single break).
  if (f.co_c0_n0.value > 0.0 &&
      std::all_of(packings.begin(), packings.end(), [](const auto& p) { return p.co_c0_n0.value > 0.0; })) {
    add_packing_spread(f, packings, {&CohesiveFit::co_c0_n0});
  }
  add_series_spread(f, c.wet_packings);
  fit_distributions(c, splash::ReboundLaw{f.A.value, f.B.value, f.A_z.value, f.B_z.value, f.bond_energy.value, f.e_floor.value},
                    f.omega0);
  c.wet = std::move(f);
}

}  // namespace

Calibration calibrate(const std::vector<std::string>& folders, const std::string& name, int bootstrap,
                      const std::string& date, bool validate, WetLaw wet_law) {
  Calibration c;
  RecordsByPacking by_packing;
  for (const auto& folder : folders) {
    const results::RunManifest run = results::read_manifest(folder);
    std::vector<results::ImpactRecord> r = results::read_results(folder);
    if (r.empty()) throw results::ResultsError(folder + " holds no impacts");
    for (const auto& impact : r) by_packing[impact.packing].push_back(impact);
    c.runs.push_back(fitted_run(folder, run, r));
    c.records.insert(c.records.end(), std::make_move_iterator(r.begin()), std::make_move_iterator(r.end()));
  }
  const bool wet = std::any_of(c.runs.begin(), c.runs.end(), [](const auto& r) { return results::has_wet_beds(r.run); });
  if (wet) {
    calibrate_wet(c, by_packing, bootstrap, wet_law);
  } else if (folders.size() == 1) {
    calibrate_dry(c, by_packing, bootstrap);
  } else {
    throw results::ResultsError("a dry fit takes one results folder (several are fitted together only for wet beds)");
  }
  if (validate) c.validation = cross_validate(c);
  const EventFit* events = c.events ? &*c.events : nullptr;
  const CrossValidation* validation = c.validation ? &*c.validation : nullptr;
  c.model = c.dry ? dry_model(name, *c.dry, events, c.runs.front(), date, validation)
                  : moist_model(name, *c.wet, events, c.runs, date, validation);
  return c;
}

}  // namespace fit
