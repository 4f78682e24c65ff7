// The interface's words in every language: write tr("English text") wherever the panel, a menu, a
// toast or the canvas shows text (add its Polish to app/state/messages_pl.cpp); English is the key.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace eggshade {

enum class Language { English, Polish };

// The languages the interface speaks: the one list --lang, ?lang= and the panel's choice use.
struct LanguageInfo {
  Language language;
  const char* code;  // "en", as --lang and ?lang= take it
  const char* name;  // "polski", in its own language
};
inline constexpr LanguageInfo kLanguages[] = {{Language::English, "en", "English"},
                                              {Language::Polish, "pl", "polski"}};
// "en" or "pl" (kLanguages' codes); false for anything else.
bool parseLanguage(const std::string& code, Language& out);
const char* languageCode(Language language);
// The first of a browser's languages (navigator.languages: "pl-PL", "en-US", ...) that the
// interface speaks, by its primary subtag, case aside; nullopt when it speaks none of them.
std::optional<Language> firstSpokenLanguage(const std::vector<std::string>& tags);
// "en | pl", for --help and error messages.
std::string languageCodes(const char* separator);

// The language tr() answers in (the viewer sets it from ViewOptions::language every frame).
void setLanguage(Language language);
Language currentLanguage();

// `english` in the current language. A string with no entry comes back in English and is
// recorded (untranslated()), so the tests notice it. An ImGui id suffix stays: "azimuth##camera"
// is "azymut##camera".
const char* tr(const char* english);
// tr(english) with a stable ImGui id: "Cieniowanie###Shading" keeps a header's open state, a
// window's place and a combo's id when the language changes.
std::string trId(const char* english);
// A count with its noun in the right plural form: trCount(1, "%d step", "%d steps") is "1 step",
// in Polish "1 krok", "3 kroki", "5 kroków" (the entry's three forms, app/state/messages_pl.cpp).
std::string trCount(int count, const char* englishOne, const char* englishMany);

// The strings asked for since the start that have no entry in the language they were asked in.
std::vector<std::string> untranslated();

// The Polish table (app/state/messages_pl.cpp): for each English key its Polish text; plurals have
// their one/few/many forms (few: 2-4, 22-24...; many: 0, 5-21, 25-31...).
struct Translation {
  const char* english;
  const char* polish;
};
struct PluralTranslation {
  const char* englishOne;
  const char* englishMany;
  const char* one;
  const char* few;
  const char* many;
};
const std::vector<Translation>& polishTranslations();
const std::vector<PluralTranslation>& polishPlurals();

}  // namespace eggshade
