// The model file writer (src/internal/model_contents.hpp) against the reader: every shipped model,
// read and written again, says exactly what its file says (the same TOML tables, key for key and
// value for value; only comments and layout differ), and loads as the same model.
#include "model_contents.hpp"
#include "toml.hpp"
#include "toml_writer.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace {

std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Where two TOML nodes differ ("" if nowhere). Integers and floats of one value are equal: the reader
/// takes an integer wherever it takes a number.
std::string difference(const toml::node& a, const toml::node& b, const std::string& path) {
  if (a.is_number() && b.is_number()) {
    return *a.value<double>() == *b.value<double>() ? "" : path + ": " + std::to_string(*a.value<double>()) + " != " +
                                                                std::to_string(*b.value<double>());
  }
  if (a.type() != b.type()) return path + ": different types";
  if (const toml::table* ta = a.as_table()) {
    const toml::table& tb = *b.as_table();
    for (auto&& [key, node] : *ta) {
      const toml::node* other = tb.get(key.str());
      if (!other) return path + "." + std::string(key.str()) + ": missing from the written file";
      if (auto d = difference(node, *other, path + "." + std::string(key.str())); !d.empty()) return d;
    }
    for (auto&& [key, node] : tb) {
      if (!ta->get(key.str())) return path + "." + std::string(key.str()) + ": not in the original";
    }
    return "";
  }
  if (const toml::array* aa = a.as_array()) {
    const toml::array& ab = *b.as_array();
    if (aa->size() != ab.size()) return path + ": arrays of different lengths";
    for (std::size_t i = 0; i < aa->size(); ++i) {
      if (auto d = difference(*aa->get(i), *ab.get(i), path + "[" + std::to_string(i) + "]"); !d.empty()) return d;
    }
    return "";
  }
  if (a.is_string()) return *a.value<std::string>() == *b.value<std::string>() ? "" : path + ": strings differ";
  if (a.is_boolean()) return *a.value<bool>() == *b.value<bool>() ? "" : path + ": booleans differ";
  return path + ": a value of a kind model files do not hold";
}

TEST(ModelWriter, EveryShippedModelWritesBackWhatItsFileSays) {
  int models = 0;
  for (const auto& entry : std::filesystem::directory_iterator(SPLASH_MODELS_DIR)) {
    if (entry.path().extension() != ".toml") continue;
    ++models;
    const std::string original = slurp(entry.path());
    const splash::detail::ModelContents data = splash::detail::read_model_toml(original, entry.path().string());
    const std::string written = splash::detail::write_model_toml(data);
    EXPECT_EQ(difference(toml::parse(original), toml::parse(written), entry.path().stem().string()), "") << written;
    // Read back, it is the same model, and writes the same text again.
    const splash::detail::ModelContents again = splash::detail::read_model_toml(written, "written.toml");
    EXPECT_EQ(splash::detail::write_model_toml(again), written);
    EXPECT_EQ(again.source.details, data.source.details);
    EXPECT_EQ(again.range.theta.lo, data.range.theta.lo);
    EXPECT_EQ(again.range.theta.hi, data.range.theta.hi);
  }
  EXPECT_GE(models, 5);
}

TEST(ModelWriter, COMSALTsNoReboundRuleIsWrittenWhenOnAndOnlyThen) {
  std::string original = slurp(std::filesystem::path(SPLASH_MODELS_DIR) / "kok2009.toml");
  EXPECT_EQ(splash::detail::write_model_toml(splash::detail::read_model_toml(original, "kok2009.toml")).find("no_rebound_rule"),
            std::string::npos);
  original.replace(original.find("angle_mean_deg = 50.0"), 21, "angle_mean_deg = 50.0\nno_rebound_rule = true");
  const std::string written = splash::detail::write_model_toml(splash::detail::read_model_toml(original, "rule.toml"));
  EXPECT_EQ(difference(toml::parse(original), toml::parse(written), "kok2009 with the rule"), "") << written;
}

TEST(ModelWriter, ACalibratedModelFileIsExactlyWhatTheWriterWrites) {
  // The files splash-calibrate wrote (their [source] kind is "calibration"), byte for byte: what
  // makes a refit from the committed results reproduce them (tests/calibration/test_refit_shipped.sh).
  int calibrated = 0;
  for (const auto& entry : std::filesystem::directory_iterator(SPLASH_MODELS_DIR)) {
    const std::string original = slurp(entry.path());
    if (entry.path().extension() != ".toml" || original.find("\nkind = 'calibration'\n") == std::string::npos) continue;
    ++calibrated;
    EXPECT_EQ(splash::detail::write_model_toml(splash::detail::read_model_toml(original, "m.toml")), original)
        << entry.path();
  }
  EXPECT_GE(calibrated, 2);
}

TEST(ModelWriter, ArraysOfSmallAndHugeNumbersAreLaidOutByTheirWidth) {
  // toml++ 3.3.0's own formatter estimates a float's width from log10 cast to unsigned, undefined
  // for |x| < 0.1; the project's writer (toml_writer.hpp) measures the text it writes.
  toml::table t{{"small", toml::array{1e-300, 2.0}}, {"tiny", toml::array{5e-324, -1e-5}},
                {"matrix", toml::array{toml::array{1e-6, 0.0}, toml::array{0.0, 1e6}}}};
  t.insert("long", toml::array{});
  for (int i = 0; i < 12; ++i) t["long"].as_array()->push_back(0.123456789012 + i);
  EXPECT_EQ(splash::detail::toml_text(t),
            "long = [\n    0.123456789012,\n    1.123456789012,\n    2.123456789012,\n    3.123456789012,\n"
            "    4.123456789012,\n    5.123456789012,\n    6.123456789012,\n    7.123456789012,\n    8.123456789012,\n"
            "    9.123456789012,\n    10.123456789012,\n    11.123456789012\n]\n"
            "matrix = [\n    [ 1e-06, 0.0 ],\n    [ 0.0, 1e+06 ]\n]\n"
            "small = [ 1e-300, 2.0 ]\ntiny = [ 5e-324, -1e-05 ]");
  const toml::table back = toml::parse(splash::detail::toml_text(t));
  EXPECT_EQ(*back["tiny"][0].value<double>(), 5e-324);
  EXPECT_EQ(*back["long"][11].value<double>(), 11.123456789012);
}

TEST(ModelWriter, NumbersAreWrittenExactly) {
  // The shortest text that reads back to the same double (src/internal/toml.hpp), even for values a
  // fixed precision would round.
  const splash::detail::ModelContents base = splash::detail::read_model_toml(slurp(SPLASH_MODELS_DIR "/ralaiarisoa2022.toml"), "r");
  splash::detail::ModelContents c = base;
  c.ejecta.alpha = 0.1 + 0.2;  // 0.30000000000000004
  c.rebound.B = 1.0 / 3.0;
  c.provenance.push_back({"fit.note", std::string("a \"quoted\" note")});
  c.provenance.push_back({"fit.seeds", std::vector<std::int64_t>{3, 1, 2}});
  const splash::detail::ModelContents back = splash::detail::read_model_toml(splash::detail::write_model_toml(c), "w");
  EXPECT_EQ(back.ejecta.alpha, 0.1 + 0.2);
  EXPECT_EQ(back.rebound.B, 1.0 / 3.0);
  std::map<std::string, std::string> details(back.source.details.begin(), back.source.details.end());
  EXPECT_EQ(details["fit.note"], "a \"quoted\" note");
  EXPECT_EQ(details["fit.seeds"], "[ 3, 1, 2 ]");
}

}  // namespace
