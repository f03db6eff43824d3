// TOML text of a table, written by the project rather than by toml++'s formatter: toml++ 3.3.0
// (Debian's) estimates an array's width by casting log10 of each float to an unsigned integer, which
// is undefined behaviour for every |float| < 0.1, so what it writes would depend on the compiler.
//
// The layout is toml++'s, so that files read the same: keys sorted, a table's values before its
// subtables, a subtable's header and keys indented four columns per printed ancestor, no header for a
// table with no values of its own; strings literal ('...') unless they hold a quote or a control
// character; floats as the shortest text that reads back to the same double, with ".0" where that
// text looks like an integer. An array stands inline unless its inline text would reach column 120
// (then one element per line) or it holds arrays (then one inline row per line: a matrix).
#ifndef SPLASH_INTERNAL_TOML_WRITER_HPP
#define SPLASH_INTERNAL_TOML_WRITER_HPP

#include "toml.hpp"

#include <string>

namespace splash::detail {

/// `root` as TOML text, lines joined by '\n' with none after the last. Throws std::invalid_argument
/// for a date or time, which no file of the project holds.
std::string toml_text(const toml::table& root);

/// One value as it stands after "key = " at column 0.
std::string toml_value_text(const toml::node& value);

}  // namespace splash::detail

#endif
