#include "table_writer.hpp"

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

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace

Format parse_format(std::string_view text) {
  if (text == "table") return Format::table;
  if (text == "csv") return Format::csv;
  if (text == "json") return Format::json;
  throw Error("--format '" + std::string(text) + "': expected table, csv or json");
}

TableWriter::TableWriter(std::vector<std::string> columns) : columns_(std::move(columns)) {}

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
      line.push_back(std::holds_alternative<double>(row[i]) ? rounded(std::get<double>(row[i])) : std::get<std::string>(row[i]));
      width[i] = std::max(width[i], line.back().size());
      text_column[i] = std::holds_alternative<std::string>(row[i]);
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
  for (std::size_t i = 0; i < columns_.size(); ++i) out << (i ? "," : "") << csv_field(columns_[i]);
  out << '\n';
  for (const auto& row : rows_) {
    for (std::size_t i = 0; i < row.size(); ++i) {
      out << (i ? "," : "");
      out << (std::holds_alternative<double>(row[i]) ? detail::format_number(std::get<double>(row[i])) : csv_field(std::get<std::string>(row[i])));
    }
    out << '\n';
  }
}

void TableWriter::write_json(std::ostream& out) const {
  out << "[";
  for (std::size_t r = 0; r < rows_.size(); ++r) {
    out << (r ? ",\n " : "\n ") << "{";
    for (std::size_t i = 0; i < columns_.size(); ++i) {
      out << (i ? ", " : "") << json_string(columns_[i]) << ": ";
      const Cell& cell = rows_[r][i];
      if (std::holds_alternative<std::string>(cell)) {
        out << json_string(std::get<std::string>(cell));
      } else {
        const double x = std::get<double>(cell);
        out << (std::isfinite(x) ? detail::format_number(x) : "null");  // JSON has no NaN or infinity
      }
    }
    out << "}";
  }
  out << (rows_.empty() ? "]\n" : "\n]\n");
}

}  // namespace splash::cli
