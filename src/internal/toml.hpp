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

#include <string>
#include <string_view>

namespace splash::detail {

/// The line of the first byte beyond ASCII that lies outside every string and comment, or after a
/// backslash (and blanks) in a string, or 0. TOML allows such bytes only inside strings (not as an escape) and
/// comments; toml++ 3.3.0 (Debian's) reaches undefined behaviour on one elsewhere instead of reporting
/// it, so the project looks first. A quote opens a
/// string only where TOML lets one begin (a key at the start of a line or after '.', '{' or ',', a
/// value after '=', '[' or ','): a quote anywhere else is already an error, and what follows it is
/// taken as outside a string, as toml++ takes it.
inline int line_of_non_ascii_outside_strings(std::string_view text) {
  enum class In { code, comment, basic, literal, multiline_basic, multiline_literal } in = In::code;
  int line = 1;
  char last = '\n';  // the last character outside strings, comments and blanks
  // A backslash before a byte beyond ASCII, blanks between or not, is an invalid escape, whose error
  // toml++ 3.3.0 takes to the same undefined behaviour.
  const auto escapes_non_ascii = [&](std::size_t i) {
    std::size_t j = i + 1;
    while (j < text.size() && (text[j] == ' ' || text[j] == '\t')) ++j;
    return j < text.size() && static_cast<unsigned char>(text[j]) >= 0x80;
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    const bool triple = i + 2 < text.size() && text[i + 1] == c && text[i + 2] == c;  // """ or '''
    if (c == '\n') {
      ++line;
      if (in == In::comment || in == In::code) in = In::code, last = '\n';
      continue;
    }
    switch (in) {
      case In::code: {
        if (static_cast<unsigned char>(c) >= 0x80) return line;
        const bool opens = last == '\n' || last == '=' || last == '[' || last == ',' || last == '{' || last == '.';
        if (c == '#') {
          in = In::comment;
        } else if ((c == '"' || c == '\'') && opens) {
          in = c == '"' ? (triple ? In::multiline_basic : In::basic) : (triple ? In::multiline_literal : In::literal);
          if (triple) i += 2;
        } else if (c != ' ' && c != '\t' && c != '\r') {
          last = c;
        }
        break;
      }
      case In::comment: break;
      case In::basic:
        if (c == '\\' && escapes_non_ascii(i)) return line;
        if (c == '\\') ++i;  // an escape: the next character is the string's
        else if (c == '"') in = In::code, last = '"';
        break;
      case In::literal:
        if (c == '\'') in = In::code, last = '\'';
        break;
      case In::multiline_basic:
        if (c == '\\' && escapes_non_ascii(i)) return line;
        if (c == '\\') ++i;
        else if (triple && c == '"') in = In::code, last = '"', i += 2;
        break;
      case In::multiline_literal:
        if (triple && c == '\'') in = In::code, last = '\'', i += 2;
        break;
    }
  }
  return 0;
}

/// toml::parse of `text` read from `origin`, after refusing, as toml::parse_error, what toml++ does
/// not handle safely (above). Every TOML file the project reads goes through it.
inline toml::table parse_toml(std::string_view text, std::string_view origin) {
  if (const int line = line_of_non_ascii_outside_strings(text)) {
    const toml::source_position at{static_cast<toml::source_index>(line), 1};
    throw toml::parse_error("a character beyond ASCII outside a string or comment, or after a backslash (a bare "
                            "key is ASCII letters, digits, '_' and '-'; quote any other key)",
                            at, std::make_shared<const std::string>(origin));
  }
  return toml::parse(text, origin);
}

}  // namespace splash::detail

#endif
