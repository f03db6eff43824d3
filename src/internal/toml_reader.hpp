// Strict reading of one TOML table with errors that name the file, the line and the key path. Shared
// by the model file reader (this library) and the campaign reader (calibration); include it only
// where toml++ is compiled header-only. `ErrorT` is constructed as ErrorT(file, line, key, problem).
#ifndef SPLASH_SRC_TOML_READER_HPP
#define SPLASH_SRC_TOML_READER_HPP

#include "toml.hpp"

#include "validate.hpp"

#include <splash/model.hpp>  // Interval

#include <cmath>
#include <functional>
#include <initializer_list>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

namespace splash::detail {

inline int line_of(const toml::node& node) { return static_cast<int>(node.source().begin.line); }

/// Walks one table of the file, remembering which keys were read so that the rest can be refused as
/// unknown (a misspelt key must not silently fall back to a default).
template <typename ErrorT>
class TableReader {
 public:
  TableReader(const std::string& origin, const toml::table& table, std::string path)
      : origin_(origin), table_(table), path_(std::move(path)) {}

  [[noreturn]] void fail(const toml::node* node, std::string_view key, const std::string& problem) const {
    const int line = node ? line_of(*node) : line_of(table_);
    throw ErrorT(origin_, line, key_path(key), problem);
  }

  std::string key_path(std::string_view key) const {
    if (path_.empty()) return std::string(key);
    if (key.empty()) return path_;
    return path_ + "." + std::string(key);
  }

  const toml::node* find(std::string_view key) {
    read_.emplace_back(key);
    return table_.get(key);
  }

  const toml::node& require(std::string_view key) {
    const toml::node* node = find(key);
    if (!node) fail(nullptr, key, "missing (required key)");
    return *node;
  }

  std::string string(std::string_view key) {
    const toml::node& node = require(key);
    if (!node.is_string()) fail(&node, key, "expected a string, found " + type_name(node));
    return *node.value<std::string>();
  }

  std::string optional_string(std::string_view key) {
    const toml::node* node = find(key);
    if (!node) return {};
    if (!node->is_string()) fail(node, key, "expected a string, found " + type_name(*node));
    return *node->value<std::string>();
  }

  /// true or false, `fallback` when the key is absent.
  bool boolean_or(std::string_view key, bool fallback) {
    const toml::node* node = find(key);
    if (!node) return fallback;
    if (!node->is_boolean()) fail(node, key, "expected true or false");
    return *node->value<bool>();
  }

  /// A finite number satisfying `rule` (described by `rule_text` in the error).
  double number(std::string_view key, const std::function<bool(double)>& rule, std::string_view rule_text) {
    const toml::node& node = require(key);
    return check_number(node, key, rule, rule_text);
  }

  double check_number(const toml::node& node, std::string_view key, const std::function<bool(double)>& rule,
                      std::string_view rule_text) const {
    if (!node.is_number()) fail(&node, key, "expected a number, found " + type_name(node));
    const double x = *node.value<double>();
    if (!std::isfinite(x) || !rule(x)) {
      fail(&node, key, "value " + format_number(x) + " is out of range: must be " + std::string(rule_text));
    }
    return x;
  }

  /// [lo, hi] with lo <= hi, both satisfying `rule`.
  Interval interval(std::string_view key, const std::function<bool(double)>& rule, std::string_view rule_text) {
    const toml::node& node = require(key);
    const toml::array* array = node.as_array();
    if (!array || array->size() != 2) fail(&node, key, "expected an array of two numbers [low, high]");
    const double lo = check_number(*array->get(0), key, rule, rule_text);
    const double hi = check_number(*array->get(1), key, rule, rule_text);
    if (lo > hi) fail(&node, key, "low end " + format_number(lo) + " exceeds high end " + format_number(hi));
    return {lo, hi};
  }

  const toml::table* subtable(std::string_view key, bool required) {
    const toml::node* node = required ? &require(key) : find(key);
    if (!node) return nullptr;
    if (!node->is_table()) fail(node, key, "expected a table, found " + type_name(*node));
    return node->as_table();
  }

  /// Refuses every key that was not read.
  void reject_unknown(std::initializer_list<std::string_view> expected) const {
    for (auto&& [key, node] : table_) {
      bool known = false;
      for (const auto& r : read_) known = known || r == key.str();
      if (!known) {
        std::string list;
        for (auto e : expected) list += (list.empty() ? "" : ", ") + std::string(e);
        fail(&node, key.str(), "unknown key (expected one of: " + list + ")");
      }
    }
  }

  const toml::table& table() const { return table_; }
  const std::string& origin() const { return origin_; }

 private:
  static std::string type_name(const toml::node& node) {
    std::ostringstream os;
    os << node.type();
    return os.str();
  }

  const std::string& origin_;
  const toml::table& table_;
  std::string path_;
  std::vector<std::string> read_;
};

}  // namespace splash::detail

#endif
