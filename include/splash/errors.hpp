// Errors raised by the splash runtime library, and the policy for inputs outside a model's calibrated range.
#ifndef SPLASH_ERRORS_HPP
#define SPLASH_ERRORS_HPP

#include <splash/export.hpp>

#include <stdexcept>
#include <string>

namespace splash {

/// Any invalid input: a non-finite or impossible argument (the message names the argument, its value
/// and the valid range), or a broken model file (see ModelFileError).
class SPLASH_API Error : public std::invalid_argument {
 public:
  explicit Error(const std::string& message);
};

/// A model file that cannot be used: bad TOML, unknown schema, missing key, wrong type, value out of
/// range. `what()` reads "FILE:LINE: KEY: problem"; the parts are also available separately.
class SPLASH_API ModelFileError : public Error {
 public:
  ModelFileError(std::string file, int line, std::string key, const std::string& problem);
  const std::string& file() const noexcept { return file_; }
  /// 1-based line in the file; 0 when the problem concerns the whole file (e.g. it cannot be opened).
  int line() const noexcept { return line_; }
  /// Dotted key path, e.g. "ejecta.alpha"; empty when the problem is not tied to a key.
  const std::string& key() const noexcept { return key_; }

 private:
  std::string file_;
  int line_;
  std::string key_;
};

/// An input that is physically valid but outside the range over which the model was calibrated, raised
/// only under RangePolicy::error.
class SPLASH_API OutOfRangeError : public Error {
 public:
  explicit OutOfRangeError(const std::string& message);
};

/// A model name that is not compiled into the library (Model::builtin, Model::load).
class SPLASH_API UnknownModelError : public Error {
 public:
  explicit UnknownModelError(const std::string& message);
};

/// What a Model does with an input outside its calibrated range (never with an impossible input: those
/// always raise Error).
enum class RangePolicy {
  error,      ///< throw OutOfRangeError
  warn_once,  ///< evaluate the laws as written, and warn once per model and variable (set_warning_handler)
  extrapolate ///< evaluate the laws as written, silently
};

/// Receives RangePolicy::warn_once's warnings: `message` (NUL-terminated, without a "splash: warning:"
/// prefix) and the `user_data` given with the handler.
using WarningHandler = void (*)(const char* message, void* user_data);

/// Sends every warning of the process to `handler` (a host's log, Python's warnings), or, for nullptr,
/// back to the default: one line on stderr. Thread-safe; the handler is called from the thread that
/// evaluated, must not throw, and must not call set_warning_handler itself.
SPLASH_API void set_warning_handler(WarningHandler handler, void* user_data = nullptr);

}  // namespace splash

#endif
