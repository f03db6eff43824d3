// The run.toml of synthetic dry impacts (the paper's box, one dry bed per packing seed), for tests
// that fit records they made themselves.
#ifndef TESTS_CALIBRATION_SYNTHETIC_RUN_HPP
#define TESTS_CALIBRATION_SYNTHETIC_RUN_HPP

#include "results/run_manifest.hpp"

#include <cstdint>
#include <vector>

inline results::RunManifest synthetic_run(const std::vector<std::uint64_t>& packings) {
  results::RunManifest run;
  run.campaign = "synthetic";
  run.campaign_path = "calibration/campaigns/synthetic.toml";
  run.campaign_hash = 0x0123456789abcdefull;
  run.engine = "test";
  run.reference = "surface";
  run.box_width = run.fill_height = 40.0;
  run.min_diameter = 0.8;
  run.max_diameter = 1.2;
  run.e_n = 0.88;
  for (std::uint64_t seed : packings) run.beds.push_back({seed, 0.0, 0.0, 2e5, 1e-4, 0.5});
  return run;
}

#endif
