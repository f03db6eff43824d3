// Whole-file reads and atomic writes, as every part of the calibration does them: a write goes to a
// temporary file renamed into place, so an interrupted one leaves the old file or the new, never half.
#ifndef COMMON_FILES_HPP
#define COMMON_FILES_HPP

#include "write_error.hpp"

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

namespace common {

/// The text of `path`, or "" when it cannot be opened.
inline std::string file_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Why new files cannot be written into `folder` ("" if they can): checked before long work (a fit,
/// a pour) rather than found at its end. With `create`, the folder is made first if missing.
inline std::string write_access_problem(const std::filesystem::path& folder, bool create) {
  std::error_code error;
  if (create) std::filesystem::create_directories(folder, error);
  if (error) return error.message();
  if (::access(folder.c_str(), W_OK) != 0) return std::strerror(errno);
  return "";
}

/// Writes `text` to `path` through `path.tmp.PID`, renamed into place: a reader sees the old file or
/// the new one, and processes that share a folder (the parts of a campaign, one packing cache) never
/// write into one temporary file. Throws WriteError naming the file and the reason.
inline void write_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    if (!out.flush()) throw WriteError("cannot write " + tmp + ": " + std::strerror(errno));
  }
  std::filesystem::rename(tmp, path);
}

/// FNV-1a 64-bit hash of `text` (provenance and cache keys, not security).
inline std::uint64_t fnv1a64(const std::string& text) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

}  // namespace common

#endif
