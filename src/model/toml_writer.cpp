#include "toml_writer.hpp"

#include "validate.hpp"  // format_number: the shortest text that reads back to the same double

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <string_view>
#include <vector>

namespace splash::detail {
namespace {

constexpr std::size_t line_width = 120;  // toml++'s: an array reaching this column breaks into lines

bool is_bare_key(std::string_view key) {
  return !key.empty() && std::all_of(key.begin(), key.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
  });
}

bool is_control(char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; }

std::string string_text(std::string_view s) {
  if (std::none_of(s.begin(), s.end(), [](char c) { return c == '\'' || is_control(c); })) {
    std::string out = "'";  // appended, not concatenated: GCC 12 misreads the latter (-Wrestrict)
    out += s;
    return out += '\'';
  }
  std::string out = "\"";
  for (char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (is_control(c)) {
          char escape[8];
          std::snprintf(escape, sizeof escape, "\\u%04X", static_cast<unsigned>(static_cast<unsigned char>(c)));
          out += escape;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

std::string key_text(std::string_view key) { return is_bare_key(key) ? std::string(key) : string_text(key); }

std::string float_text(double x) {
  std::string text = format_number(x);  // "nan", "inf", "-inf" as TOML spells them
  if (text.find_first_of(".eni") == std::string::npos) text += ".0";
  return text;
}

std::string scalar_text(const toml::node& node) {
  if (const auto* s = node.as_string()) return string_text(s->get());
  if (const auto* f = node.as_floating_point()) return float_text(f->get());
  if (const auto* i = node.as_integer()) return std::to_string(i->get());
  if (const auto* b = node.as_boolean()) return b->get() ? "true" : "false";
  throw std::invalid_argument("toml_text: dates and times are not written");
}

std::string inline_array_text(const toml::array& array) {
  if (array.empty()) return "[]";
  std::string out = "[ ";
  for (std::size_t i = 0; i < array.size(); ++i) {
    if (i > 0) out += ", ";
    const toml::node& item = *array.get(i);
    out += item.is_array() ? inline_array_text(*item.as_array()) : scalar_text(item);
  }
  return out + " ]";
}

/// The array whose '[' stands at `column`, on a line indented by `indent`.
std::string array_text(const toml::array& array, std::size_t column, const std::string& indent) {
  const bool of_arrays = std::any_of(array.begin(), array.end(), [](const toml::node& n) { return n.is_array(); });
  if (!of_arrays) {
    std::string flat = inline_array_text(array);
    if (column + flat.size() < line_width) return flat;
  }
  std::string out = "[";
  for (std::size_t i = 0; i < array.size(); ++i) {
    const toml::node& item = *array.get(i);
    out += "\n" + indent + "    " + (item.is_array() ? inline_array_text(*item.as_array()) : scalar_text(item));
    if (i + 1 < array.size()) out += ",";
  }
  return out + "\n" + indent + "]";
}

std::string value_text(const toml::node& value, std::size_t column, const std::string& indent) {
  return value.is_array() ? array_text(*value.as_array(), column, indent) : scalar_text(value);
}

bool has_values(const toml::table& table) {
  return std::any_of(table.begin(), table.end(), [](const auto& entry) { return !entry.second.is_table(); });
}

/// The table at key path `path` ("" for the root), its values indented by `level` levels, below
/// `printed` ancestors that have headers (toml++'s layout: a header stands one level in per such
/// ancestor, and the table's values stand with it).
void append_table(std::vector<std::string>& lines, const toml::table& table, const std::string& path, std::size_t level,
                  std::size_t printed) {
  const std::string indent(4 * level, ' ');
  for (const auto& [key, value] : table) {
    if (value.is_table()) continue;
    const std::string head = indent + key_text(key.str()) + " = ";
    lines.push_back(head + value_text(value, head.size(), indent));
  }
  for (const auto& [key, value] : table) {
    if (!value.is_table()) continue;
    const toml::table& sub = *value.as_table();
    const std::string sub_path = path.empty() ? key_text(key.str()) : path + "." + key_text(key.str());
    if (!has_values(sub)) {  // no header of its own: its subtables carry the path
      append_table(lines, sub, sub_path, level, printed);
      continue;
    }
    if (!lines.empty()) lines.emplace_back();
    lines.push_back(std::string(4 * printed, ' ') + "[" + sub_path + "]");
    append_table(lines, sub, sub_path, printed, printed + 1);
  }
}

}  // namespace

std::string toml_text(const toml::table& root) {
  std::vector<std::string> lines;
  append_table(lines, root, "", 0, 0);
  std::string out;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (i > 0) out += '\n';
    out += lines[i];
  }
  return out;
}

std::string toml_value_text(const toml::node& value) { return value_text(value, 0, ""); }

}  // namespace splash::detail
