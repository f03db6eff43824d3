#include <splash/errors.hpp>

#include <utility>

namespace splash {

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
