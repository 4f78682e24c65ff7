// Looks the interface's English strings up in the current language's table.
#include "app/state/messages.hpp"

#include <cctype>
#include <cstdio>
#include <set>
#include <string_view>
#include <unordered_map>

namespace eggshade {
namespace {

Language gLanguage = Language::English;

std::set<std::string>& missing() {
  static std::set<std::string> strings;
  return strings;
}

const std::unordered_map<std::string_view, const char*>& polishByEnglish() {
  static const std::unordered_map<std::string_view, const char*> table = [] {
    std::unordered_map<std::string_view, const char*> t;
    for (const Translation& entry : polishTranslations()) t.emplace(entry.english, entry.polish);
    return t;
  }();
  return table;
}

// Polish plural forms: 1 → one; 2-4 (not 12-14) → few; everything else → many.
const char* polishForm(int count, const PluralTranslation& p) {
  const int n = count < 0 ? -count : count;
  if (n == 1) return p.one;
  if (n % 10 >= 2 && n % 10 <= 4 && (n % 100 < 12 || n % 100 > 14)) return p.few;
  return p.many;
}

}  // namespace

bool parseLanguage(const std::string& code, Language& out) {
  for (const LanguageInfo& l : kLanguages)
    if (code == l.code) return out = l.language, true;
  return false;
}

std::optional<Language> firstSpokenLanguage(const std::vector<std::string>& tags) {
  for (const std::string& tag : tags) {
    std::string primary = tag.substr(0, tag.find_first_of("-_"));
    for (char& c : primary) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    Language language;
    if (parseLanguage(primary, language)) return language;
  }
  return std::nullopt;
}

const char* languageCode(Language language) {
  for (const LanguageInfo& l : kLanguages)
    if (l.language == language) return l.code;
  return kLanguages[0].code;
}

std::string languageCodes(const char* separator) {
  std::string codes;
  for (const LanguageInfo& l : kLanguages) codes += (codes.empty() ? "" : separator) + std::string(l.code);
  return codes;
}

void setLanguage(Language language) { gLanguage = language; }
Language currentLanguage() { return gLanguage; }

const char* tr(const char* english) {
  if (gLanguage == Language::English) return english;
  const std::string_view text(english);
  // "azimuth##camera": the shown part translated, ImGui's id suffix kept (composed once, kept).
  const std::size_t id = text.find("##");
  if (id != std::string_view::npos && id > 0) {
    static std::unordered_map<std::string, std::string> composed;
    auto [at, added] = composed.try_emplace(english);
    if (added) at->second = tr(std::string(text.substr(0, id)).c_str()) + std::string(text.substr(id));
    return at->second.c_str();
  }
  const auto& table = polishByEnglish();
  const auto found = table.find(text);
  if (found != table.end()) return found->second;
  missing().insert(english);
  return english;
}

std::string trId(const char* english) { return std::string(tr(english)) + "###" + english; }

std::string trCount(int count, const char* englishOne, const char* englishMany) {
  const char* format = count == 1 ? englishOne : englishMany;
  if (gLanguage == Language::Polish) {
    const PluralTranslation* entry = nullptr;
    for (const PluralTranslation& p : polishPlurals())
      if (std::string_view(p.englishOne) == englishOne && std::string_view(p.englishMany) == englishMany)
        entry = &p;
    if (entry)
      format = polishForm(count, *entry);
    else
      missing().insert(format);
  }
  char text[256];
  std::snprintf(text, sizeof text, format, count);
  return text;
}

std::vector<std::string> untranslated() { return {missing().begin(), missing().end()}; }

}  // namespace eggshade
