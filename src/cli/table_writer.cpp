#include "table_writer.hpp"

#include "provenance.hpp"
#include "validate.hpp"  // format_number: the library's shortest round-trip text for a double

#include <splash/errors.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <ostream>

namespace splash::cli {
namespace {

std::string rounded(double x) {
  std::array<char, 32> buf{};
  std::snprintf(buf.data(), buf.size(), "%.6g", x);
  return buf.data();
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

/// "[lo, hi]" with each end written by `number`, appended piece by piece (GCC 12's -Wrestrict misreads
/// the concatenated form).
std::string bracketed(double lo, double hi, std::string (*number)(double)) {
  std::string out = "[";
  out += number(lo);
  out += ", ";
  out += number(hi);
  return out += ']';
}

/// A cell as text for a table (numbers rounded to 6 digits) or CSV (every digit, `number`).
std::string cell_text(const Cell& cell, std::string (*number)(double)) {
  if (const auto* x = std::get_if<double>(&cell)) return number(*x);
  if (const auto* s = std::get_if<std::string>(&cell)) return *s;
  if (const auto* b = std::get_if<bool>(&cell)) return *b ? "yes" : "no";
  if (const auto* r = std::get_if<NumberRange>(&cell)) return bracketed(r->lo, r->hi, number);
  return "-";
}

std::string exact(double x) { return detail::format_number(x); }

std::string json_value(const Cell& cell) {
  if (const auto* x = std::get_if<double>(&cell)) return json_number(*x);
  if (const auto* s = std::get_if<std::string>(&cell)) return json_string(*s);
  if (const auto* b = std::get_if<bool>(&cell)) return *b ? "true" : "false";
  if (const auto* r = std::get_if<NumberRange>(&cell)) return bracketed(r->lo, r->hi, json_number);
  return "null";
}

}  // namespace

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      std::array<char, 8> buf{};
      std::snprintf(buf.data(), buf.size(), "\\u%04x", c);
      out += buf.data();
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string json_number(double x) { return std::isfinite(x) ? detail::format_number(x) : "null"; }

std::string csv_provenance_line(const std::string& model) {
  std::string line = std::string("# ") + program_version;
  if (!model.empty()) line += ", model " + model;
  return line + '\n';
}

Format parse_format(std::string_view text) {
  if (text == "table") return Format::table;
  if (text == "csv") return Format::csv;
  if (text == "json") return Format::json;
  throw Error("--format '" + std::string(text) + "': expected table, csv or json");
}

TableWriter::TableWriter(std::vector<std::string> columns, std::string model)
    : columns_(std::move(columns)), model_(std::move(model)) {}

void TableWriter::add_row(std::vector<Cell> row) { rows_.push_back(std::move(row)); }

void TableWriter::write(std::ostream& out, Format format) const {
  switch (format) {
    case Format::table: write_table(out); break;
    case Format::csv: write_csv(out); break;
    case Format::json: write_json(out); break;
  }
}

void TableWriter::write_table(std::ostream& out) const {
  std::vector<std::vector<std::string>> text;
  std::vector<std::size_t> width;
  std::vector<bool> text_column(columns_.size(), false);  // text reads best left-aligned, numbers right
  for (const auto& c : columns_) width.push_back(c.size());
  for (const auto& row : rows_) {
    auto& line = text.emplace_back();
    for (std::size_t i = 0; i < row.size(); ++i) {
      line.push_back(cell_text(row[i], rounded));
      width[i] = std::max(width[i], line.back().size());
      text_column[i] = !std::holds_alternative<double>(row[i]);
    }
  }
  auto emit = [&](const std::vector<std::string>& cells) {
    for (std::size_t i = 0; i < cells.size(); ++i) {
      if (i) out << "  ";
      const std::string pad(width[i] - cells[i].size(), ' ');
      if (text_column[i]) {
        out << cells[i] << (i + 1 < cells.size() ? pad : "");
      } else {
        out << pad << cells[i];
      }
    }
    out << '\n';
  };
  emit(columns_);
  for (const auto& line : text) emit(line);
}

void TableWriter::write_csv(std::ostream& out) const {
  out << csv_provenance_line(model_);
  for (std::size_t i = 0; i < columns_.size(); ++i) out << (i ? "," : "") << csv_field(columns_[i]);
  out << '\n';
  for (const auto& row : rows_) {
    for (std::size_t i = 0; i < row.size(); ++i) {
      out << (i ? "," : "");
      out << csv_field(cell_text(row[i], exact));
    }
    out << '\n';
  }
}

void TableWriter::write_json(std::ostream& out) const {
  out << "{\"program\": \"splash\", \"version\": " << json_string(SPLASH_VERSION_STRING) << ", \"commit\": "
      << json_string(build_commit);
  if (!model_.empty()) out << ", \"model\": " << json_string(model_);
  out << ", \"rows\": [";
  for (std::size_t r = 0; r < rows_.size(); ++r) {
    out << (r ? ",\n " : "\n ") << "{";
    for (std::size_t i = 0; i < columns_.size(); ++i) {
      out << (i ? ", " : "") << json_string(columns_[i]) << ": ";
      out << json_value(rows_[r][i]);
    }
    out << "}";
  }
  out << (rows_.empty() ? "]}\n" : "\n]}\n");
}

}  // namespace splash::cli
