// The scan that keeps text toml++ 3.3 cannot read safely away from its parser
// (framework/scene/TomlSafety.hpp): the code points of its whitespace test without a defined
// result are accepted in comments only, wherever the comment is among strings, escapes and
// quotes; everything else reaches the parser unchanged.
#include <gtest/gtest.h>

#include <string>

#include "framework/base/Errors.hpp"
#include "framework/scene/SceneNode.hpp"
#include "framework/scene/TomlSafety.hpp"

using namespace pecm;

namespace {

const std::string eAcute = "\xC3\xA9";  // U+00E9, in toml++ 3.3's undefined range

bool safe(const std::string& text) {
  return !findUnsafeTomlText(text);
}

std::string encode(char32_t c) {  // UTF-8 of a code point below U+10000
  std::string s;
  if (c < 0x800) {
    s.push_back(char(0xC0 | (c >> 6)));
  } else {
    s.push_back(char(0xE0 | (c >> 12)));
    s.push_back(char(0x80 | ((c >> 6) & 0x3F)));
  }
  s.push_back(char(0x80 | (c & 0x3F)));
  return s;
}

}  // namespace

TEST(TomlSafety, UnsafeCodePointsAreAcceptedInCommentsOnly) {
  EXPECT_TRUE(safe("# m" + eAcute + "tal\nx = 1\n"));
  EXPECT_TRUE(safe("x = 1 # m" + eAcute + "tal\n"));
  EXPECT_TRUE(safe("x = 'a#' # " + eAcute + "\n"));       // '#' in a string is not a comment
  EXPECT_TRUE(safe("x = '''a'''' # " + eAcute + "\n"));   // the string is "a'", then a comment
  EXPECT_TRUE(safe("name = \"m\\u00E9tal\"\n"));          // the escape is ASCII
  EXPECT_TRUE(safe("name = \"\xE4\xB8\x80\"\n"));         // U+4E00: a defined result
  EXPECT_TRUE(safe("x = \"\xFF\"\n"));                    // not UTF-8: the parser's to report
  EXPECT_FALSE(safe("name = \"m" + eAcute + "tal\"\n"));  // in a string
  EXPECT_FALSE(safe("x = 1" + eAcute + "\n"));            // outside
  EXPECT_FALSE(safe(eAcute + " = 1\n"));                  // a bare key
  EXPECT_FALSE(safe("x = \"a#\" " + eAcute + "\n"));      // after a string holding '#'
  EXPECT_FALSE(safe("x = \"a\\\"# " + eAcute + "\"\n"));  // an escaped quote does not end it
  EXPECT_FALSE(safe("x = \"\"\"a\\\"\"\" # " + eAcute + "\"\"\"\n"));  // nor in a multi-line one
  EXPECT_FALSE(safe("x = \"\"\"\\\n" + eAcute + "\"\"\"\n"));  // after a line-ending backslash
  EXPECT_FALSE(safe("x = \"\"\"a\\" + eAcute + "\"\"\"\n"));   // escaped, still read
  for (const char32_t edge :
       {0xA1u, 0x499u, 0x2C5Eu, 0x2FFFu, 0x3001u, 0x3057u, 0xFB26u, 0xFEFEu}) {
    const std::string utf8 = encode(edge);
    EXPECT_FALSE(safe("x = \"" + utf8 + "\"\n")) << std::hex << unsigned(edge);
  }
  // Just outside the ranges: U+00A0 (a whitespace the parser knows), U+049A, U+3000, U+FEFF.
  for (const char* outside : {"\xC2\xA0", "\xD2\x9A", "\xE3\x80\x80", "\xEF\xBB\xBF"}) {
    EXPECT_TRUE(safe(std::string("x = \"") + outside + "\"\n")) << outside;
  }
}

TEST(TomlSafety, TheProblemNamesLineColumnAndTheEscape) {
  const auto p = findUnsafeTomlText("[run]\n# \xC3\xA9\nname = \"m" + eAcute + "tal\"\n");
  ASSERT_TRUE(p);
  EXPECT_EQ(p->line, 3u);
  EXPECT_EQ(p->column, 10u);
  EXPECT_NE(p->message.find("U+00E9"), std::string::npos) << p->message;
  EXPECT_NE(p->message.find("\\u00E9"), std::string::npos) << p->message;
}

TEST(TomlSafety, ASceneWithSuchACharacterIsBadInputAndAnOverrideKeepsIt) {
  try {
    SceneDocument::fromString("[run]\nmethod = \"sph" + eAcute + "\"\n", "bad.toml");
    FAIL() << "expected an input error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("bad.toml:2:14: TOML syntax error: character U+00E9"), std::string::npos)
        << what;
  }
  // An override's value that the parser cannot take safely is kept as the string given.
  const auto doc = SceneDocument::fromString("[run]\nmethod = \"sph\"\n", "good.toml",
                                             {"run.method=m" + eAcute + "tal"});
  EXPECT_EQ(doc->root().table("run").string("method"), "m" + eAcute + "tal");
}
