// The cross-engine check (issue: predictive laws): the same impacts on the same packing in this
// project's DEM and in LAMMPS (Debian's `lmp`, pair granular set to PHYSICS.md's contact law: in.impact),
// each measured by the same rules (protocol::ImpactObserver on this engine's frames and on LAMMPS's
// dump), compared impact by impact: the rebound decision, e, and N_ej.
//
//   lammps_impacts LMP DECK WORKDIR [--packing FILE | --width W --fill H --seed S] [--fr 40[,60...]]
//                  [--theta 10,40,90] [--repeats N] [--min-agree 0.75] [--results FOLDER]
// prints one line per impact and a summary, and exits 0 when every rebound decision agrees, every
// rebound's e agrees within 0.01, and N_ej within one grain in at least --min-agree of the impacts.
// With --results it also writes LAMMPS's impacts as a results folder (impacts.csv, ejecta.csv,
// run.toml: docs/calibration.md, "Results from another DEM"), which `splash-calibrate fit` reads as it
// reads this engine's.
#include "protocol/impact.hpp"
#include "protocol/impact_observer.hpp"
#include "protocol/packing.hpp"
#include "protocol/packing_file.hpp"
#include "results/run_manifest.hpp"
#include "results/tables.hpp"

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace {

/// Tsuji's fit of the damping coefficient to the restitution, as LAMMPS's `damping tsuji` evaluates it:
/// eta_n = alpha(e) sqrt(m_eff k_n).
double tsuji_alpha(double e) {
  const double c[] = {1.2728, -4.2783, 11.087, -22.348, 27.467, -18.022, 4.8218};
  double a = 0.0, p = 1.0;
  for (double ci : c) {
    a += ci * p;
    p *= e;
  }
  return a;
}

/// The `e` to give LAMMPS's Tsuji damping so that its dashpot is this engine's, 2 zeta sqrt(m_eff k_n)
/// with zeta = -ln e_n / sqrt(pi^2 + ln^2 e_n): alpha decreases with e, so bisection.
double tsuji_input(double e_n) {
  const double l = std::log(e_n);
  const double target = 2.0 * (-l / std::sqrt(std::numbers::pi * std::numbers::pi + l * l));
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (tsuji_alpha(mid) > target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

/// The start of an impact as a LAMMPS data file: walls type 2, grains (and the impactor, last) type 1;
/// this engine's z is LAMMPS's y.
void write_data(const dem::World& w, const std::string& path) {
  double x0 = 1e300, x1 = -1e300, y0 = 1e300;
  for (std::size_t i = 0; i < w.size(); ++i) {
    const dem::Grain g = w.grain(i);
    x0 = std::min(x0, g.x);
    x1 = std::max(x1, g.x);
    y0 = std::min(y0, g.z);
  }
  std::ofstream out(path);
  out.precision(17);
  out << "cross-engine impact\n\n" << w.size() << " atoms\n2 atom types\n\n"
      << x0 - 10.0 << " " << x1 + 10.0 << " xlo xhi\n" << y0 - 5.0 << " " << y0 + 200.0 << " ylo yhi\n-0.5 0.5 zlo zhi\n\nAtoms # sphere\n\n";
  const double density = w.parameters().density;
  for (std::size_t i = 0; i < w.size(); ++i) {
    const dem::Grain g = w.grain(i);
    out << i + 1 << " " << (g.fixed ? 2 : 1) << " " << g.diameter << " " << density << " " << g.x << " " << g.z << " 0\n";
  }
  out << "\nVelocities\n\n";
  for (std::size_t i = 0; i < w.size(); ++i) {
    const dem::Grain g = w.grain(i);
    out << i + 1 << " " << g.vx << " " << g.vz << " 0 0 0 " << g.w << "\n";
  }
}

/// Replays LAMMPS's dump (every `every` steps, the grains that move) into an observer until the
/// outcome is fixed; a grain a frame leaves out keeps its last state.
results::ImpactOutcome measure_dump(const std::string& path, const dem::World& start, const protocol::ImpactSpec& spec,
                                    const protocol::MeasureSpec& m) {
  protocol::ImpactObserver observer(start, spec, m);
  std::vector<protocol::GrainState> frame(start.size());
  for (std::size_t i = 0; i < start.size(); ++i) frame[i] = protocol::grain_state(start, i);
  std::ifstream in(path);
  if (!in) throw std::runtime_error("no LAMMPS dump at " + path);
  std::string line;
  const double dt = start.parameters().dt;
  while (std::getline(in, line)) {
    if (line != "ITEM: TIMESTEP") continue;
    long step = 0;
    std::size_t n = 0;
    in >> step;
    std::getline(in, line);
    std::getline(in, line);  // ITEM: NUMBER OF ATOMS
    in >> n;
    for (int k = 0; k < 6; ++k) std::getline(in, line);  // the rest of the line, the box (four lines), the header
    for (std::size_t a = 0; a < n; ++a) {
      std::size_t id = 0;
      double x, y, vx, vy, contacts, speed2;
      in >> id >> x >> y >> vx >> vy >> contacts >> speed2;
      if (id >= 1 && id <= frame.size()) frame[id - 1] = {x, y, vx, vy, contacts > 0.0};
    }
    if (step == 0) continue;  // this engine's first check is after `check_every` steps
    if (observer.observe(static_cast<double>(step) * dt, [&](std::size_t i) { return frame[i]; }) && m.end_early) break;
  }
  return observer.outcome();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"The same impacts in this project's DEM and in LAMMPS, compared impact by impact"};
  std::string lmp, deck, work, packing_file;
  double width = 20.0, fill = 12.0, min_agree = 0.75;
  std::vector<double> frs{40.0};
  std::string results_folder;
  std::uint64_t seed = 1;
  std::vector<double> thetas{10.0, 40.0, 90.0};
  int repeats = 2;
  app.add_option("LMP", lmp, "the LAMMPS executable")->required();
  app.add_option("DECK", deck, "tests/cross_engine/in.impact")->required()->check(CLI::ExistingFile);
  app.add_option("WORKDIR", work, "where the data files and dumps go")->required();
  app.add_option("--packing", packing_file, "a packing file (a campaign's cache); else one is poured")->check(CLI::ExistingFile);
  app.add_option("--width", width, "the poured box's width, d")->capture_default_str();
  app.add_option("--fill", fill, "the poured bed's height, d")->capture_default_str();
  app.add_option("--seed", seed, "the pour's seed")->capture_default_str();
  app.add_option("--fr", frs, "impact Froude numbers")->delimiter(',');
  app.add_option("--theta", thetas, "impact angles, degrees")->delimiter(',');
  app.add_option("--repeats", repeats, "impacts per angle, at positions spread over the middle of the box")->capture_default_str();
  app.add_option("--min-agree", min_agree, "share of impacts whose N_ej must agree within one grain")->capture_default_str();
  app.add_option("--results", results_folder, "write LAMMPS's impacts here as a results folder, for splash-calibrate fit");
  CLI11_PARSE(app, argc, argv);

  protocol::Packing packing;
  if (!packing_file.empty()) {
    packing = protocol::load_packing(packing_file);
  } else {
    protocol::PackingSpec spec;
    spec.width = width;
    spec.fill_height = fill;
    spec.seed = seed;
    spec.dem.k_n = 5e5;
    spec.dem.dt = 9e-5;
    packing = protocol::build_packing(spec);
  }
  const dem::World bed = protocol::load_world(packing);
  const dem::Parameters& p = bed.parameters();
  std::filesystem::create_directories(work);
  protocol::MeasureSpec m;
  m.reference = protocol::EjectionReference::surface;
  const double tsuji_e = tsuji_input(p.e_n);

  // Impact points over the middle half of the box, between its walls.
  double x0 = 1e300, x1 = -1e300;
  for (std::size_t i = 0; i < bed.size(); ++i) {
    if (!bed.grain(i).fixed) continue;
    x0 = std::min(x0, bed.grain(i).x);
    x1 = std::max(x1, bed.grain(i).x);
  }
  std::mt19937_64 rng(seed + 2022);
  std::uniform_real_distribution<double> where(0.75 * x0 + 0.25 * x1, 0.25 * x0 + 0.75 * x1);
  int impacts = 0, decisions = 0, e_close = 0, rebounds = 0, n_close = 0;
  double worst_e = 0.0;
  std::vector<results::ImpactRecord> records;  // LAMMPS's, for --results
  std::printf("fr,theta_deg,x,dem_rebound,lammps_rebound,dem_e,lammps_e,dem_n_ej,lammps_n_ej\n");
  for (double fr : frs) {
  for (double theta : thetas) {
    for (int r = 0; r < repeats; ++r) {
      const protocol::ImpactSpec spec{fr, theta, where(rng), 1.0};
      const results::ImpactOutcome ours = protocol::run_impact(bed, spec, m);
      const dem::World start = protocol::start_impact(bed, spec);
      const std::string stem = work + "/impact" + std::to_string(impacts);
      write_data(start, stem + ".data");
      // A time unit beyond this engine's end: LAMMPS's own frames decide when its outcome is fixed.
      const long nsteps = 10 * static_cast<long>(std::ceil((ours.end_time + 1.0) / p.dt / 10.0));
      std::ostringstream cmd;
      cmd.precision(17);
      cmd << lmp << " -in " << deck << " -log none -screen none -var data " << stem << ".data -var dump " << stem
          << ".dump -var nsteps " << nsteps << " -var kn " << p.k_n << " -var tsuji_e " << tsuji_e << " -var xgt "
          << p.gamma_t_ratio << " -var mu " << p.mu << " -var dt " << p.dt << " -var every " << m.check_every;
      if (std::system(cmd.str().c_str()) != 0) {
        std::cerr << "lammps_impacts: LAMMPS failed: " << cmd.str() << "\n";
        return 1;
      }
      const results::ImpactOutcome theirs = measure_dump(stem + ".dump", start, spec, m);
      results::ImpactRecord rec;
      rec.id = impacts;
      rec.packing = packing.spec.seed;
      rec.fr = fr;
      rec.theta_deg = theta;
      rec.x = spec.x;
      rec.seed = seed;
      rec.outcome = theirs;
      records.push_back(rec);
      if (!std::getenv("SPLASH_KEEP_DUMPS")) std::filesystem::remove(stem + ".dump");
      ++impacts;
      decisions += ours.rebound == theirs.rebound;
      if (ours.rebound && theirs.rebound) {
        ++rebounds;
        worst_e = std::max(worst_e, std::fabs(ours.e - theirs.e));
        e_close += std::fabs(ours.e - theirs.e) <= 0.01;
      }
      const long dn = static_cast<long>(ours.ejecta.size()) - static_cast<long>(theirs.ejecta.size());
      n_close += std::labs(dn) <= 1;
      std::printf("%g,%g,%.4f,%d,%d,%.5f,%.5f,%zu,%zu\n", fr, theta, spec.x, ours.rebound, theirs.rebound, ours.e,
                  theirs.e, ours.ejecta.size(), theirs.ejecta.size());
    }
  }
  }
  if (!results_folder.empty()) {
    // What a fit needs of the run: the engine, how ejecta were counted, the packing, the one dry bed.
    results::RunManifest run;
    run.campaign = "lammps-impacts";
    run.campaign_path = deck;
    run.engine = "LAMMPS (pair granular, " + deck + ")";
    run.seed = seed;
    run.rise = m.rise;
    run.reference = "surface";
    run.box_width = packing.spec.width;
    run.fill_height = packing.spec.fill_height;
    run.min_diameter = packing.spec.min_diameter;
    run.max_diameter = packing.spec.max_diameter;
    run.e_n = p.e_n;
    run.beds.push_back({packing.spec.seed, 0.0, 0.0, p.k_n, p.dt, p.mu});
    std::filesystem::create_directories(results_folder);
    results::write_results(results_folder, records);
    results::write_manifest(results_folder, run);
  }
  std::printf("# %d impacts: rebound decision equal in %d, e within 0.01 in %d of %d rebounds (worst %.4f), N_ej within one "
              "grain in %d\n",
              impacts, decisions, e_close, rebounds, worst_e, n_close);
  const bool pass = decisions == impacts && e_close == rebounds && n_close >= min_agree * impacts;
  return pass ? 0 : 1;
}
