// Ejecta-mean evaluation rate: scalar and batched, on one bed and with the bed changing at every impact.
// Targets (issue 2): >= 1e8 evaluations/s/core batched over one bed, >= 1e7 when Co and Omega change
// (the paper's hinge; the smooth law of schema 2 is measured beside it).
#include <splash/splash.hpp>

#include <benchmark/benchmark.h>

#include <random>
#include <vector>

namespace {

struct Impacts {
  std::vector<double> fr, theta, co, omega, out;
  explicit Impacts(std::size_t n) : fr(n), theta(n), co(n), omega(n), out(n) {
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (std::size_t i = 0; i < n; ++i) {
      fr[i] = 5.0 + 110.0 * u(rng);
      theta[i] = splash::radians(10.0 + 80.0 * u(rng));
      co[i] = 1000.0 * u(rng) * u(rng);
      omega[i] = 0.1 * u(rng) * u(rng);
    }
  }
};

void BM_BedBatch(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  Impacts in(n);
  const splash::Bed bed = splash::Model::builtin().bed(20.0, 0.02);
  for (auto _ : state) {
    bed.ejecta(n, in.fr.data(), in.theta.data(), in.out.data());
    benchmark::DoNotOptimize(in.out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * n));
}
BENCHMARK(BM_BedBatch)->Arg(1 << 10)->Arg(1 << 16)->Arg(1 << 20);

// The smooth law of schema 2 (dem2d-moist): a logarithm, an exponential and a power per impact,
// called from libm one impact at a time, where the paper's hinge vectorises.
void BM_BedBatchSmoothLaw(benchmark::State& state) {
  const std::size_t n = 1 << 16;
  Impacts in(n);
  const splash::Bed bed = splash::Model::builtin("dem2d-moist").with_range_policy(splash::RangePolicy::extrapolate).bed(20.0, 0.02);
  for (auto _ : state) {
    bed.ejecta(n, in.fr.data(), in.theta.data(), in.out.data());
    benchmark::DoNotOptimize(in.out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * n));
}
BENCHMARK(BM_BedBatchSmoothLaw);

void BM_BedScalar(benchmark::State& state) {
  const std::size_t n = 1 << 16;
  Impacts in(n);
  const splash::Bed bed = splash::Model::builtin().bed(20.0, 0.02);
  for (auto _ : state) {
    for (std::size_t i = 0; i < n; ++i) in.out[i] = bed.ejecta(in.fr[i], in.theta[i]).n_ej;
    benchmark::DoNotOptimize(in.out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * n));
}
BENCHMARK(BM_BedScalar);

void BM_VaryingBedBatch(benchmark::State& state) {
  const std::size_t n = 1 << 16;
  Impacts in(n);
  const splash::Model model = splash::Model::builtin().with_range_policy(splash::RangePolicy::extrapolate);
  for (auto _ : state) {
    model.ejecta(n, in.fr.data(), in.theta.data(), in.co.data(), in.omega.data(), in.out.data());
    benchmark::DoNotOptimize(in.out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * n));
}
BENCHMARK(BM_VaryingBedBatch);

void BM_VaryingBedScalar(benchmark::State& state) {
  const std::size_t n = 1 << 16;
  Impacts in(n);
  const splash::Model model = splash::Model::builtin().with_range_policy(splash::RangePolicy::extrapolate);
  for (auto _ : state) {
    for (std::size_t i = 0; i < n; ++i) in.out[i] = model.ejecta(in.fr[i], in.theta[i], in.co[i], in.omega[i]).n_ej;
    benchmark::DoNotOptimize(in.out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * n));
}
BENCHMARK(BM_VaryingBedScalar);

}  // namespace

BENCHMARK_MAIN();
