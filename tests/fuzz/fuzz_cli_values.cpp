// Fuzz target: the parsers of the CLI's value flags (src/cli/sweep.hpp, speed_distribution.hpp) on any
// text. The first byte picks the parser; a value they cannot use must come back as splash::Error.
#include "speed_distribution.hpp"
#include "sweep.hpp"

#include <splash/errors.hpp>

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    if (data[0] % 2 == 0) {
      splash::cli::parse_sweep(text, "--fr");
    } else {
      splash::cli::parse_speeds(text);
    }
  } catch (const splash::Error&) {
  }
  return 0;
}
