// toml++ as every part of the project compiles it: header-only (hosts never link it), with exceptions,
// and writing floats as the shortest text that reads back to the same double (std::to_chars), so that
// a file the project writes reads back equal. Include toml++ only through this header: its inline
// functions must be configured alike in every translation unit.
#ifndef SPLASH_INTERNAL_TOML_HPP
#define SPLASH_INTERNAL_TOML_HPP

#define TOML_HEADER_ONLY 1
#define TOML_EXCEPTIONS 1
#define TOML_FLOAT_CHARCONV 1
#include <toml++/toml.h>

#endif
