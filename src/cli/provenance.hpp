// What wrote an output: the program, its version and the commit it was built from. `--version` prints
// it, every CSV output starts with it as a comment line and every JSON output carries it, so that a
// table found later says which build and which model produced it.
#ifndef SPLASH_CLI_PROVENANCE_HPP
#define SPLASH_CLI_PROVENANCE_HPP

#include <splash/version.hpp>

#include "splash_build_id.hpp"  // SPLASH_BUILD_COMMIT, generated at build time

namespace splash::cli {

inline constexpr const char* program_version = "splash " SPLASH_VERSION_STRING " (commit " SPLASH_BUILD_COMMIT ")";
inline constexpr const char* build_commit = SPLASH_BUILD_COMMIT;

}  // namespace splash::cli

#endif
