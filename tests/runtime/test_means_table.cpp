// MeansTable (include/splash/means_table.hpp): Bed::means at its nodes, bilinear between them within a
// stated error of Bed::means at the cells' centres for every shipped model with distributions, and
// the checks of its grid and of its lookups.
#include <splash/means_table.hpp>
#include <splash/units.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace {

constexpr double deg = splash::pi / 180.0;

TEST(MeansTable, GivesBedMeansAtItsNodes) {
  const splash::Bed bed = splash::Model::builtin("dem2d-moist").bed(10.0, 0.01);
  const splash::MeansTable table(bed, 20.0, 120.0, 11, 10.0 * deg, 50.0 * deg, 5);
  for (const auto& [fr, theta] : {std::pair{20.0, 10.0 * deg}, std::pair{50.0, 30.0 * deg}, std::pair{120.0, 50.0 * deg}}) {
    const splash::SplashMeans a = table(fr, theta), b = bed.means(fr, theta);
    EXPECT_NEAR(a.ejecta_energy, b.ejecta_energy, 1e-12 * b.ejecta_energy);
    EXPECT_NEAR(a.rebound_momentum.x, b.rebound_momentum.x, 1e-12 * b.rebound_momentum.x);
    EXPECT_NEAR(a.ejecta_count, b.ejecta_count, 1e-12 * b.ejecta_count);
  }
}

/// The largest error of the table at its cells' centres, relative to the largest value of the field
/// over the grid (a field's own scale: relative errors near zero say nothing).
template <typename Field>
double worst_centre_error(const splash::Bed& bed, const splash::MeansTable& table, std::size_t nf, std::size_t nt,
                          Field field) {
  double worst = 0.0, scale = 0.0;
  for (std::size_t j = 0; j + 1 < nt; j += 3) {
    for (std::size_t i = 0; i + 1 < nf; i += 3) {
      const double fr = table.fr_min() + (table.fr_max() - table.fr_min()) * (i + 0.5) / (nf - 1.0);
      const double theta = table.theta_min() + (table.theta_max() - table.theta_min()) * (j + 0.5) / (nt - 1.0);
      const double exact = field(bed.means(fr, theta));
      worst = std::max(worst, std::abs(field(table(fr, theta)) - exact));
      scale = std::max(scale, std::abs(exact));
    }
  }
  return worst / scale;
}

TEST(MeansTable, InterpolatesEveryShippedModelWithinHalfAPercentOfEachFieldsScale) {
  // 64 x 32 nodes over Fr 10 to 120 and theta 5 to 85 deg, on a dry and a wet bed: the worst error at
  // the cells checked is 0.30 % of its field's scale today.
  constexpr std::size_t nf = 64, nt = 32;
  for (const auto& name : splash::Model::builtin_names()) {
    const splash::Model model = splash::Model::builtin(name).with_range_policy(splash::RangePolicy::extrapolate);
    if (!model.has_distributions()) continue;
    for (const auto& [co, omega] : {std::pair{0.0, 0.0}, std::pair{10.0, 0.01}}) {
      SCOPED_TRACE(name + " at Co = " + std::to_string(co));
      const splash::Bed bed = model.bed(co, omega);
      const splash::MeansTable table(bed, 10.0, 120.0, nf, 5.0 * deg, 85.0 * deg, nt);
      EXPECT_LT(worst_centre_error(bed, table, nf, nt, [](const splash::SplashMeans& m) { return m.ejecta_count; }), 0.005);
      EXPECT_LT(worst_centre_error(bed, table, nf, nt, [](const splash::SplashMeans& m) { return m.ejecta_energy; }), 0.005);
      EXPECT_LT(worst_centre_error(bed, table, nf, nt, [](const splash::SplashMeans& m) { return m.rebound_momentum.x; }),
                0.005);
      EXPECT_LT(worst_centre_error(bed, table, nf, nt, [](const splash::SplashMeans& m) { return m.ejecta_momentum.z; }),
                0.005);
    }
  }
}

TEST(MeansTable, RefusesABadGridAndPointsOutsideIt) {
  const splash::Bed bed = splash::Model::builtin("dem2d-dry").bed(0.0, 0.0);
  auto message = [](auto&& f) {
    try {
      f();
    } catch (const splash::Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message([&] { splash::MeansTable(bed, 50.0, 20.0, 4, 0.2, 0.4, 4); }).rfind("fr_max = 20 is invalid: must exceed fr_min = 50", 0), 0u);
  EXPECT_NE(message([&] { splash::MeansTable(bed, 20.0, 50.0, 1, 0.2, 0.4, 4); }).find("at least 2 points"), std::string::npos);
  EXPECT_EQ(message([&] { splash::MeansTable(bed, 20.0, 50.0, 4, 0.2, 2.0, 4); }).rfind("theta_max = 2 is invalid", 0), 0u);
  const splash::MeansTable table(bed, 20.0, 50.0, 4, 0.2, 0.4, 4);
  EXPECT_EQ(message([&] { table(60.0, 0.3); }), "Fr = 60 is invalid: the table covers [20, 50]");
  const double fr[] = {30.0, 40.0}, theta[] = {0.3, 0.5};
  splash::SplashMeans out[2];
  out[0].ejecta_count = -1.0;
  EXPECT_EQ(message([&] { table(2, fr, theta, out); }), "theta[1] = 0.5 is invalid: the table covers [0.2, 0.4] radians");
  EXPECT_EQ(out[0].ejecta_count, -1.0) << "a lookup was written before the bad one was found";
  const double good[] = {0.3, 0.35};
  table(2, fr, good, out);
  EXPECT_EQ(out[1].ejecta_energy, table(40.0, 0.35).ejecta_energy);
}

}  // namespace
