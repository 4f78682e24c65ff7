// The TrueType check (core/font_check.hpp) on the real DejaVu fonts and on damaged copies of them:
// truncated, emptied, fields bent to what a bit flip makes, garbage; and the rasterising check
// (trueTypeRasterProblem) on the real fonts and on outlines stb_truetype asserts on.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "core/font_check.hpp"

namespace eggshade {
namespace {

const char* const kDejaVu = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

std::string dejaVu() { return readFile(kDejaVu); }

std::uint32_t u32(const std::string& font, std::size_t at) {
  std::uint32_t v = 0;
  for (int k = 0; k < 4; ++k) v = v << 8 | static_cast<unsigned char>(font.at(at + k));
  return v;
}

void put16(std::string& font, std::size_t at, unsigned value) {
  font.at(at) = static_cast<char>(value >> 8 & 0xff);
  font.at(at + 1) = static_cast<char>(value & 0xff);
}

// Where the table `tag` starts, or with `end` ends (from the file's own directory).
std::size_t tableAt(const std::string& font, const char* tag, bool end = false) {
  const unsigned count = static_cast<unsigned char>(font[4]) << 8 | static_cast<unsigned char>(font[5]);
  for (unsigned k = 0; k < count; ++k)
    if (font.compare(12 + 16 * k, 4, tag) == 0)
      return u32(font, 12 + 16 * k + 8) + (end ? u32(font, 12 + 16 * k + 12) : 0);
  ADD_FAILURE() << "no " << tag << " table";
  return 0;
}

#define REQUIRE_DEJAVU() \
  if (!std::filesystem::is_regular_file(kDejaVu)) GTEST_SKIP() << kDejaVu << " is not installed"

TEST(FontCheck, AcceptsTheInstalledDejaVuFonts) {
  REQUIRE_DEJAVU();
  int checked = 0;
  for (const auto& entry : std::filesystem::directory_iterator("/usr/share/fonts/truetype/dejavu")) {
    if (entry.path().extension() != ".ttf") continue;
    EXPECT_EQ(trueTypeFontProblem(readFile(entry.path())), std::nullopt) << entry.path();
    ++checked;
  }
  EXPECT_GE(checked, 1);
}

TEST(FontCheck, RefusesEmptyAndGarbage) {
  EXPECT_NE(trueTypeFontProblem(""), std::nullopt);
  EXPECT_NE(trueTypeFontProblem(std::string(12, '\0')), std::nullopt);
  std::mt19937 random(27);
  std::string garbage(4096, '\0');
  for (char& c : garbage) c = static_cast<char>(random());
  EXPECT_NE(trueTypeFontProblem(garbage), std::nullopt);
  garbage.replace(0, 4, std::string("\0\1\0\0", 4));  // a TrueType version, then garbage
  EXPECT_NE(trueTypeFontProblem(garbage), std::nullopt);
  EXPECT_EQ(trueTypeFontProblem("ttcf" + garbage), "is a font collection (ttcf), not one font");
  EXPECT_EQ(trueTypeFontProblem("OTTO" + garbage), "has CFF outlines, not TrueType ones");
}

TEST(FontCheck, RefusesTruncatedCopies) {
  REQUIRE_DEJAVU();
  const std::string font = dejaVu();
  // Any cut before the end of the last table stb_truetype reads (a cut after it only loses
  // tables it never reads, which is no danger).
  std::size_t end = 0;
  for (const char* tag : {"cmap", "glyf", "head", "hhea", "hmtx", "loca", "maxp"})
    end = std::max(end, tableAt(font, tag, true));
  for (std::size_t length : {std::size_t(0), std::size_t(4), std::size_t(11), std::size_t(12),
                             std::size_t(200), std::size_t(4096), font.size() / 10, font.size() / 2, end - 1})
    EXPECT_NE(trueTypeFontProblem(font.substr(0, length)), std::nullopt) << "cut at " << length;
}

TEST(FontCheck, RefusesFieldsABitFlipBends) {
  REQUIRE_DEJAVU();
  const std::string font = dejaVu();
  const std::size_t maxp = tableAt(font, "maxp"), head = tableAt(font, "head"), hhea = tableAt(font, "hhea"),
                    loca = tableAt(font, "loca");
  const auto bent = [&](std::size_t at, unsigned value) {
    std::string copy = font;
    put16(copy, at, value);
    return trueTypeFontProblem(copy);
  };
  EXPECT_NE(bent(4, 0xffff), std::nullopt);         // numTables: the directory beyond the file
  EXPECT_NE(bent(maxp + 4, 0), std::nullopt);       // no glyphs
  EXPECT_NE(bent(maxp + 4, 0xffff), std::nullopt);  // more glyphs than loca and hmtx hold
  EXPECT_NE(bent(maxp + 4, 40), std::nullopt);      // fewer: cmap gives glyphs that do not exist
  EXPECT_NE(bent(head + 50, 2), std::nullopt);      // indexToLocFormat
  EXPECT_NE(bent(head + 18, 0), std::nullopt);      // unitsPerEm
  const unsigned descent =
      static_cast<unsigned char>(font[hhea + 6]) << 8 | static_cast<unsigned char>(font[hhea + 7]);
  EXPECT_NE(bent(hhea + 4, descent), std::nullopt);  // ascent = descent: a zero height (scale ∞)
  EXPECT_NE(bent(hhea + 34, 0), std::nullopt);       // numberOfHMetrics
  EXPECT_NE(bent(loca + 8, 0xffff), std::nullopt);   // a glyph's offset far out (or descending)
}

// Where glyph `g`'s outline starts (from loca, in either format).
std::size_t glyphAt(const std::string& font, unsigned g) {
  const std::size_t head = tableAt(font, "head"), loca = tableAt(font, "loca"), glyf = tableAt(font, "glyf");
  const bool longOffsets = font.at(head + 51) != 0;
  const auto u16 = [&](std::size_t at) {
    return unsigned(static_cast<unsigned char>(font.at(at))) << 8 |
           static_cast<unsigned char>(font.at(at + 1));
  };
  return glyf + (longOffsets ? u32(font, loca + 4 * g) : 2 * u16(loca + 2 * g));
}

TEST(FontCheck, RefusesAGlyphBoxThatEndsBeforeItStarts) {
  // Dear ImGui packs a rectangle of the box's size into its atlas: a negative width crashed it
  // (found by fuzz_font). xMax at xMin - 1, then yMax at yMin - 1.
  REQUIRE_DEJAVU();
  const std::string font = dejaVu();
  const std::size_t glyph = glyphAt(font, 36);  // "A"
  for (const std::size_t field : {std::size_t(2), std::size_t(4)}) {
    std::string copy = font;
    const unsigned start = unsigned(static_cast<unsigned char>(copy[glyph + field])) << 8 |
                           static_cast<unsigned char>(copy[glyph + field + 1]);
    put16(copy, glyph + field + 4, (start - 1) & 0xffff);
    EXPECT_EQ(trueTypeFontProblem(copy), "glyph 36's box ends before it starts") << "field " << field;
  }
}

// The panel's characters (platform/imgui_platform.cpp) at ImGui's oversampling there.
FontRaster panelRaster(float pixels) {
  return {pixels,
          2,
          1,
          {{0x20, 0x17F},
           {0x370, 0x3FF},
           {0x2013, 0x2026},
           {0x2190, 0x2193},
           {0x2212, 0x2212},
           {0x2264, 0x2265}}};
}

TEST(FontRaster, DrawsTheInstalledDejaVuFontsAtThePanelsSizes) {
  REQUIRE_DEJAVU();
  for (const char* name : {"DejaVuSans.ttf", "DejaVuSansMono.ttf"}) {
    const std::string font = readFile(std::string("/usr/share/fonts/truetype/dejavu/") + name);
    ASSERT_EQ(trueTypeFontProblem(font), std::nullopt) << name;
    // 15 px text and 14 px monospace, at the UI scales 0.75 to 3 on a display scale up to 2.
    for (const float pixels : {10.5f, 13.0f, 15.0f, 18.75f, 22.5f, 30.0f, 45.0f, 90.0f})
      EXPECT_EQ(trueTypeRasterProblem(font, panelRaster(pixels)), std::nullopt) << name << " at " << pixels;
  }
}

TEST(FontRaster, AnAssertionOfStbTruetypeIsARefusal) {
  // Every composite glyph told to place its first part by matching points, which stb_truetype
  // asserts it does not do (STBTT_assert(0), an abort with Debian's libstb). The structural check
  // refuses that itself; the rasterising check, asked anyway, says so instead of ending.
  REQUIRE_DEJAVU();
  std::string font = dejaVu();
  const std::size_t maxp = tableAt(font, "maxp");
  const unsigned glyphs =
      unsigned(static_cast<unsigned char>(font[maxp + 4])) << 8 | static_cast<unsigned char>(font[maxp + 5]);
  int composites = 0;
  for (unsigned g = 0; g < glyphs; ++g) {
    const std::size_t at = glyphAt(font, g), next = glyphAt(font, g + 1);
    if (next - at >= 14 && font[at] == '\xff' && font[at + 1] == '\xff') {
      font[at + 11] = static_cast<char>(font[at + 11] & ~2);  // ARGS_ARE_XY_VALUES off
      ++composites;
    }
  }
  ASSERT_GT(composites, 0);
  EXPECT_EQ(trueTypeFontProblem(font).value_or("").find("matching points") != std::string::npos, true);
  const std::optional<std::string> problem = trueTypeRasterProblem(font, panelRaster(15.0f));
  ASSERT_TRUE(problem.has_value());
  EXPECT_NE(problem->find("fails stb_truetype's check 0"), std::string::npos) << *problem;
}

TEST(FontCheck, NeverReadsOutsideRandomlyFlippedCopies) {
  // Under the sanitizers (make check-deep) a read outside the data fails this test; the problem
  // found or not, the check returns.
  REQUIRE_DEJAVU();
  const std::string font = dejaVu();
  std::mt19937 random(2027);
  int refused = 0;
  for (int k = 0; k < 200; ++k) {
    std::string copy = font;
    for (int flip = 0; flip < 8; ++flip) copy[random() % 2048] ^= static_cast<char>(1 << (random() % 8));
    refused += trueTypeFontProblem(copy).has_value();
  }
  EXPECT_GT(refused, 0);  // the directory, head, hhea and maxp are in the first 2 KiB
}

}  // namespace
}  // namespace eggshade
