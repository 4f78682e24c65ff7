// terminalSafe: what reaches a terminal from a message that quotes the user's text.
#include <gtest/gtest.h>

#include <string>

#include "core/terminal_text.hpp"

namespace eggshade {
namespace {

TEST(TerminalText, PrintableTextAndValidUtf8StayAsTheyAre) {
  EXPECT_EQ(terminalSafe("lights[1].attenuation"), "lights[1].attenuation");
  EXPECT_EQ(terminalSafe("jajo wielkanocne \xc5\xbc\xc3\xb3\xc5\x82w \xe2\x82\xac \xf0\x9f\xa5\x9a"),
            "jajo wielkanocne \xc5\xbc\xc3\xb3\xc5\x82w \xe2\x82\xac \xf0\x9f\xa5\x9a");
  EXPECT_EQ(terminalSafe("C:\\path\\x1b"), "C:\\path\\x1b");  // a backslash is kept: idempotent
}

TEST(TerminalText, ControlCharactersAreEscaped) {
  EXPECT_EQ(terminalSafe(std::string("a\nb\rc\td\x1b[31me\x07\x7f") + std::string(1, '\0')),
            "a\\nb\\rc\\td\\x1b[31me\\x07\\x7f\\x00");
  EXPECT_EQ(terminalSafe("\xc2\x9b"
                         "31m \xc2\x85"),
            "\\u009b31m \\u0085");  // C1: CSI, NEL
  // Bidirectional controls and separators reorder or break the displayed line.
  EXPECT_EQ(terminalSafe("\xe2\x80\xae"
                         "abc\xe2\x81\xa6\xe2\x80\xa8\xe2\x80\x8f"),
            "\\u202eabc\\u2066\\u2028\\u200f");
}

TEST(TerminalText, InvalidUtf8IsEscapedBytewise) {
  EXPECT_EQ(terminalSafe("\xff\xfe"), "\\xff\\xfe");
  EXPECT_EQ(terminalSafe("\xc0\xaf"), "\\xc0\\xaf");                    // overlong '/'
  EXPECT_EQ(terminalSafe("\xe0\x80\xaf"), "\\xe0\\x80\\xaf");           // overlong, 3 bytes
  EXPECT_EQ(terminalSafe("\xed\xa0\x80"), "\\xed\\xa0\\x80");           // a UTF-16 surrogate
  EXPECT_EQ(terminalSafe("\xf4\x90\x80\x80"), "\\xf4\\x90\\x80\\x80");  // above U+10FFFF
  EXPECT_EQ(terminalSafe("ab\xe2\x82"), "ab\\xe2\\x82");                // truncated at the end
  EXPECT_EQ(terminalSafe("\xe2\x82z"), "\\xe2\\x82z");                  // truncated in the middle
}

TEST(TerminalText, CutsOnCharacterBoundariesWithinTheBound) {
  const std::string e = "\xc3\xa9";  // é, two bytes
  std::string long_;
  for (int k = 0; k < 100; ++k) long_ += e;
  const std::string cut = terminalSafe(long_, 21);
  EXPECT_EQ(cut, e + e + e + e + e + e + e + e + e + "...");  // 18 + 3 bytes
  EXPECT_EQ(terminalSafe("abc", 3), "abc");                   // fits exactly: no cut
  EXPECT_EQ(terminalSafe("abcd", 3), "...");
  // An escape is never cut in the middle.
  EXPECT_EQ(terminalSafe("ab\x1b\x1b\x1b", 10), "ab\\x1b...");
  EXPECT_LE(terminalSafe(std::string(1000000, 'k')).size(), kQuotedValueBytes);
}

TEST(TerminalText, IsIdempotent) {
  for (const std::string& text : {std::string("plain"), std::string("a\nb\x1b\xff\xc2\x9b\xe2\x80\xae"),
                                  std::string(500, '\x1b'), std::string(300, 'x') + "\xc3\xa9"}) {
    const std::string once = terminalSafe(text, 64);
    EXPECT_EQ(terminalSafe(once, 64), once) << once;
    EXPECT_EQ(terminalSafe(once, 4096), once) << once;
  }
}

}  // namespace
}  // namespace eggshade
