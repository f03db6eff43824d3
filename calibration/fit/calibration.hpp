// A whole calibration: results folders in, a model out. Reads the folders (results files only),
// fits the laws (Sec. III for one dry folder, Sec. IV for wet ones fitted together), each packing of an
// ensemble alone and their spread, the distributions of the splash event, and assembles the model.
// `splash-calibrate fit` calls it, prints its summary and writes its model and report.
#ifndef FIT_CALIBRATION_HPP
#define FIT_CALIBRATION_HPP

#include "cohesive_fit.hpp"
#include "cross_validation.hpp"
#include "dry_fit.hpp"
#include "event_fit.hpp"
#include "fitted_model.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace fit {

/// One fit per packing of an ensemble (no bootstrap): how much of the calibration is one bed's.
template <class Fit>
struct PackingFits {
  std::vector<std::uint64_t> seeds;
  std::vector<Fit> fits;
  /// Packings without enough impacts for a fit of their own: (seed, impacts, why).
  std::vector<std::string> skipped;
};

struct Calibration {
  std::vector<FittedRun> runs;
  std::vector<results::ImpactRecord> records;  ///< every folder's impacts
  /// The laws: a dry fit (one folder without bridges) or a wet one, each with its packings' fits.
  std::optional<DryFit> dry;
  PackingFits<DryFit> dry_packings;
  std::optional<CohesiveFit> wet;
  PackingFits<CohesiveFit> wet_packings;
  /// The distributions, or why they were not fitted (too few records).
  std::optional<EventFit> events;
  std::string events_problem;
  std::optional<CrossValidation> validation;  ///< when asked for (`validate`)
  splash::detail::ModelContents model;        ///< with the validation's skill when there is one
};

/// Calibrates the model `name` (dated `date`, YYYY-MM-DD) on the results `folders` with `bootstrap`
/// refits for the errors. Throws results::ResultsError for folders that cannot be fitted together (not
/// results folders, empty, several dry ones, stiffnesses or rises that differ) and FitError when a
/// law cannot be fitted. With `validate`, also cross-validates the laws (cross_validate) and records
/// the skill in the model, whose refit command then says --validate. Wet beds are fitted with the law
/// `wet_law`.
Calibration calibrate(const std::vector<std::string>& folders, const std::string& name, int bootstrap,
                      const std::string& date, bool validate = false, WetLaw wet_law = WetLaw::smooth);

}  // namespace fit

#endif
