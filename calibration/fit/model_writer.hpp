// Writes fitted laws as a model file (schema splash-model/1, docs/model-format.md) carrying its
// provenance: the campaign files and their hashes, the tool version, the date and the DEM parameters.
#ifndef FIT_MODEL_WRITER_HPP
#define FIT_MODEL_WRITER_HPP

#include "cohesive_fit.hpp"
#include "dry_fit.hpp"
#include "event_fit.hpp"
#include "results/run_manifest.hpp"

#include <string>
#include <utility>
#include <vector>

namespace fit {

/// One results folder a model was fitted to: where it is, what ran, and the impacts' span.
struct FittedRun {
  std::string folder;        ///< as given to the fit (the model's refit command names it)
  results::RunManifest run;  ///< its run.toml
  std::pair<double, double> fr{0.0, 0.0};         ///< lowest and highest impact Froude number
  std::pair<double, double> theta_deg{0.0, 0.0};  ///< lowest and highest impact angle, degrees
};

/// The folder's run with the span of its impacts.
FittedRun fitted_run(const std::string& folder, const results::RunManifest& run,
                     const std::vector<results::ImpactRecord>& impacts);

/// The model file text for a dry-bed fit of one run's results, named `name`, dated `date` (YYYY-MM-DD),
/// with the [distributions] of `events` when it is given.
std::string dry_model_toml(const std::string& name, const DryFit& fit, const EventFit* events, const FittedRun& run,
                           const std::string& date);

/// The model file text for a wet-bed fit of the results of `runs` (the combined law of Eqs. 22-24;
/// parameters the campaigns could not constrain are the paper's, and say so).
std::string moist_model_toml(const std::string& name, const CohesiveFit& fit, const EventFit* events,
                             const std::vector<FittedRun>& runs, const std::string& date);

}  // namespace fit

#endif
