// Writes rows of named columns as an aligned table, CSV or JSON: the one output path of every command.
// CSV starts with a comment line naming the program, its commit and the model (readers skip it with
// pandas' comment="#", numpy's default, R's comment.char = "#"); JSON is an object with the same
// provenance beside its "rows".
#ifndef SPLASH_CLI_TABLE_WRITER_HPP
#define SPLASH_CLI_TABLE_WRITER_HPP

#include <iosfwd>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace splash::cli {

enum class Format { table, csv, json };

/// Parses "table", "csv" or "json"; throws splash::Error otherwise.
Format parse_format(std::string_view text);

/// A closed interval of numbers, [lo, hi] (a calibrated range).
struct NumberRange {
  double lo = 0.0, hi = 0.0;
};
/// A cell that states nothing (a model without a DOI): "-" in a table or CSV, null in JSON.
struct NoValue {};

/// What a cell holds, each written as its format types it: JSON gets numbers, strings, booleans,
/// arrays and null; a table and CSV get text ("yes"/"no", "[lo, hi]", "-").
using Cell = std::variant<double, std::string, bool, NumberRange, NoValue>;

/// "# splash 0.1.0 (commit 1a2b3c4d5e6f), model NAME" and a newline (no model part when `model` is
/// empty): the first line of every CSV output.
std::string csv_provenance_line(const std::string& model);

/// A JSON number (every digit; null for NaN and infinities, which JSON lacks) and a JSON string.
std::string json_number(double x);
std::string json_string(const std::string& s);

class TableWriter {
 public:
  /// `model`: the name of the model the rows come from, written with the provenance (empty: none).
  explicit TableWriter(std::vector<std::string> columns, std::string model = {});
  void add_row(std::vector<Cell> row);
  /// CSV and JSON carry every digit (shortest text that reads back to the same double); the table
  /// rounds to 6 significant digits for reading.
  void write(std::ostream& out, Format format) const;

 private:
  void write_table(std::ostream& out) const;
  void write_csv(std::ostream& out) const;
  void write_json(std::ostream& out) const;
  std::vector<std::string> columns_;
  std::string model_;
  std::vector<std::vector<Cell>> rows_;
};

}  // namespace splash::cli

#endif
