#pragma once
// What toml++ 3.3 (Debian's) must not be given. Its test for non-ASCII whitespace
// (is_non_ascii_horizontal_whitespace) reaches an unreachable branch, undefined behaviour in
// the library, for the code points U+00A1-U+0499, U+2C5E-U+2FFF, U+3001-U+3057 and
// U+FB26-U+FEFE (from its lookup table; marzer/tomlplusplus#190, fixed upstream after 3.3 by
// #305). The parser makes that test outside strings, after a line-ending backslash, in the
// look-ahead that scans a bare value, and while recording a key; it does not in comments. So
// such a code point is accepted in comments only and reported elsewhere before the text reaches
// the parser. In a basic string the same character can be written as an escape (\u00E9).
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace pecm {

struct TomlTextProblem {
  std::size_t line = 1;    // 1-based
  std::size_t column = 1;  // 1-based, in characters
  std::string message;     // e.g. "character U+00E9 ..."
};

// The first code point toml++ 3.3 cannot take safely outside a comment; nothing when the text
// is safe to parse.
std::optional<TomlTextProblem> findUnsafeTomlText(std::string_view text);

}  // namespace pecm
