// Model files (docs/model-format.md): a valid file round-trips into the laws, and every kind of
// broken file gives one error naming the file, the line and the key.
#include <splash/splash.hpp>

#include <gtest/gtest.h>

#include <regex>
#include <string>
#include <tuple>

namespace {

const std::string valid = R"(schema = "splash-model/1"
name = "test"
description = "a test model"

[source]
kind = "calibration"
citation = "unit test"
tool = "splash-calibrate 0.1.0"
campaign_sha256 = "abc"

[source.dem]
k_n = 2e5

[rebound]
A = 0.9
B = 0.7
A_z = 0.31
B_z = 0.11

[ejecta]
Fr_c0 = 10
alpha = 0.5

[cohesion]
Co_c0 = 4.0
Omega0 = 0.01
beta_Frc = 0.4
beta_N0 = 0.45
delta_Frc = 0.125
delta_N0 = 0.11

[range]
Fr = [5.0, 100.0]
theta_deg = [10, 90]
Co = [0.0, 500.0]
Omega = [0.0, 0.1]

[uncertainty.ejecta]
alpha = 0.02
[uncertainty.cohesion]
beta_Frc = 0.03
)";

/// `valid` with the first occurrence of `from` replaced by `to`.
std::string edited(const std::string& from, const std::string& to) {
  std::string text = valid;
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

/// The error for `text`, or "" if it loaded.
std::string load_error(const std::string& text) {
  try {
    splash::Model::from_toml(text, "models/test.toml");
  } catch (const splash::ModelFileError& e) {
    return e.what();
  }
  return "";
}

TEST(ModelFile, ValidFileRoundTrips) {
  const auto m = splash::Model::from_toml(valid, "models/test.toml");
  EXPECT_EQ(m.name(), "test");
  EXPECT_EQ(m.origin(), "models/test.toml");
  EXPECT_EQ(m.source().kind, "calibration");
  EXPECT_EQ(m.rebound_law().A, 0.9);
  EXPECT_EQ(m.rebound_law().B_z, 0.11);
  EXPECT_EQ(m.ejecta_law().fr_c0, 10.0);  // an integer is accepted for a number
  EXPECT_EQ(m.cohesion_law()->beta_n0, 0.45);
  EXPECT_EQ(m.cohesion_law()->co_c0_n0, 0.0);  // absent: the law's one break
  EXPECT_EQ(m.range().fr.lo, 5.0);
  EXPECT_DOUBLE_EQ(m.range().theta.lo, splash::radians(10.0));
  EXPECT_EQ(m.uncertainty("ejecta.alpha"), 0.02);
  EXPECT_EQ(m.uncertainty("cohesion.beta_Frc"), 0.03);
  EXPECT_FALSE(m.uncertainty("rebound.A").has_value());
  bool has_dem = false;
  // Numbers as the shortest text that reads back to the same value (src/internal/toml.hpp).
  for (const auto& [k, v] : m.source().details) has_dem = has_dem || (k == "dem.k_n" && v == "2e+05");
  EXPECT_TRUE(has_dem) << "provenance entries are kept";
}

TEST(ModelFile, SlopeBreakOfItsOwnIsRead) {
  std::string text = edited("Co_c0 = 4.0", "Co_c0 = 4.0\nCo_c0_N0 = 7.5");
  text.replace(text.find("[uncertainty.cohesion]"), 22, "[uncertainty.cohesion]\nCo_c0_N0 = 0.5");
  const splash::Model m = splash::Model::from_toml(text, "models/test.toml");
  EXPECT_EQ(m.cohesion_law()->co_c0_n0, 7.5);
  EXPECT_EQ(m.cohesion_law()->co_c0, 4.0);
  EXPECT_EQ(m.uncertainty("cohesion.Co_c0_N0"), 0.5);
}

TEST(ModelFile, BadTomlNamesFileAndLine) {
  const std::string err = load_error(edited("A = 0.9", "A = = 0.9"));
  EXPECT_TRUE(std::regex_search(err, std::regex("^models/test.toml:15: not valid TOML"))) << err;
}

TEST(ModelFile, ABareKeyBeyondAsciiIsRefusedWithItsLineWhereverItStands) {
  // toml++ 3.3.0 reaches undefined behaviour on such a key (fixed upstream after it): the project
  // refuses it before parsing (src/internal/toml.hpp), so the error does not depend on the compiler.
  for (const auto& [from, to, line] : {std::tuple{"A = 0.9", "A\u00e9 = 0.9", 15}, std::tuple{"k_n = 2e5", "\u00b5 = 2e5", 12},
                                       std::tuple{"[rebound]", "[r\u00e9bound]", 14}}) {
    const std::string err = load_error(edited(from, to));
    EXPECT_TRUE(std::regex_search(err, std::regex("^models/test.toml:" + std::to_string(line) + ": not valid TOML: a character beyond ASCII")))
        << to << ": " << err;
  }
  // A quote where no string may begin (after a number: a fuzzing finding) opens none.
  EXPECT_NE(load_error(edited("A = 0.9", "A = 0.9\"\"\"\u00e9\"\"\"")).find("test.toml:15: not valid TOML: a character beyond ASCII"),
            std::string::npos);
  // A backslash before it, in either kind of basic string, is an invalid escape toml++ 3.3.0 does not
  // report safely (fuzzing findings).
  for (const char* escaped : {"description = \"caf\\\u00e9\"", "description = \"\"\"(\u00e9 \\\u00e9\"\"\""}) {
    EXPECT_NE(load_error(edited("description = \"a test model\"", escaped)).find("test.toml:3: not valid TOML: a character beyond ASCII"),
              std::string::npos)
        << escaped;
  }
  // After a line-ending backslash, and in a file broken elsewhere (the error is found on the file
  // with its strings masked, so toml++ reports it without meeting the byte): fuzzing findings.
  EXPECT_NE(load_error(edited("description = \"a test model\"", "description = \"\"\"a \\\n   \u00e9\"\"\"")).find("test.toml:3: not valid TOML: a character beyond ASCII"),
            std::string::npos);
  EXPECT_TRUE(std::regex_search(load_error(edited("A = 0.9", "A = 0.9 = \"\u00e9\"")), std::regex("^models/test.toml:15: not valid TOML")));
  // Beyond ASCII where TOML allows it: in strings of each kind, quoted keys and comments.
  EXPECT_EQ(load_error(edited("description = \"a test model\"", "description = \"Ralaiarisoa, P\u00e9rez \\\" \u00e9\" # \u00e9")), "");
  EXPECT_EQ(load_error(edited("campaign_sha256 = \"abc\"", "\"caf\u00e9\" = 'd\u00e9j\u00e0'\nnote = \"\"\"\u00e9 \"\" \u00e9\"\"\"\nlit = \'\'\'\u00e9\'\'\'")), "");
  EXPECT_NE(load_error(edited("campaign_sha256 = \"abc\"", "note = \"\"\"\u00e9\"\"\"\n\u00e9 = 1")).find("test.toml:10: not valid TOML: a character beyond ASCII"),
            std::string::npos);
}

TEST(ModelFile, MissingKeyNamesTableLineAndKey) {
  const std::string err = load_error(edited("alpha = 0.5\n", ""));
  EXPECT_EQ(err, "models/test.toml:20: ejecta.alpha: missing (required key)");
}

TEST(ModelFile, WrongTypeNamesLineAndKey) {
  const std::string err = load_error(edited("B = 0.7", "B = \"0.7\""));
  EXPECT_EQ(err, "models/test.toml:16: rebound.B: expected a number, found string");
}

TEST(ModelFile, ValueOutOfRangeNamesLineKeyAndRule) {
  const std::string err = load_error(edited("alpha = 0.5", "alpha = -0.5"));
  EXPECT_EQ(err, "models/test.toml:22: ejecta.alpha: value -0.5 is out of range: must be > 0");
  EXPECT_NE(load_error(edited("Omega0 = 0.01", "Omega0 = 1.5")).find("cohesion.Omega0"), std::string::npos);
  EXPECT_NE(load_error(edited("Co_c0 = 4.0", "Co_c0 = 4.0\nCo_c0_N0 = 0")).find("cohesion.Co_c0_N0: value 0 is out of range: must be > 0"),
            std::string::npos);
  EXPECT_NE(load_error(edited("theta_deg = [10, 90]", "theta_deg = [10, 100]")).find("range.theta_deg"),
            std::string::npos);
  EXPECT_NE(load_error(edited("Fr = [5.0, 100.0]", "Fr = [50.0, 10.0]")).find("exceeds high end"), std::string::npos);
  // A - B < 0 would make the rebound negative at normal incidence.
  EXPECT_NE(load_error(edited("B = 0.7", "B = 0.95")).find("rebound.B: A - B"), std::string::npos);
}

TEST(ModelFile, RestitutionAboveOneInTheCalibratedRangeIsRefused) {
  // A = 1.1, B = 0.7: e(10 deg) = 1.1 - 0.7 sin(10 deg) = 0.978 is fine; from 5 deg, e = 1.039 is not.
  const std::string steep = edited("A = 0.9", "A = 1.1");
  EXPECT_EQ(load_error(steep), "");
  std::string from5 = steep;
  from5.replace(from5.find("theta_deg = [10, 90]"), 20, "theta_deg = [5, 90]");
  EXPECT_EQ(load_error(from5), "models/test.toml:15: rebound.A: e = A - B sin(theta) = 1.0389909800766395 exceeds 1 at "
                               "the lowest calibrated angle, 5 deg");
  // Extrapolated below its range, the model gives no negative ejecta: 1 - e^2 is clipped at zero.
  const auto m = splash::Model::from_toml(steep, "steep.toml").with_range_policy(splash::RangePolicy::extrapolate);
  EXPECT_EQ(m.ejecta(50.0, splash::radians(1.0), 0.0, 0.0).n0, 0.0);
}

TEST(ModelFile, UnknownSchemaIsRefused) {
  const std::string err = load_error(edited("splash-model/1", "splash-model/9"));
  EXPECT_EQ(err, "models/test.toml:1: schema: unknown schema \"splash-model/9\" (this library reads \"splash-model/1\" and "
                 "\"splash-model/2\")");
}

TEST(ModelFile, SchemaTwoTermsNeedSchemaTwo) {
  // A version-1 file means the paper's laws: a term of version 2 in it is refused, not read.
  EXPECT_EQ(load_error(edited("alpha = 0.5", "alpha = 0.5\nonset_width = 0.5")),
            "models/test.toml:23: ejecta.onset_width: needs schema = \"splash-model/2\" (this file declares \"splash-model/1\")");
  const std::string smooth = edited("[cohesion]", "[cohesion]\nform = \"smooth_power_laws\"");
  EXPECT_NE(load_error(smooth).find("cohesion.form: needs schema"), std::string::npos) << load_error(smooth);
  // Declared, they load; the smooth form needs exponents > 0 (its factors tend to 1 as Co -> 0).
  std::string v2 = smooth;
  v2.replace(v2.find("splash-model/1"), 14, "splash-model/2");
  EXPECT_EQ(load_error(v2), "");
  EXPECT_EQ(splash::Model::from_toml(v2, "v2.toml").cohesion_law()->form, splash::CohesionForm::smooth_power_laws);
  v2.replace(v2.find("beta_N0 = 0.45"), 14, "beta_N0 = 0.0");
  EXPECT_NE(load_error(v2).find("cohesion.beta_N0: value 0 is out of range: must be > 0 (form smooth_power_laws)"), std::string::npos) << load_error(v2);
  EXPECT_NE(load_error(edited("alpha = 0.5", "alpha = 0.5\nonset_width = -1")).find("needs schema"), std::string::npos);
}

TEST(ModelFile, UnknownKeyIsRefusedNotIgnored) {
  const std::string err = load_error(edited("alpha = 0.5", "alpha = 0.5\nalfa = 0.6"));
  EXPECT_EQ(err, "models/test.toml:23: ejecta.alfa: unknown key (expected one of: Fr_c0, alpha, onset_width, "
                 "threshold_angle_exponent, cohesive_threshold_angle_shift, onset_scale)");
  EXPECT_NE(load_error(edited("[uncertainty.ejecta]\nalpha", "[uncertainty.ejecta]\nbeta")).find("uncertainty.ejecta.beta"),
            std::string::npos);
}

TEST(ModelFile, MissingFileIsAModelFileError) {
  try {
    splash::Model::from_file("/nonexistent/x.toml");
    FAIL();
  } catch (const splash::ModelFileError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/x.toml: cannot open the model file");
    EXPECT_EQ(e.line(), 0);
  }
}

TEST(ModelFile, CohesionTableIsOptional) {
  std::string text = valid;
  const auto begin = text.find("[cohesion]");
  text.erase(begin, text.find("[range]") - begin);
  const auto cut = text.find("[uncertainty.cohesion]");
  text.erase(cut);
  const auto m = splash::Model::from_toml(text, "dry.toml");
  EXPECT_FALSE(m.cohesion_law().has_value());
}

}  // namespace
