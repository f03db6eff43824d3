// A fitted model as the runtime's model file contents (src/internal/model_contents.hpp): the laws,
// distributions and standard errors of a fit, and its provenance (the runs' campaign files and hashes,
// the tool, the date, the DEM parameters, the refit command and the fit's diagnostics in
// [source.fit], docs/model-format.md). The runtime's writer writes it; nothing here knows the format.
#ifndef FIT_FITTED_MODEL_HPP
#define FIT_FITTED_MODEL_HPP

#include "cohesive_fit.hpp"
#include "dry_fit.hpp"
#include "event_fit.hpp"
#include "results/run_manifest.hpp"

#include "model_contents.hpp"  // src/internal: what a model file holds

#include <string>
#include <utility>
#include <vector>

namespace fit {

struct CrossValidation;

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

/// The model of a dry-bed fit of one run's results, named `name`, dated `date` (YYYY-MM-DD), with the
/// [distributions] of `events` and the skill of `validation` ([source.fit.validation]) when given.
splash::detail::ModelContents dry_model(const std::string& name, const DryFit& fit, const EventFit* events,
                                        const FittedRun& run, const std::string& date,
                                        const CrossValidation* validation = nullptr);

/// The model of a wet-bed fit of the results of `runs` (the combined law in the fit's form, schema 2
/// and its [uncertainty.band] included; parameters the campaigns could not constrain are the paper's,
/// and [source.fit] says which).
splash::detail::ModelContents moist_model(const std::string& name, const CohesiveFit& fit, const EventFit* events,
                                          const std::vector<FittedRun>& runs, const std::string& date,
                                          const CrossValidation* validation = nullptr);

}  // namespace fit

#endif
