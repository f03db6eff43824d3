// DEM cost per grain-step on one core (issue 3): the settled 40 d bed (about 1,600 grains), quiescent
// and with bridges, during an impact at Fr = 80, and four beds side by side (about 6,400 grains).
// The bed is this project's own packing, built once and cached in the working directory
// (bench-bed40.pack); set SPLASH_LAMMPS_BED to a LAMMPS data file (shared/peers/lammps/bed40.data,
// gunzipped) to run the very bed the LAMMPS deck runs, for a side-by-side figure (docs/performance.md).
#include "dem/world.hpp"
#include "protocol/packing.hpp"
#include "protocol/packing_file.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

namespace {

/// Reads the atoms of a LAMMPS "atom_style sphere" data file (id type diameter density x y z); type 2
/// is the wall. Wall grains above `top` are dropped, as the LAMMPS deck does.
protocol::Packing read_lammps_bed(const std::string& path, double top) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  protocol::Packing p;
  std::string line;
  while (std::getline(in, line) && line.rfind("Atoms", 0) != 0) {
  }
  std::getline(in, line);
  while (std::getline(in, line) && !line.empty()) {
    std::istringstream s(line);
    int id = 0, type = 0;
    double d = 0, rho = 0, x = 0, y = 0, z = 0;
    s >> id >> type >> d >> rho >> x >> y >> z;
    if (type == 2 && y > top) continue;
    p.grains.push_back({x, y, 0, 0, 0, d, type == 2});
  }
  return p;
}

const protocol::Packing& bed40() {
  static const protocol::Packing packing = [] {
    if (const char* lammps = std::getenv("SPLASH_LAMMPS_BED")) return read_lammps_bed(lammps, 37.912 + 3.0);
    const std::string cache = "bench-bed40.pack";
    if (std::filesystem::exists(cache)) return protocol::load_packing(cache);
    protocol::PackingSpec spec;
    spec.seed = 1;
    protocol::Packing p = protocol::build_packing(spec);
    protocol::save_packing(p, cache);
    return p;
  }();
  return packing;
}

/// `copies` beds side by side, each in its own box (the walls between them stay).
std::vector<dem::Grain> tiled(int copies) {
  std::vector<dem::Grain> out;
  for (int c = 0; c < copies; ++c) {
    for (dem::Grain g : bed40().grains) {
      g.x += c * 44.0;
      g.vx = g.vz = g.w = 0.0;
      out.push_back(g);
    }
  }
  return out;
}

void report(benchmark::State& state, const dem::World& world, std::int64_t steps_per_iteration) {
  const double grain_steps = static_cast<double>(world.size()) * static_cast<double>(steps_per_iteration);
  state.counters["grains"] = static_cast<double>(world.size());
  // What a step's cost is made of: contacts per grain and neighbour-list rebuilds per 1,000 steps.
  state.counters["contacts_per_grain"] = static_cast<double>(world.contacts().size()) / static_cast<double>(world.size());
  state.counters["rebuilds_per_1000_steps"] =
      1000.0 * static_cast<double>(world.rebuild_count()) / static_cast<double>(world.step_count());
  state.counters["ns_per_grain_step"] =
      benchmark::Counter(grain_steps * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

dem::Parameters bench_params() {
  dem::Parameters p;  // k_n = 2e5, e_n = 0.88, mu = 0.5, dt = 1e-4: the LAMMPS deck's values
  return p;
}

void BM_Quiescent(benchmark::State& state) {
  dem::World world(bench_params(), tiled(static_cast<int>(state.range(0))));
  world.run(100);
  for (auto _ : state) world.run(1000);
  report(state, world, 1000);
}
BENCHMARK(BM_Quiescent)->Arg(1)->Arg(4)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_QuiescentBridges(benchmark::State& state) {
  dem::Parameters p = bench_params();
  p.surface_tension = 10.0 / std::numbers::pi;  // Co = 10
  p.bridge_volume = 6.545e-3;                         // Omega = 1 %
  dem::World world(p, tiled(static_cast<int>(state.range(0))));
  world.set_bridges_forming(true);
  world.run(2000);  // bridges on every contact, and the first transient
  for (auto _ : state) world.run(1000);
  state.counters["bridges"] = static_cast<double>(world.bridges().size());
  report(state, world, 1000);
}
BENCHMARK(BM_QuiescentBridges)->Arg(1)->Arg(4)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_ImpactFr80(benchmark::State& state) {
  // The bed's own stiffness (the peak overlap at Fr = 80 is then about 0.13 d, PHYSICS.md): a stiffer
  // k_n would first make the bed, relaxed at 2e5, spring apart, which is no impact.
  const dem::Parameters p = bench_params();
  std::vector<dem::Grain> grains = tiled(1);
  double top = 0.0;
  for (const auto& g : grains) top = std::max(top, g.fixed ? 0.0 : g.z);
  const double theta = 30.0 * std::numbers::pi / 180.0;
  grains.push_back({20.0, top + 2.0, 80.0 * std::cos(theta), -80.0 * std::sin(theta), 0.0, 1.0, false});
  std::int64_t rebuilds = 0;
  for (auto _ : state) {
    state.PauseTiming();
    dem::World world(p, grains);  // every iteration is the same first time unit of the impact
    state.ResumeTiming();
    world.run(10'000);
    rebuilds = world.rebuild_count();
    benchmark::DoNotOptimize(world.kinetic_energy());
  }
  state.counters["grains"] = static_cast<double>(grains.size());
  state.counters["rebuilds_per_1000_steps"] = static_cast<double>(rebuilds) / 10.0;
  state.counters["ns_per_grain_step"] = benchmark::Counter(static_cast<double>(grains.size()) * 1e4 * 1e-9,
                                                           benchmark::Counter::kIsIterationInvariantRate |
                                                               benchmark::Counter::kInvert);
}
BENCHMARK(BM_ImpactFr80)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
