#include <splash/errors.hpp>

#include "warning_sink.hpp"

#include <iostream>
#include <mutex>
#include <utility>

namespace splash {

namespace {
std::mutex warning_mutex;
WarningHandler warning_handler = nullptr;
void* warning_user_data = nullptr;
}  // namespace

void set_warning_handler(WarningHandler handler, void* user_data) {
  const std::lock_guard lock(warning_mutex);
  warning_handler = handler;
  warning_user_data = user_data;
}

void detail::emit_warning(const std::string& message) {
  // Held while the handler runs: a handler being replaced is never called after set_warning_handler returns.
  const std::lock_guard lock(warning_mutex);
  if (warning_handler) {
    warning_handler(message.c_str(), warning_user_data);
  } else {
    std::cerr << "splash: warning: " << message << '\n';
  }
}

Error::Error(const std::string& message) : std::invalid_argument(message) {}

namespace {
std::string model_file_message(const std::string& file, int line, const std::string& key, const std::string& problem) {
  std::string out = file;
  if (line > 0) out.append(":").append(std::to_string(line));
  out.append(": ");
  if (!key.empty()) out.append(key).append(": ");
  return out.append(problem);
}
}  // namespace

ModelFileError::ModelFileError(std::string file, int line, std::string key, const std::string& problem)
    : Error(model_file_message(file, line, key, problem)), file_(std::move(file)), line_(line), key_(std::move(key)) {}

OutOfRangeError::OutOfRangeError(const std::string& message) : Error(message) {}

UnknownModelError::UnknownModelError(const std::string& message) : Error(message) {}

}  // namespace splash
