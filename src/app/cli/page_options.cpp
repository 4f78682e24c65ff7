// The page's address → options: each known query parameter becomes `--name=value` for the
// command line's parser (so the same values are accepted, with the same messages), the scene
// comes from base64url JSON through the scene file parser.
#include "app/cli/page_options.hpp"

#include <algorithm>
#include <array>
#include <iostream>
#include <sstream>
#include <vector>

#include "app/state/lessons.hpp"
#include "core/ascii_case.hpp"
#include "core/raw_deflate.hpp"
#include "core/scene_json.hpp"

namespace eggshade {

std::string pageParameterNames() {
  std::string names;
  for (const PageParameter& p : kPageParameters) names += (names.empty() ? "" : ", ") + std::string(p.name);
  return names;
}

namespace {

// application/x-www-form-urlencoded, as browsers write query strings: '+' is a space.
std::string percentDecode(std::string_view text, std::string_view what) {
  std::string out;
  for (std::size_t k = 0; k < text.size(); ++k) {
    if (text[k] == '+') {
      out += ' ';
    } else if (text[k] != '%') {
      out += text[k];
    } else {
      const int high = k + 2 < text.size() ? hexDigit(text[k + 1]) : -1;
      const int low = high >= 0 ? hexDigit(text[k + 2]) : -1;
      if (low < 0) throw PageAddressError(std::string(what) + ": malformed percent-encoding (%XX)");
      out += static_cast<char>(high * 16 + low);
      k += 2;
    }
  }
  return out;
}

// The `name=value` pairs of a query ("?a=1&&b=2": "a=1", "b=2"), as written.
std::vector<std::string_view> queryPairs(std::string_view query) {
  std::vector<std::string_view> pairs;
  if (!query.empty() && query.front() == '?') query.remove_prefix(1);
  while (!query.empty()) {
    const std::size_t end = std::min(query.find('&'), query.size());
    if (end > 0) pairs.push_back(query.substr(0, end));
    query.remove_prefix(std::min(end + 1, query.size()));
  }
  return pairs;
}

// The command line's parser on `view` with these options; its one-line message on failure.
Invocation parseAsCommandLine(const std::vector<std::string>& options) {
  std::vector<std::string> args = {"eggshade", "view"};
  args.insert(args.end(), options.begin(), options.end());
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  std::ostringstream errors;
  std::streambuf* const stderrBuffer = std::cerr.rdbuf(errors.rdbuf());
  ParseResult parsed;
  try {
    parsed = parseCommandLine(static_cast<int>(argv.size()), argv.data());
  } catch (...) {
    std::cerr.rdbuf(stderrBuffer);
    throw;
  }
  std::cerr.rdbuf(stderrBuffer);
  if (!parsed.invocation) {
    std::string message = errors.str();
    const std::string prefix = "eggshade: error: ";
    if (message.rfind(prefix, 0) == 0) message.erase(0, prefix.size());
    while (!message.empty() && (message.back() == '\n' || message.back() == ' ')) message.pop_back();
    throw PageAddressError(message.empty() ? "the address's options were not accepted" : message);
  }
  return *parsed.invocation;
}

}  // namespace

std::string pageWording(const std::string& commandLineMessage) {
  std::string text = commandLineMessage;
  const std::string help = " (see eggshade view --help)";
  if (const std::size_t at = text.rfind(help); at != std::string::npos && at + help.size() == text.size())
    text.erase(at);
  if (text.rfind("--", 0) == 0) {
    text.replace(0, 2, "?");
    // "--samples 8 is more than …": the parameter as the address writes it, ?samples=8.
    const std::size_t space = text.find(' '), colon = text.find(':');
    if (space != std::string::npos && space < colon) text[space] = '=';
  }
  const std::size_t colon = text.find(": ");
  if (colon == std::string::npos) return text;
  const std::string name = text.substr(0, colon + 2);
  std::string detail = text.substr(colon + 2);
  const auto quoted = [](const std::string& value) {
    const bool plain = !value.empty() && value.front() != ' ' && value.back() != ' ';
    return plain ? value : "\"" + value + "\"";
  };
  // CLI11's "a,b,c" as a sentence writes it: "a, b, c".
  const auto listed = [](std::string choices) {
    for (std::size_t k = 0; (k = choices.find(',', k)) != std::string::npos; k += 2)
      choices.replace(k, 1, ", ");
    return choices;
  };
  // CLI11's "1 required TEXT:{a,b} missing" (an empty ?name=): no value, and what it may be.
  if (detail.rfind("1 required ", 0) == 0 && detail.size() > 8 &&
      detail.compare(detail.size() - 8, 8, " missing") == 0) {
    const std::size_t open = detail.find('{'), close = detail.rfind('}');
    const std::string choices =
        open != std::string::npos && close > open ? listed(detail.substr(open + 1, close - open - 1)) : "";
    return name + "no value" + (choices.empty() ? "" : " (one of " + choices + ")");
  }
  // CLI11's "VALUE not in {a,b}".
  if (const std::size_t notIn = detail.rfind(" not in {");
      notIn != std::string::npos && detail.back() == '}') {
    return name + quoted(detail.substr(0, notIn)) + " is not one of " +
           listed(detail.substr(notIn + 9, detail.size() - notIn - 10));
  }
  // The project's own "must be … (got VALUE)".
  if (const std::size_t got = detail.rfind(" (got "); got != std::string::npos && detail.back() == ')')
    detail = detail.substr(0, got) + " (got " + quoted(detail.substr(got + 6, detail.size() - got - 7)) + ")";
  return name + detail;
}

PageOptions parsePageAddress(const std::string& search, const std::string& hash) {
  PageOptions page;
  std::vector<std::string> options, ignored;
  for (const std::string_view pair : queryPairs(search)) {
    const std::size_t equals = pair.find('=');
    const std::string name = percentDecode(pair.substr(0, equals), "?" + std::string(pair.substr(0, equals)));
    const std::string value =
        equals == std::string_view::npos ? "" : percentDecode(pair.substr(equals + 1), "?" + name);
    const PageParameter* parameter = nullptr;
    for (const PageParameter& p : kPageParameters)
      if (name == p.name) parameter = &p;
    if (!parameter) {
      // Not the page's: a mail or social site's tracking (utm_source, fbclid), or a mistake;
      // the page opens all the same and the console says what it ignored.
      ignored.push_back("?" + name +
                        (name == "scene"     ? " (a scene goes after #, as #scene=)"
                         : name == "shaders" ? " (the browser cannot read a shader directory)"
                                             : ""));
      continue;
    }
    page.given.push_back(name);
    if (name == "progressive" && value != "0" && value != "1" && value != "on" && value != "off") {
      throw PageAddressError("?progressive: must be 0 or 1 (got " + (value.empty() ? "no value" : value) +
                             ")");
    } else if (parameter->viewOption) {
      // ?progressive=0|1, as ?panel: the command line's off|on.
      const std::string given = name != "progressive" ? value
                                : value == "0"        ? "off"
                                : value == "1"        ? "on"
                                                      : value;
      options.push_back("--" + name + "=" + given);  // one argument: a value is never taken for a flag
      page.widthGiven = page.widthGiven || name == "width";
      page.heightGiven = page.heightGiven || name == "height";
      page.languageGiven = page.languageGiven || name == "lang";
    } else if (name == "panel") {
      if (value != "0" && value != "1")
        throw PageAddressError("?panel: must be 0 or 1 (got " + (value.empty() ? "no value" : value) + ")");
      page.panel = value == "1";
    }
  }
  Invocation view;
  try {
    view = parseAsCommandLine(options);
  } catch (const PageAddressError& e) {
    throw PageAddressError(pageWording(e.what()));
  }
  page.common = view.common;
  page.lesson = view.lesson;
  page.language = view.language;
  page.progressive = view.progressive;

  std::string_view fragment = hash;
  if (!fragment.empty() && fragment.front() == '#') fragment.remove_prefix(1);
  page.scene = defaultScene();
  constexpr std::string_view kScene = "scene=", kSceneZ = "scenez=";
  const bool compressed = fragment.rfind(kSceneZ, 0) == 0;
  if (compressed || fragment.rfind(kScene, 0) == 0) {
    const std::string source = compressed ? "#scenez" : "#scene";
    std::string json;
    try {
      json = decodeBase64Url(fragment.substr((compressed ? kSceneZ : kScene).size()));
      // The changes from the default scene, or in a lesson from the lesson's.
      if (compressed)
        json = expandSceneJson(inflateRaw(json, kMaxLinkSceneBytes),
                               page.lesson > 0 ? lessonScene(page.lesson - 1) : defaultScene());
    } catch (const std::invalid_argument& e) {
      throw PageAddressError(source + ": " + e.what());
    }
    page.scene = parseScene(json, source);  // a SceneError's one line, as for a file
    page.sceneGiven = true;
  } else if (!fragment.empty()) {
    const std::string shown(fragment.substr(0, std::min<std::size_t>(fragment.size(), 20)));
    ignored.push_back("#" + shown + (fragment.size() > 20 ? "…" : "") + " (not #scene= or #scenez=)");
  }
  for (const std::string& what : ignored)
    page.ignored += (page.ignored.empty() ? "eggshade: ignored " : ", ") + what;
  if (!page.ignored.empty())
    page.ignored += "; the page takes ?" + pageParameterNames() + " and #scene= or #scenez=";
  applyOverrides(page.common, page.scene);
  return page;
}

void applyGivenComparison(const PageOptions& page, ComparisonOptions& comparison) {
  const ComparisonOptions& from = page.common.comparison;
  for (const std::string& name : page.given) {
    if (name == "terms") comparison.terms = from.terms;
    if (name == "layout") comparison.layout = from.layout;
    if (name == "left") comparison.left = from.left;
    if (name == "right") comparison.right = from.right;
    if (name == "diff-gain") comparison.diffGain = from.diffGain;
  }
}

std::string pageOwnParameters(std::string_view search) {
  constexpr std::string_view kOwn[] = {"width", "height", "samples", "panel", "progressive", "frame-budget"};
  std::string kept;
  for (const std::string_view pair : queryPairs(search)) {
    const std::string_view name = pair.substr(0, pair.find('='));
    if (std::find(std::begin(kOwn), std::end(kOwn), name) != std::end(kOwn))
      kept += (kept.empty() ? "" : "&") + std::string(pair);
  }
  return kept;
}

SharedLink sharedLink(const std::string& page, const Scene& scene, const LinkView& view) {
  SharedLink shared{pageLink(page, scene, view)};
  if (scene.equation.empty() || shared.link.size() <= kMaxEquationLinkChars) return shared;
  Scene without = scene;
  without.equation = {};
  return {pageLink(page, without, view), true};
}

std::string pageLink(const std::string& page, const Scene& scene, const LinkView& view,
                     const std::string& ownParameters) {
  const ComparisonOptions &defaults = view.baseline, &c = view.comparison;
  std::string query = ownParameters.empty() ? "" : "?" + ownParameters;
  auto add = [&](const char* name, const std::string& value) {
    query += (query.empty() ? "?" : "&") + std::string(name) + "=" + value;  // the values need no escaping
  };
  if (view.lesson > 0) add("lesson", std::to_string(view.lesson));
  // A mask that is none of the named choices cannot be written: the link then draws all terms.
  if (c.terms != defaults.terms && parseTerms(termsName(c.terms))) add("terms", termsName(c.terms));
  if (c.layout != defaults.layout) add("layout", toString(c.layout));
  if (c.left != defaults.left) add("left", toString(c.left));
  if (c.right != defaults.right) add("right", toString(c.right));
  if (c.diffGain != defaults.diffGain) add("diff-gain", std::to_string(c.diffGain));
  if (view.language != LinkView{}.language) add("lang", view.language);
  return page + query + "#scenez=" + encodeBase64Url(deflateRaw(compactSceneJson(scene, view.baseScene)));
}

namespace {
constexpr std::string_view kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_";
}

std::string encodeBase64Url(std::string_view bytes) {
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t k = 0; k < bytes.size(); k += 3) {
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - k);
    std::uint32_t chunk = 0;
    for (std::size_t j = 0; j < 3; ++j)
      chunk = chunk << 8 | (j < n ? static_cast<unsigned char>(bytes[k + j]) : 0u);
    for (std::size_t j = 0; j < n + 1; ++j) out += kAlphabet[(chunk >> (18 - 6 * j)) & 63];
  }
  return out;
}

std::string decodeBase64Url(std::string_view text) {
  while (!text.empty() && text.back() == '=') text.remove_suffix(1);
  if (text.size() % 4 == 1)
    throw std::invalid_argument("not base64url: " + std::to_string(text.size()) +
                                " characters cannot be whole bytes");
  std::string out;
  std::uint32_t bits = 0;
  int count = 0;
  for (std::size_t k = 0; k < text.size(); ++k) {
    const std::size_t value = kAlphabet.find(text[k]);
    if (value == std::string_view::npos)
      throw std::invalid_argument(
          "not base64url (A-Z a-z 0-9 - _): character " + std::to_string(k + 1) +
          (text[k] == '+' || text[k] == '/' ? " is from plain base64 ('+' or '/')" : ""));
    bits = bits << 6 | static_cast<std::uint32_t>(value);
    count += 6;
    if (count >= 8) {
      count -= 8;
      out += static_cast<char>((bits >> count) & 0xFF);
    }
  }
  return out;
}

}  // namespace eggshade
