// The calibration pipeline (calibration/fit/calibration.hpp): results folders in, a model out, with
// the fit library alone (no engine), and the folders it refuses.
#include "fit/calibration.hpp"
#include "fit/summary.hpp"
#include "results/tables.hpp"

#include <splash/model.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace {

namespace fs = std::filesystem;
const std::string results_dir = SPLASH_SOURCE_DIR "/results/";

std::string error_of(const std::vector<std::string>& folders) {
  try {
    fit::calibrate(folders, "x", 0, "2026-12-18");
  } catch (const results::ResultsError& e) {
    return e.what();
  }
  return "";
}

TEST(Calibration, ADryFolderGivesALoadableModelAndItsSummary) {
  // paper-sec3-surface: one packing, 2000 impacts on a dry bed (docs/reproduction/sec3.md).
  const fit::Calibration c = fit::calibrate({results_dir + "paper-sec3-surface"}, "dem2d-test", 0, "2026-12-18");
  ASSERT_TRUE(c.dry.has_value());
  EXPECT_FALSE(c.wet.has_value());
  EXPECT_EQ(c.records.size(), 2000u);
  EXPECT_TRUE(c.dry_packings.fits.empty());  // one packing: no spread between packings
  ASSERT_TRUE(c.events.has_value()) << c.events_problem;
  const splash::Model m = splash::Model::from_toml(splash::detail::write_model_toml(c.model), "dem2d-test.toml");
  EXPECT_EQ(m.name(), "dem2d-test");
  // The model carries the fit's values to six digits (the six of the file).
  EXPECT_NEAR(m.rebound_law().A, c.dry->A.value, 5e-6 * c.dry->A.value);
  EXPECT_NEAR(m.ejecta_law().fr_c0, c.dry->fr_c.value, 5e-6 * c.dry->fr_c.value);
  EXPECT_EQ(m.range().fr.hi, 80.0);  // the campaign's impacts: Fr 5 to 80
  const auto json = fit::summary_json(c, "dem2d-test.toml");
  EXPECT_EQ(json.at("campaign"), "paper-sec3-surface");
  EXPECT_EQ(json.at("A").at("value").get<double>(), c.dry->A.value);
  EXPECT_NE(fit::summary_text(c, "dem2d-test.toml").find("2000 impacts"), std::string::npos);
}

TEST(Calibration, FoldersThatCannotBeFittedTogetherAreRefused) {
  EXPECT_EQ(error_of({results_dir + "paper-sec3-surface", results_dir + "paper-sec3-beds"}),
            "a dry fit takes one results folder (several are fitted together only for wet beds)");
  const fs::path empty = fs::path(testing::TempDir()) / "not-results";
  fs::create_directories(empty);
  EXPECT_EQ(error_of({empty.string()}),
            (empty / "run.toml").string() + ": missing: " + empty.string() + " is not a results folder of this version");
  // A folder whose run.toml is there but whose tables hold no impacts.
  const fs::path bare = fs::path(testing::TempDir()) / "no-impacts";
  fs::create_directories(bare);
  fs::copy_file(results_dir + "paper-sec3-surface/run.toml", bare / "run.toml", fs::copy_options::overwrite_existing);
  EXPECT_EQ(error_of({bare.string()}), bare.string() + " holds no impacts");
}

TEST(Calibration, RunManifestErrorsNameTheFileLineAndKey) {
  const fs::path folder = fs::path(testing::TempDir()) / "bad-run";
  fs::create_directories(folder);
  std::ifstream in(results_dir + "paper-sec3-surface/run.toml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text.replace(text.find("mu = 0.5"), 8, "mu = -0.5");
  std::ofstream(folder / "run.toml") << text;
  try {
    results::read_manifest(folder.string());
    FAIL() << "a negative friction coefficient was read";
  } catch (const results::ResultsError& e) {
    EXPECT_NE(std::string(e.what()).find("run.toml:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("bed[0].mu: value -0.5 is out of range: must be >= 0"), std::string::npos) << e.what();
  }
}

}  // namespace
