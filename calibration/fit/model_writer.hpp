// Writes fitted laws as a model file (schema splash-model/1, docs/model-format.md) carrying its
// provenance: the campaign files and their hashes, the tool version, the date and the DEM parameters.
#ifndef FIT_MODEL_WRITER_HPP
#define FIT_MODEL_WRITER_HPP

#include "campaign/spec.hpp"
#include "cohesive_fit.hpp"
#include "dry_fit.hpp"
#include "event_fit.hpp"

#include <string>
#include <vector>

namespace fit {

/// The model file text for a dry-bed fit of `spec`'s results, named `name`, dated `date` (YYYY-MM-DD),
/// with the [distributions] of `events` when it is given.
std::string dry_model_toml(const std::string& name, const DryFit& fit, const EventFit* events,
                           const campaign::CampaignSpec& spec, const std::string& date);

/// The model file text for a wet-bed fit of the results of `specs` (the combined law of Eqs. 22-24;
/// parameters the campaigns could not constrain are the paper's, and say so).
std::string moist_model_toml(const std::string& name, const CohesiveFit& fit, const EventFit* events,
                             const std::vector<campaign::CampaignSpec>& specs, const std::string& date);

}  // namespace fit

#endif
