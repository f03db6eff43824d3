// Fuzz target: the campaign file reader (docs/calibration.md) and the plan it gives, on any bytes. A
// file it cannot use must come back as campaign::CampaignError; anything else is a finding.
#include "campaign/runner.hpp"
#include "campaign/spec.hpp"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const campaign::CampaignSpec spec =
        campaign::parse_campaign(std::string(reinterpret_cast<const char*>(data), size), "fuzz.toml");
    campaign::plan(spec);  // bounded by the reader (at most 1e7 impacts)
  } catch (const campaign::CampaignError&) {
  }
  return 0;
}
