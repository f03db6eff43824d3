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

/// `text` with every byte beyond ASCII inside a string or a comment replaced by 'x' (so lines and
/// columns stay), into `masked`; or the line of the first such byte that stands anywhere else,
/// outside strings and comments or after a backslash (blanks and line ends between or not), with
/// `masked` left unfinished. toml++ 3.3.0 (Debian's) reaches undefined behaviour on such a byte where
/// it does not expect one (a bare key, an invalid escape, after a line-ending backslash, after an
/// error) instead of reporting it, so the project looks first. A quote opens a string only where TOML
/// lets one begin (a key at the start of a line or after '.', '{' or ',', a value after '=', '[' or
/// ','); anywhere else it is already an error, and what follows it is taken as outside a string.
inline int mask_non_ascii(std::string_view text, std::string& masked) {
  enum class In { code, comment, basic, literal, multiline_basic, multiline_literal } in = In::code;
  masked.assign(text);
  int line = 1;
  char last = '\n';  // the last character outside strings, comments and blanks
  const auto beyond_ascii = [&](std::size_t i) { return static_cast<unsigned char>(text[i]) >= 0x80; };
  const auto escapes_non_ascii = [&](std::size_t i) {
    std::size_t j = i + 1;
    while (j < text.size() && (text[j] == ' ' || text[j] == '\t' || text[j] == '\r' || text[j] == '\n')) ++j;
    return j < text.size() && beyond_ascii(j);
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    const bool triple = i + 2 < text.size() && text[i + 1] == c && text[i + 2] == c;  // """ or '''
    if (c == '\n') {
      ++line;
      if (in == In::comment || in == In::code) in = In::code, last = '\n';
      continue;
    }
    if (in != In::code && beyond_ascii(i)) {
      masked[i] = 'x';  // inside a string or a comment, where TOML allows it
      continue;
    }
    switch (in) {
      case In::code: {
        if (beyond_ascii(i)) return line;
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
      case In::multiline_basic:
        if (c == '\\') {
          if (escapes_non_ascii(i)) return line;
          if (i + 1 < text.size() && text[i + 1] == '\n') continue;  // a line-ending backslash: count the line
          ++i;  // an escape: the next character is the string's
        } else if (c == '"' && (in == In::basic || triple)) {
          in = In::code, last = '"';
          if (triple) i += 2;
        }
        break;
      case In::literal:
        if (c == '\'') in = In::code, last = '\'';
        break;
      case In::multiline_literal:
        if (triple && c == '\'') in = In::code, last = '\'', i += 2;
        break;
    }
  }
  return 0;
}

/// toml::parse of `text` read from `origin`, never handing toml++ a byte beyond ASCII it does not
/// handle safely (above): the text with those in strings and comments masked is parsed first, so
/// that any error is found, and reported, on ASCII alone; only a text that parses so is parsed as it
/// is. Every TOML file the project reads goes through it.
inline toml::table parse_toml(std::string_view text, std::string_view origin) {
  std::string masked;
  if (const int line = mask_non_ascii(text, masked)) {
    const toml::source_position at{static_cast<toml::source_index>(line), 1};
    throw toml::parse_error("a character beyond ASCII outside a string or comment, or after a backslash (a bare "
                            "key is ASCII letters, digits, '_' and '-'; quote any other key)",
                            at, std::make_shared<const std::string>(origin));
  }
  if (masked == text) return toml::parse(text, origin);
  static_cast<void>(toml::parse(masked, origin));  // throws the file's error, if it has one
  return toml::parse(text, origin);
}

}  // namespace splash::detail

#endif
