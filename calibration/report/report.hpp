// A calibration's report: fit.json, the figures and report.md that the scripts beside this file
// (sec3_report.py, sec4_report.py, events_report.py) draw from the results and the fit, through the
// library's Python package so that they evaluate the laws with the library itself.
#ifndef REPORT_REPORT_HPP
#define REPORT_REPORT_HPP

#include "fit/calibration.hpp"

#include <stdexcept>
#include <string>
#include <vector>

namespace report {

/// A report script that failed (python3-matplotlib missing, or the script's own error).
class ReportError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Writes DIR/fit.json and has the scripts draw DIR's figures and report.md: Sec. III's (a dry fit) or
/// Sec. IV's (a wet one, with the `checks` folders, beds not fitted on, set against the law), and,
/// with distributions, DEM histograms against events sampled from the model at `model_path` (written
/// to DIR/model-sample as a results folder). The calibration's cross-validation, when it has one,
/// goes into fit.json ("validation"). Throws ReportError if a script fails.
void write_report(const fit::Calibration& c, const std::string& model_path, const std::string& dir,
                  const std::vector<std::string>& checks);

}  // namespace report

#endif
