// Splash events per second per core (issue: Distributions; target 5e6 events/s with five ejecta on
// average): Bed::sample batched over 65,536 impacts and one at a time, on the shipped dry and moist
// models and on COMSALT's (kok2009). The impact (Fr, theta) is chosen per model so that the mean ejecta
// count is 5. Beside them, the moments and means of one impact, and means looked up in a MeansTable.
#include <splash/means_table.hpp>
#include <splash/model.hpp>
#include <splash/units.hpp>

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

namespace {

constexpr double theta = 12.0 * std::numbers::pi / 180.0;

/// The Froude number at which the bed ejects `n` grains on average at `theta` (Eq. 10 inverted).
double froude_for(const splash::Bed& bed, double n) { return bed.fr_c() + n / bed.ejecta(bed.fr_c() + 1.0, theta).n0; }

void BM_EventsBatched(benchmark::State& state, const char* model, double co, double omega) {
  const splash::Bed bed = splash::Model::builtin(model).with_range_policy(splash::RangePolicy::extrapolate).bed(co, omega);
  const std::size_t n = 65536;
  const std::vector<double> fr(n, froude_for(bed, 5.0)), th(n, theta);
  splash::Generator g(1);
  splash::EventBatch batch;
  double ejecta = 0.0;
  for (auto _ : state) {
    bed.sample(n, fr.data(), th.data(), g, batch);
    ejecta += static_cast<double>(batch.ejecta_vx.size());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(n));
  state.counters["ejecta_per_event"] = ejecta / static_cast<double>(state.iterations() * n);
}
BENCHMARK_CAPTURE(BM_EventsBatched, dem2d_dry, "dem2d-dry", 0.0, 0.0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_EventsBatched, dem2d_moist_wet_bed, "dem2d-moist", 10.0, 0.01)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_EventsBatched, kok2009_comsalt, "kok2009", 0.0, 0.0)->Unit(benchmark::kMillisecond);

void BM_EventsOneByOne(benchmark::State& state) {
  const splash::Bed bed = splash::Model::builtin("dem2d-dry").bed(0.0, 0.0);
  const double fr = froude_for(bed, 5.0);
  splash::Generator g(1);
  for (auto _ : state) benchmark::DoNotOptimize(bed.sample(fr, theta, g));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_EventsOneByOne);

/// One at a time into one reused SplashEvent (no allocation per event).
void BM_EventsOneByOneReused(benchmark::State& state) {
  const splash::Bed bed = splash::Model::builtin("dem2d-dry").bed(0.0, 0.0);
  const double fr = froude_for(bed, 5.0);
  splash::Generator g(1);
  splash::SplashEvent event;
  for (auto _ : state) {
    bed.sample(fr, theta, g, event);
    benchmark::DoNotOptimize(event.ejecta.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_EventsOneByOneReused);

void BM_Moments(benchmark::State& state) {
  const splash::Bed bed = splash::Model::builtin("dem2d-dry").bed(0.0, 0.0);
  for (auto _ : state) benchmark::DoNotOptimize(bed.moments(40.0, theta));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Moments)->Unit(benchmark::kMicrosecond);

void BM_MomentsOverSpeeds(benchmark::State& state) {
  const splash::Bed bed = splash::Model::builtin("dem2d-dry").bed(0.0, 0.0);
  for (auto _ : state) benchmark::DoNotOptimize(bed.moments(splash::LogNormal{std::log(30.0), 0.3}, theta));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_MomentsOverSpeeds)->Unit(benchmark::kMillisecond);

// What a continuum code calls per cell: the means of one impact, and the same from a table.
void BM_Means(benchmark::State& state) {
  const splash::Bed bed = splash::Model::builtin("dem2d-moist").bed(10.0, 0.01);
  for (auto _ : state) benchmark::DoNotOptimize(bed.means(40.0, theta));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Means)->Unit(benchmark::kMicrosecond);

void BM_MeansTableLookups(benchmark::State& state) {
  const splash::Bed bed = splash::Model::builtin("dem2d-moist").bed(10.0, 0.01);
  const splash::MeansTable table(bed, 10.0, 120.0, 64, 5.0 * splash::pi / 180, 85.0 * splash::pi / 180, 32);
  std::vector<double> fr(4096), angle(4096);
  for (std::size_t i = 0; i < fr.size(); ++i) {
    fr[i] = 10.0 + 110.0 * static_cast<double>((i * 2654435761u) % 4096) / 4096.0;
    angle[i] = 0.1 + 1.3 * static_cast<double>((i * 40503u) % 4096) / 4096.0;
  }
  std::vector<splash::SplashMeans> out(fr.size());
  for (auto _ : state) {
    table(fr.size(), fr.data(), angle.data(), out.data());
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(fr.size()));
}
BENCHMARK(BM_MeansTableLookups)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
