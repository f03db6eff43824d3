// What a calibration says to a person and to its report: the tables `splash-calibrate fit` prints
// (the laws beside the paper's values, each packing alone, the distributions' goodness of fit) and
// fit.json, which the report scripts (calibration/report/) draw from.
#ifndef FIT_SUMMARY_HPP
#define FIT_SUMMARY_HPP

#include "calibration.hpp"
#include "cross_validation.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace fit {

/// The printed summary of a calibration whose model was written to `model_path`.
std::string summary_text(const Calibration& c, const std::string& model_path);

/// fit.json of a calibration whose model was written to `model_path` (docs/calibration.md, "Reports").
nlohmann::ordered_json summary_json(const Calibration& c, const std::string& model_path);

/// The printed skill of a cross-validation: by fold kind, quantity and regime.
std::string validation_text(const CrossValidation& v);

/// A cross-validation as JSON: its skills and every point (fit.json's "validation").
nlohmann::ordered_json validation_json(const CrossValidation& v);

}  // namespace fit

#endif
