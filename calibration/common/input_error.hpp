// The error of a file the calibration reads (campaign files, results folders): one message,
// "FILE:LINE: KEY: problem", as the strict TOML reader (src/internal/toml_reader.hpp) raises it.
#ifndef COMMON_INPUT_ERROR_HPP
#define COMMON_INPUT_ERROR_HPP

#include <stdexcept>
#include <string>

namespace common {

class InputError : public std::runtime_error {
 public:
  InputError(const std::string& file, int line, const std::string& key, const std::string& problem)
      : std::runtime_error(file + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " +
                           (key.empty() ? std::string() : key + ": ") + problem) {}
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace common

#endif
