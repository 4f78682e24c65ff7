// The page's address → options: each known query parameter becomes `--name=value` for the
// command line's parser (so the same values are accepted, with the same messages), the scene
// comes from base64url JSON through the scene file parser.
#include "app/cli/page_options.hpp"

#include <array>
#include <iostream>
#include <sstream>
#include <vector>

#include "core/ascii_case.hpp"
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

PageOptions parsePageAddress(const std::string& search, const std::string& hash) {
  PageOptions page;
  std::vector<std::string> options;
  std::string_view query = search;
  if (!query.empty() && query.front() == '?') query.remove_prefix(1);
  while (!query.empty()) {
    const std::size_t end = std::min(query.find('&'), query.size());
    const std::string_view pair = query.substr(0, end);
    query.remove_prefix(std::min(end + 1, query.size()));
    if (pair.empty()) continue;  // "?a=1&&b=2"
    const std::size_t equals = pair.find('=');
    const std::string name = percentDecode(pair.substr(0, equals), "?" + std::string(pair.substr(0, equals)));
    const std::string value =
        equals == std::string_view::npos ? "" : percentDecode(pair.substr(equals + 1), "?" + name);
    const PageParameter* parameter = nullptr;
    for (const PageParameter& p : kPageParameters)
      if (name == p.name) parameter = &p;
    if (parameter && parameter->viewOption) {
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
      if (value != "0" && value != "1") throw PageAddressError("?panel: must be 0 or 1 (got " + value + ")");
      page.panel = value == "1";
    } else if (name == "shaders") {
      throw PageAddressError(
          "?shaders: the browser cannot read a shader directory (the embedded shaders are used)");
    } else if (name == "scene") {
      throw PageAddressError(
          "?scene: a scene goes after # as #scene= and the scene file's JSON in base64url");
    } else {
      throw PageAddressError("?" + name + ": unknown parameter (allowed: " + pageParameterNames() +
                             "; and #scene= for a scene)");
    }
  }
  const Invocation view = parseAsCommandLine(options);
  page.common = view.common;
  page.lesson = view.lesson;
  page.language = view.language;
  page.progressive = view.progressive;

  std::string_view fragment = hash;
  if (!fragment.empty() && fragment.front() == '#') fragment.remove_prefix(1);
  constexpr std::string_view kScene = "scene=";
  if (fragment.empty()) {
    page.scene = defaultScene();
  } else if (fragment.rfind(kScene, 0) == 0) {
    std::string json;
    try {
      json = decodeBase64Url(fragment.substr(kScene.size()));
    } catch (const std::invalid_argument& e) {
      throw PageAddressError(std::string("#scene: ") + e.what());
    }
    page.scene = parseScene(json, "#scene");  // a SceneError's one line, as for a file
  } else {
    const std::string shown(fragment.substr(0, std::min<std::size_t>(fragment.size(), 20)));
    throw PageAddressError("#" + shown + (fragment.size() > 20 ? "…" : "") +
                           ": unknown (after # the address takes scene= and a scene in base64url)");
  }
  applyOverrides(page.common, page.scene);
  return page;
}

std::string pageLink(const std::string& page, const Scene& scene, const LinkView& view) {
  const ComparisonOptions defaults = LinkView{}.comparison, &c = view.comparison;
  std::string query;
  auto add = [&](const char* name, const std::string& value) {
    query += (query.empty() ? "?" : "&") + std::string(name) + "=" + value;  // the values need no escaping
  };
  // A mask that is none of the named choices cannot be written: the link then draws all terms.
  if (c.terms != defaults.terms && parseTerms(termsName(c.terms))) add("terms", termsName(c.terms));
  if (c.layout != defaults.layout) add("layout", toString(c.layout));
  if (c.left != defaults.left) add("left", toString(c.left));
  if (c.right != defaults.right) add("right", toString(c.right));
  if (c.diffGain != defaults.diffGain) add("diff-gain", std::to_string(c.diffGain));
  if (view.language != LinkView{}.language) add("lang", view.language);
  return page + query + "#scene=" + encodeBase64Url(sceneToJson(scene));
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
