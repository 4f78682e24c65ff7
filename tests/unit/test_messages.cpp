// The message table (src/app/state/messages.hpp): every Polish entry is usable (its format matches the
// English, its letters are in the panel's font), lookups, ImGui ids and Polish plural forms.
#include <gtest/gtest.h>

#include <algorithm>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "app/state/messages.hpp"

namespace eggshade {
namespace {

// The printf conversions of a format, in order ("%d of %d" → {"%d", "%d"}).
std::vector<std::string> conversions(const std::string& format) {
  static const std::regex conversion(R"(%[-+ #0]*\d*(?:\.\d+)?(?:z|l|ll|h)?[a-zA-Z%])");
  std::vector<std::string> found;
  for (auto it = std::sregex_iterator(format.begin(), format.end(), conversion); it != std::sregex_iterator();
       ++it)
    found.push_back(it->str());
  return found;
}

// The code points of UTF-8 text; -1 for a malformed sequence.
std::vector<long> codePoints(const std::string& text) {
  std::vector<long> points;
  for (std::size_t k = 0; k < text.size();) {
    const unsigned char c = static_cast<unsigned char>(text[k]);
    const int length = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 0;
    if (length == 0 || k + length > text.size()) return {-1};
    long point = length == 1 ? c : c & (0x7F >> length);
    for (int j = 1; j < length; ++j) point = (point << 6) | (static_cast<unsigned char>(text[k + j]) & 0x3F);
    points.push_back(point);
    k += length;
  }
  return points;
}

// The glyphs the panel's font is loaded with (src/platform/imgui_platform.cpp, kGlyphRanges):
// Basic Latin to Latin Extended-A (Polish ąćęłńóśźż), Greek, dashes, arrows, minus, ≤ ≥.
bool inPanelFont(long p) {
  return (p >= 0x20 && p <= 0x17F) || (p >= 0x370 && p <= 0x3FF) || (p >= 0x2013 && p <= 0x2026) ||
         (p >= 0x2190 && p <= 0x2193) || p == 0x2212 || (p >= 0x2264 && p <= 0x2265) || p == '\n';
}

class Messages : public ::testing::Test {
 protected:
  void TearDown() override { setLanguage(Language::English); }
};

TEST_F(Messages, EveryPolishEntryIsComplete) {
  std::set<std::string> keys;
  for (const Translation& t : polishTranslations()) {
    SCOPED_TRACE(t.english);
    EXPECT_TRUE(keys.insert(t.english).second) << "listed twice";
    ASSERT_NE(t.polish, nullptr);
    EXPECT_FALSE(std::string(t.polish).empty());
    EXPECT_EQ(conversions(t.english), conversions(t.polish)) << t.polish;
    for (long p : codePoints(t.polish))
      EXPECT_TRUE(inPanelFont(p)) << "U+" << std::hex << p << " in " << t.polish;
  }
  for (const PluralTranslation& p : polishPlurals())
    for (const char* form : {p.one, p.few, p.many}) {
      SCOPED_TRACE(p.englishMany);
      EXPECT_EQ(conversions(p.englishMany), conversions(form)) << form;
      EXPECT_EQ(conversions(p.englishOne), conversions(form)) << form;
    }
}

TEST_F(Messages, PolishUsesItsDiacritics) {
  // The table is real Polish, not ASCII transliteration: its letters ą ć ę ł ń ó ś ź ż all occur.
  std::string all;
  for (const Translation& t : polishTranslations()) all += t.polish;
  for (const char* letter : {"ą", "ć", "ę", "ł", "ń", "ó", "ś", "ź", "ż"})
    EXPECT_NE(all.find(letter), std::string::npos) << letter;
}

TEST_F(Messages, LooksUpInTheCurrentLanguage) {
  EXPECT_STREQ(tr("Shading"), "Shading");
  setLanguage(Language::Polish);
  EXPECT_STREQ(tr("Shading"), "Cieniowanie");
  EXPECT_STREQ(tr("azimuth##camera"), "azymut##camera");  // ImGui's id suffix kept
  EXPECT_EQ(trId("Shading"), "Cieniowanie###Shading");
  setLanguage(Language::English);
  EXPECT_EQ(trId("Shading"), "Shading###Shading");  // the same id in both languages
}

TEST_F(Messages, RecordsWhatHasNoPolish) {
  setLanguage(Language::Polish);
  EXPECT_STREQ(tr("no such string in the table"), "no such string in the table");
  const std::vector<std::string> missing = untranslated();
  EXPECT_NE(std::find(missing.begin(), missing.end(), "no such string in the table"), missing.end());
  EXPECT_EQ(std::find(missing.begin(), missing.end(), "Shading"), missing.end());
}

TEST_F(Messages, CountsInPolishPluralForms) {
  EXPECT_EQ(trCount(1, "%d step", "%d steps"), "1 step");
  EXPECT_EQ(trCount(2, "%d step", "%d steps"), "2 steps");
  setLanguage(Language::Polish);
  const std::pair<int, const char*> expected[] = {{0, "0 kroków"},    {1, "1 krok"},      {2, "2 kroki"},
                                                  {4, "4 kroki"},     {5, "5 kroków"},    {12, "12 kroków"},
                                                  {14, "14 kroków"},  {22, "22 kroki"},   {25, "25 kroków"},
                                                  {104, "104 kroki"}, {112, "112 kroków"}};
  for (const auto& [count, text] : expected) EXPECT_EQ(trCount(count, "%d step", "%d steps"), text);
}

TEST_F(Messages, OneLanguageList) {
  Language l = Language::English;
  for (const LanguageInfo& info : kLanguages) {
    ASSERT_TRUE(parseLanguage(info.code, l));
    EXPECT_EQ(l, info.language);
    EXPECT_STREQ(languageCode(l), info.code);
  }
  EXPECT_FALSE(parseLanguage("de", l));
  EXPECT_EQ(languageCodes(" | "), "en | pl");
}

// The page's language when the address names none: the first of the browser's that the
// interface speaks (docs/browser.md).
TEST(BrowserLanguages, TheFirstThatTheInterfaceSpeaksIsChosen) {
  EXPECT_EQ(firstSpokenLanguage({"pl-PL", "en-US"}), Language::Polish);
  EXPECT_EQ(firstSpokenLanguage({"PL"}), Language::Polish);
  EXPECT_EQ(firstSpokenLanguage({"de-DE", "pl", "en"}), Language::Polish);
  EXPECT_EQ(firstSpokenLanguage({"en-GB", "pl-PL"}), Language::English);
  EXPECT_EQ(firstSpokenLanguage({"de", "fr-FR"}), std::nullopt);
  EXPECT_EQ(firstSpokenLanguage({}), std::nullopt);
  EXPECT_EQ(firstSpokenLanguage({"plx", ""}), std::nullopt);  // a primary subtag, not a prefix
}

}  // namespace
}  // namespace eggshade
