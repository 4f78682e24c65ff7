// The browser page's settings from its address (docs/browser.md "The page's address"): query
// parameters that mirror the command line's common options, checked by the command line's own
// parser, and `#scene=` (a scene file in base64url) or `#scenez=` (the same, raw-DEFLATE
// compressed first). Pure C++, so the desktop tests cover it.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "app/cli/cli.hpp"
#include "app/state/messages.hpp"
#include "core/scene.hpp"
#include "core/scene_json.hpp"

namespace eggshade {

// A mistake in the address: what() is the one line the page shows after "eggshade: error: ",
// the command line's own message for an option's value.
class PageAddressError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct PageOptions {
  CommonOptions common;                          // as `eggshade view` would have parsed the same options
  int lesson = 0;                                // ?lesson=K (1…), 0: none
  std::string language = kLanguages[0].code;     // ?lang=, one of kLanguages' codes
  bool languageGiven = false;                    // otherwise the page may take the browser's
  bool widthGiven = false, heightGiven = false;  // otherwise the canvas fills the window
  bool panel = true;                             // ?panel=0|1
  ProgressiveSettings progressive;               // ?progressive=0|1, ?frame-budget=MS
  Scene scene;              // the #scene (or the built-in default), with the options applied over it
  bool sceneGiven = false;  // the address had a #scene= or #scenez=
  // The parameters the address gave (their names, known ones only), in its order.
  std::vector<std::string> given;
  // What was ignored: parameters the page does not know (a link rewriter's utm_source, fbclid…)
  // and a fragment that is no scene (#top); "" when nothing was. One line for the console.
  std::string ignored;
};

// `comparison` with what the address gave of the comparison (?terms, ?layout, ?left, ?right,
// ?diff-gain) put over it: a lesson's link opens the lesson's own view with the link's changes.
void applyGivenComparison(const PageOptions& page, ComparisonOptions& comparison);

// What a link carries besides the scene: how it is looked at (not part of scene files).
struct LinkView {
  ComparisonOptions comparison = {kAllTerms, kViewLayout};  // the page's defaults, as the viewer's
  std::string language = kLanguages[0].code;
  int lesson = 0;  // 1…: the lesson open; 0: none
  // What the comparison is compared with to write only its changes: the page's defaults, or the
  // open lesson's own view.
  ComparisonOptions baseline = {kAllTerms, kViewLayout};
  // What the scene is compared with: the built-in default scene, or the open lesson's.
  Scene baseScene = defaultScene();
};

// A link that opens the page with `scene` and `view`: `page` (the page's address without query
// or fragment), the lesson and the view's values that differ from the baseline as query
// parameters, and `#scenez=` with the scene's fields that differ from the base scene (the
// defaults', or the lesson's), as compact JSON, raw-DEFLATE compressed, in base64url.
// parsePageAddress() reads it back.
// `ownParameters` ("width=640&panel=0", or ""): the page's own, written first (the address that
// follows the state keeps them; a shared link has none).
std::string pageLink(const std::string& page, const Scene& scene, const LinkView& view,
                     const std::string& ownParameters = "");

// The longest link "copy link" makes with the scene's own equation in it
// (docs/equation.md "In the page"): mail and chat programs cut longer ones, so a longer link
// leaves the equation out.
inline constexpr std::size_t kMaxEquationLinkChars = 8000;
// pageLink() of `scene`, and whether it left the scene's equation out to stay within
// kMaxEquationLinkChars (the link then opens the scene with the shipped equation).
struct SharedLink {
  std::string link;
  bool equationLeftOut = false;
};
SharedLink sharedLink(const std::string& page, const Scene& scene, const LinkView& view);

// The parameters of `search` that are the page's and not the scene's or the view's, as written
// (width, height, samples, panel, progressive, frame-budget), joined by '&'.
std::string pageOwnParameters(std::string_view search);

// The most a #scenez= may decompress to: a scene file's limit.
inline constexpr std::size_t kMaxLinkSceneBytes = kMaxSceneFileBytes;

// The command line's message for an option's value, worded for the page: `?name:` for
// `--name:`, no "see eggshade view --help", "no value" for a missing one, and a value with
// spaces at its ends (or none) shown in quotes.
std::string pageWording(const std::string& commandLineMessage);

// `search` is location.search ("" or "?a=b&c=d"), `hash` is location.hash ("" or "#scene=…").
// Throws PageAddressError.
PageOptions parsePageAddress(const std::string& search, const std::string& hash);

// RFC 4648 §5 (URL- and file-name-safe alphabet), padding optional when decoding and never
// written. decodeBase64Url throws std::invalid_argument on a character or length outside it.
std::string encodeBase64Url(std::string_view bytes);
std::string decodeBase64Url(std::string_view text);

// The query parameters the page understands (docs/browser.md): the options of `eggshade
// view` under the same names, handed to its parser (the common options, the comparison's and the
// lessons'), and the page's own.
struct PageParameter {
  const char* name;
  bool viewOption;  // `--name=value` for the command line's parser
};
inline constexpr PageParameter kPageParameters[] = {
    {"width", true},        {"height", true},      {"shading", true},      {"specular", true},
    {"subdivisions", true}, {"samples", true},     {"terms", true},        {"layout", true},
    {"left", true},         {"right", true},       {"diff-gain", true},    {"lesson", true},
    {"lang", true},         {"progressive", true}, {"frame-budget", true}, {"panel", false}};
// Their names, for messages: "width, height, …, panel".
std::string pageParameterNames();

}  // namespace eggshade
