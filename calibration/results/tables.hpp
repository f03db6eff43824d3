// The tables of a results folder (docs/calibration.md, "Results files"): impacts.csv, one row per
// impact, and ejecta.csv, one row per ejected grain. Doubles are written with 17 significant digits, so
// they read back exactly.
#ifndef RESULTS_TABLES_HPP
#define RESULTS_TABLES_HPP

#include "common/input_error.hpp"
#include "records.hpp"

#include <string>
#include <vector>

namespace results {

/// A results folder that cannot be read or written: the message names the file.
class ResultsError : public common::InputError {
 public:
  using InputError::InputError;
};

inline constexpr const char* impacts_header =
    "id,bed,packing,fr,theta_deg,co,omega,x,seed,rebound,e,e_z,rebound_angle_deg,n_ej,end_time,ended_early";
inline constexpr const char* ejecta_header = "id,grain,vx,vz,speed,angle_deg,launch_time";

/// The impacts.csv row of a record (no newline), and the ejecta.csv rows (each with its newline).
std::string impact_row(const ImpactRecord& r);
std::string ejecta_rows(const ImpactRecord& r);

/// Reads a results folder. Lines cut short by an interrupted write are ignored, and ejecta rows of an
/// impact without its impact row (the impact row is written last) are dropped.
std::vector<ImpactRecord> read_results(const std::string& folder);

/// Writes both files afresh, sorted by impact id (via temporary files renamed into place).
void write_results(const std::string& folder, std::vector<ImpactRecord> records);

}  // namespace results

#endif
