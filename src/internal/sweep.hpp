// Parsing of the CLI's value lists: "10", "10,20,40", "10:120:10" (inclusive), or mixtures "5,10:30:10".
#ifndef SPLASH_INTERNAL_SWEEP_HPP
#define SPLASH_INTERNAL_SWEEP_HPP

#include <string>
#include <string_view>
#include <vector>

namespace splash::cli {

/// Values of a list or sweep given to option `flag`. A sweep a:b:step runs from a to b inclusive (b is
/// kept when it lies within 1e-9 steps of the grid) with step > 0 and b >= a. Throws splash::Error
/// naming the flag and the offending text.
std::vector<double> parse_sweep(std::string_view text, std::string_view flag);

}  // namespace splash::cli

#endif
