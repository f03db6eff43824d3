// Fuzz target: the model file reader (docs/model-format.md) on any bytes. A file it cannot use must
// come back as splash::ModelFileError (or splash::Error from the laws' checks); anything else, a crash,
// a sanitizer report or another exception, is a finding.
#include <splash/model.hpp>

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const splash::Model model = splash::Model::from_toml(std::string(reinterpret_cast<const char*>(data), size), "fuzz.toml");
    // A model that loads must evaluate at its own range's corner without anything but splash::Error.
    model.with_range_policy(splash::RangePolicy::extrapolate).ejecta(40.0, 0.3, 1.0, 0.01);
  } catch (const splash::Error&) {
  }
  return 0;
}
