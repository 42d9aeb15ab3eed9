// Text from outside shown to people: controls visible, bidi overrides neutralised, length
// bounded, invalid UTF-8 replaced; ordinary text (accents, Hebrew, emoji) unchanged.
#include <gtest/gtest.h>

#include <string>

#include "vigil/core/display_text.h"

namespace vigil {
namespace {

TEST(DisplayText, OrdinaryTextIsUnchanged) {
  for (const std::string s : {"platform 2 north", "quai 2 — nord, caméra ①", "\u05e9\u05dc\u05d5\u05dd", "\U0001F600",
                              "<b>bold</b> & 'quoted'"})
    EXPECT_EQ(displayLine(s), s);
  EXPECT_EQ(displayText("two\nlines\tand a tab"), "two\nlines\tand a tab");
}

TEST(DisplayText, ControlsBecomeVisiblePictures) {
  EXPECT_EQ(displayLine("a\nb"), "a\u2424b");
  EXPECT_EQ(displayLine("red \x1b[31m"), "red \u241b[31m");
  EXPECT_EQ(displayLine(std::string("nul\0x", 5)), "nul\u2400x");
  EXPECT_EQ(displayLine("del\x7f"), "del\u2421");
  EXPECT_EQ(displayLine("tab\t"), "tab\u2409");
  EXPECT_EQ(displayText("esc\x1b kept?\n"), "esc\u241b kept?\n");
  EXPECT_EQ(displayLine("c1 \u0085"), "c1 \uFFFD");
  EXPECT_EQ(displayLine("line\u2028sep"), "line\uFFFDsep");
}

TEST(DisplayText, BidiOverridesCannotReorderWhatFollows) {
  EXPECT_EQ(displayLine("invoice \u202egpj.exe\u202c"), "invoice \uFFFDgpj.exe\uFFFD");
  EXPECT_EQ(displayText("\u2066isolate\u2069 \u202aembed"), "\uFFFDisolate\uFFFD \uFFFDembed");
}

TEST(DisplayText, LengthIsBoundedInCharactersNotBytes) {
  const std::string longName(10000, 'x');
  EXPECT_EQ(displayLine(longName), std::string(200, 'x') + "\u2026");
  EXPECT_EQ(displayLine(longName, 5), "xxxxx\u2026");
  std::string accents;
  for (int i = 0; i < 300; ++i) accents += "é";
  std::string expected;
  for (int i = 0; i < 200; ++i) expected += "é";
  EXPECT_EQ(displayLine(accents), expected + "\u2026");
  EXPECT_EQ(displayLine("exactly", 7), "exactly");
}

TEST(DisplayText, InvalidUtf8BecomesReplacementCharacters) {
  EXPECT_EQ(displayLine("a\xff" "b"), "a\uFFFDb");
  EXPECT_EQ(displayLine("cut \xe2\x82"), "cut \uFFFD");
  EXPECT_EQ(displayLine("overlong \xc0\xaf"), "overlong \uFFFD\uFFFD");
  EXPECT_EQ(displayLine("surrogate \xed\xa0\x80"), "surrogate \uFFFD");
  EXPECT_EQ(displayLine("beyond \xf5\x80\x80\x80"), "beyond \uFFFD\uFFFD\uFFFD\uFFFD");
  EXPECT_EQ(displayLine("\xe2\x82" "a"), "\uFFFDa");  // the byte after a cut sequence is kept
}

}  // namespace
}  // namespace vigil
