#include "framework/scene/TomlSafety.hpp"

#include <cstdio>
#include <utility>

namespace pecm {

namespace {

// The code points of toml++ 3.3's whitespace test without a defined result.
bool unsafeCodePoint(char32_t c) {
  return (c >= 0xA1 && c <= 0x499) || (c >= 0x2C5E && c <= 0x2FFF) ||
         (c >= 0x3001 && c <= 0x3057) || (c >= 0xFB26 && c <= 0xFEFE);
}

// The code point of the UTF-8 sequence at text[i] and its length in bytes; length 0 if the
// bytes are not valid UTF-8 (the parser reports those).
std::pair<char32_t, std::size_t> decode(std::string_view text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char lead = byte(i);
  const std::size_t length = lead >= 0xF8   ? 0
                             : lead >= 0xF0 ? 4
                             : lead >= 0xE0 ? 3
                             : lead >= 0xC0 ? 2
                                            : 0;
  if (length == 0 || i + length > text.size()) return {0, 0};
  char32_t c = lead & (0x7Fu >> length);
  for (std::size_t k = 1; k < length; ++k) {
    if ((byte(i + k) & 0xC0u) != 0x80u) return {0, 0};
    c = (c << 6) | (byte(i + k) & 0x3Fu);
  }
  return {c, length};
}

}  // namespace

std::optional<TomlTextProblem> findUnsafeTomlText(std::string_view text) {
  // Only where comments are matters: outside strings, from '#' to the end of the line.
  enum class State { Normal, Comment, Basic, Literal, MultiBasic, MultiLiteral };
  State state = State::Normal;
  std::size_t line = 1, column = 1;
  auto starts = [&](std::size_t i, std::string_view s) { return text.substr(i, s.size()) == s; };
  bool escaped = false;  // the character after a backslash in a basic string
  std::size_t i = 0;
  while (i < text.size()) {
    const char c = text[i];
    std::size_t step = 1;
    if (static_cast<unsigned char>(c) >= 0x80) {
      const auto [cp, length] = decode(text, i);
      if (length > 0 && state != State::Comment && unsafeCodePoint(cp)) {
        char buf[256];
        std::snprintf(buf, sizeof buf,
                      "character U+%04X outside a comment: toml++ 3.3 cannot read U+00A1-U+0499, "
                      "U+2C5E-U+2FFF, U+3001-U+3057 or U+FB26-U+FEFE safely there; in a "
                      "string write it as \\u%04X",
                      static_cast<unsigned>(cp), static_cast<unsigned>(cp));
        return TomlTextProblem{line, column, buf};
      }
      step = length > 0 ? length : 1;
      escaped = false;
    } else if (escaped) {
      escaped = false;  // an escaped quote or backslash does not end the string
    } else if (state == State::Normal) {
      if (c == '#') {
        state = State::Comment;
      } else if (starts(i, "\"\"\"")) {
        state = State::MultiBasic;
        step = 3;
      } else if (starts(i, "'''")) {
        state = State::MultiLiteral;
        step = 3;
      } else if (c == '"') {
        state = State::Basic;
      } else if (c == '\'') {
        state = State::Literal;
      }
    } else if (state == State::Comment || state == State::Basic || state == State::Literal) {
      if (c == '\n') {
        state = State::Normal;  // an unterminated string is the parser's to report
      } else if (state == State::Basic && c == '\\') {
        escaped = true;
      } else if ((state == State::Basic && c == '"') || (state == State::Literal && c == '\'')) {
        state = State::Normal;
      }
    } else if (state == State::MultiBasic && c == '\\') {
      escaped = true;
    } else if (starts(i, state == State::MultiBasic ? "\"\"\"" : "'''")) {
      step = 3;  // the end, and up to two more quotes that belong to the string
      for (int k = 0; k < 2 && i + step < text.size() && text[i + step] == c; ++k) ++step;
      state = State::Normal;
    }
    for (std::size_t k = 0; k < step && i < text.size(); ++k, ++i) {
      const auto b = static_cast<unsigned char>(text[i]);
      if (b == '\n') {
        ++line;
        column = 1;
      } else if ((b & 0xC0u) != 0x80u) {
        ++column;
      }
    }
  }
  return std::nullopt;
}

}  // namespace pecm
