// Packing files: a relaxed packing saved once and loaded by every campaign that uses it, bit for bit
// (doubles are written as C99 hexadecimal floats). Format "splash-dem-packing 1", documented in
// docs/dem.md. Writes go to a temporary file renamed into place, so an interrupted save leaves either
// the old file or the new one, never half of one.
#ifndef PROTOCOL_PACKING_FILE_HPP
#define PROTOCOL_PACKING_FILE_HPP

#include "packing.hpp"

#include <string>

namespace protocol {

void save_packing(const Packing& packing, const std::string& path);
/// Throws dem::Error naming the file and line on a malformed or unsupported file.
Packing load_packing(const std::string& path);

/// The packing file's text, and the packing back from it (`name` stands for the file in errors): how a
/// packing travels between the processes of a run without a shared file system.
std::string packing_text(const Packing& packing);
Packing parse_packing(const std::string& text, const std::string& name);

/// Everything that shapes a packing made from `recipe` (its spec with the seed and grain count, its
/// contact parameters and its cohesion; grains, bridges and relax_time are ignored), as text: the
/// fields a packing file stores, so that a cache keyed by it can never miss one.
std::string recipe_identity(const Packing& recipe);

}  // namespace protocol

#endif
