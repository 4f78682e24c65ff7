// The browser page's settings from its address (docs/browser.md): query parameters that
// mirror the command line's common options, checked by the command line's own parser, and
// `#scene=` followed by a scene file in base64url. Pure C++, so the desktop tests cover it.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

#include "app/cli/cli.hpp"
#include "app/state/messages.hpp"
#include "core/scene.hpp"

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
  Scene scene;  // the #scene (or the built-in default), with the options applied over it
};

// What a link carries besides the scene: how it is looked at (not part of scene files).
struct LinkView {
  ComparisonOptions comparison = {kAllTerms, kViewLayout};  // the page's defaults, as the viewer's
  std::string language = kLanguages[0].code;
};

// A link that opens the page with `scene` and `view`: `page` (the page's address without query
// or fragment), the view's values that differ from the defaults as query parameters, and
// `#scene=` with the scene file's JSON in base64url. parsePageAddress() reads it back.
std::string pageLink(const std::string& page, const Scene& scene, const LinkView& view);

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
