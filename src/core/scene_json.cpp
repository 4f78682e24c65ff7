// Strict scene-file reader: every key known, every type and range checked, nothing clamped.
#include "core/scene_json.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "core/atomic_file.hpp"
#include "core/egg.hpp"
#include "core/file_input.hpp"
#include "core/scene_rules.hpp"
#include "core/terminal_text.hpp"

namespace eggshade {
namespace {

using nlohmann::json;

// A value as the message quotes it: JSON, escaped for the terminal, at most 40 bytes.
std::string describe(const json& value) { return terminalSafe(value.dump(), 40); }

// Walks the parsed document with the JSON path of the current value, for error messages.
class Reader {
 public:
  Reader(const std::string& source) : source_(source) {}

  [[noreturn]] void fail(const std::string& path, const std::string& detail) const {
    throw SceneError(source_, path.empty() ? "(top level)" : path, detail);
  }

  void requireObject(const json& value, const std::string& path,
                     std::initializer_list<const char*> keys) const {
    if (!value.is_object()) fail(path, "must be an object (got " + describe(value) + ")");
    for (const auto& item : value.items()) {
      bool known = false;
      for (const char* key : keys) known = known || item.key() == key;
      if (!known) {
        std::string allowed;
        for (const char* key : keys) allowed += std::string(allowed.empty() ? "" : ", ") + key;
        fail(join(path, item.key()), "unknown key (allowed here: " + allowed + ")");
      }
    }
  }

  // The key is the user's text (an unknown key is quoted as it was typed): escaped and bounded.
  static std::string join(const std::string& path, const std::string& key) {
    const std::string safe = terminalSafe(key);
    return path.empty() ? safe : path + "." + safe;
  }

  double number(const json& value, const std::string& path, const NumberRule& rule) const {
    if (!value.is_number() || !rule.allows(value.get<double>())) fail(path, mustBe(rule.allowed, describe(value)));
    return value.get<double>();
  }

  // Above 1 is allowed (brighter than white); above 1e6 would overflow the renderer's floats
  // once multiplied by another colour and the attenuation (rules::kColourComponent).
  Colour colour(const json& value, const std::string& path) const {
    if (!value.is_array() || value.size() != 3) fail(path, mustBe(rules::kColourAllowed, describe(value)));
    Colour c;
    for (int k = 0; k < 3; ++k)
      c[k] = number(value[k], path + "[" + std::to_string(k) + "]", rules::kColourComponent);
    return c;
  }

  bool boolean(const json& value, const std::string& path) const {
    if (!value.is_boolean()) fail(path, "must be true or false (got " + describe(value) + ")");
    return value.get<bool>();
  }

  std::string string(const json& value, const std::string& path, const std::string& allowed) const {
    if (!value.is_string()) fail(path, mustBe(allowed, describe(value)));
    return value.get<std::string>();
  }

 private:
  const std::string& source_;
};

// Calls `read(value, path)` for key `key` of `object` when it is present.
template <typename F>
void optional(const json& object, const std::string& path, const char* key, F read) {
  auto it = object.find(key);
  if (it != object.end()) read(*it, Reader::join(path, key));
}

void readMaterial(const Reader& r, const json& j, const std::string& path, Material& m) {
  r.requireObject(j, path, {"ambient", "diffuse", "specular", "emission", "shininess"});
  optional(j, path, "ambient", [&](const json& v, const std::string& p) { m.ambient = r.colour(v, p); });
  optional(j, path, "diffuse", [&](const json& v, const std::string& p) { m.diffuse = r.colour(v, p); });
  optional(j, path, "specular", [&](const json& v, const std::string& p) { m.specular = r.colour(v, p); });
  optional(j, path, "emission", [&](const json& v, const std::string& p) { m.emission = r.colour(v, p); });
  optional(j, path, "shininess", [&](const json& v, const std::string& p) {
    m.shininess = r.number(v, p, rules::kShininess);
  });
}

void readLight(const Reader& r, const json& j, const std::string& path, Light& l) {
  r.requireObject(
      j, path,
      {"enabled", "ambient", "diffuse", "specular", "azimuth", "elevation", "distance", "attenuation"});
  optional(j, path, "enabled", [&](const json& v, const std::string& p) { l.enabled = r.boolean(v, p); });
  optional(j, path, "ambient", [&](const json& v, const std::string& p) { l.ambient = r.colour(v, p); });
  optional(j, path, "diffuse", [&](const json& v, const std::string& p) { l.diffuse = r.colour(v, p); });
  optional(j, path, "specular", [&](const json& v, const std::string& p) { l.specular = r.colour(v, p); });
  optional(j, path, "azimuth",
           [&](const json& v, const std::string& p) { l.azimuth = r.number(v, p, rules::kAngle); });
  optional(j, path, "elevation",
           [&](const json& v, const std::string& p) { l.elevation = r.number(v, p, rules::kLightElevation); });
  optional(j, path, "distance",
           [&](const json& v, const std::string& p) { l.distance = r.number(v, p, rules::kLightDistance); });
  optional(j, path, "attenuation", [&](const json& a, const std::string& ap) {
    r.requireObject(a, ap, {"constant", "linear", "quadratic"});
    const NumberRule& rule = rules::kAttenuationCoefficient;
    optional(a, ap, "constant",
             [&](const json& v, const std::string& p) { l.attenuation.constant = r.number(v, p, rule); });
    optional(a, ap, "linear",
             [&](const json& v, const std::string& p) { l.attenuation.linear = r.number(v, p, rule); });
    optional(a, ap, "quadratic",
             [&](const json& v, const std::string& p) { l.attenuation.quadratic = r.number(v, p, rule); });
  });
  if (!isValidAttenuation(l.attenuation)) r.fail(Reader::join(path, "attenuation"), rules::kAttenuationNotAllZero);
}

void readCamera(const Reader& r, const json& j, const std::string& path, Camera& c) {
  r.requireObject(j, path, {"azimuth", "elevation", "distance", "fov"});
  optional(j, path, "azimuth",
           [&](const json& v, const std::string& p) { c.azimuth = r.number(v, p, rules::kAngle); });
  optional(j, path, "elevation",
           [&](const json& v, const std::string& p) { c.elevation = r.number(v, p, rules::kCameraElevation); });
  optional(j, path, "distance",
           [&](const json& v, const std::string& p) { c.distance = r.number(v, p, rules::kCameraDistance); });
  optional(j, path, "fov", [&](const json& v, const std::string& p) { c.fov = r.number(v, p, rules::kFov); });
}

Scene readScene(const Reader& r, const json& j) {
  Scene s = defaultScene();
  r.requireObject(j, "",
                  {"format", "version", "shading", "specular", "srgb", "egg", "material", "ambient", "lights",
                   "camera", "background"});
  optional(j, "", "format", [&](const json& v, const std::string& p) {
    if (r.string(v, p, "\"eggshade-scene\"") != "eggshade-scene")
      r.fail(p, "must be \"eggshade-scene\" (got " + describe(v) + ")");
  });
  optional(j, "", "version", [&](const json& v, const std::string& p) {
    if (!v.is_number_integer() || v.get<long long>() != 1)
      r.fail(p, "must be 1, the only version this eggshade reads (got " + describe(v) + ")");
  });
  optional(j, "", "shading", [&](const json& v, const std::string& p) {
    const std::string allowed = shadingsAllowed();
    if (!parseShading(r.string(v, p, allowed), s.shading)) r.fail(p, mustBe(allowed, describe(v)));
  });
  optional(j, "", "specular", [&](const json& v, const std::string& p) {
    const std::string allowed = specularModelsAllowed();
    if (!parseSpecularModel(r.string(v, p, allowed), s.specularModel)) r.fail(p, mustBe(allowed, describe(v)));
  });
  optional(j, "", "srgb", [&](const json& v, const std::string& p) { s.srgb = r.boolean(v, p); });
  optional(j, "", "egg", [&](const json& egg, const std::string& ep) {
    r.requireObject(egg, ep, {"subdivisions"});
    optional(egg, ep, "subdivisions", [&](const json& v, const std::string& p) {
      if (!v.is_number_integer() || !isValidSubdivisions(v.get<long long>()))
        r.fail(p, mustBe(rules::kSubdivisionsAllowed, describe(v)));
      s.subdivisions = v.get<int>();
    });
  });
  optional(j, "", "material",
           [&](const json& v, const std::string& p) { readMaterial(r, v, p, s.material); });
  optional(j, "", "ambient", [&](const json& v, const std::string& p) { s.globalAmbient = r.colour(v, p); });
  optional(j, "", "lights", [&](const json& v, const std::string& p) {
    if (!v.is_array() || v.size() > kMaxLights)
      r.fail(p, mustBe(rules::kLightsAllowed, v.is_array() ? std::to_string(v.size()) + " lights" : describe(v)));
    s.lights.clear();
    for (std::size_t i = 0; i < v.size(); ++i) {
      Light light = defaultLight(static_cast<int>(i));
      readLight(r, v[i], p + "[" + std::to_string(i) + "]", light);
      s.lights.push_back(light);
    }
  });
  optional(j, "", "camera", [&](const json& v, const std::string& p) { readCamera(r, v, p, s.camera); });
  optional(j, "", "background", [&](const json& v, const std::string& p) { s.background = r.colour(v, p); });
  return s;
}

// "line L, column C" of a byte offset, for syntax errors.
std::string locate(std::string_view text, std::size_t byte) {
  std::size_t line = 1, column = 1;
  for (std::size_t k = 0; k + 1 < byte && k < text.size(); ++k) {
    if (text[k] == '\n')
      ++line, column = 1;
    else
      ++column;
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

// nlohmann's messages start with "[json.exception.parse_error.101] parse error at line 1,
// column 2: "; keep only what follows (we say where ourselves). It quotes the token it stopped
// at, which is the file's text and may be long: escaped and bounded like every quote.
std::string syntaxDetail(const std::string& what) {
  std::string detail = what;
  if (detail.rfind("[json.exception.", 0) == 0) detail = detail.substr(detail.find("] ") + 2);
  if (detail.rfind("parse error", 0) == 0 && detail.find(": ") != std::string::npos)
    detail = detail.substr(detail.find(": ") + 2);
  return terminalSafe(detail, 160);
}

}  // namespace

SceneError::SceneError(std::string source, std::string field, std::string detail)
    // The file name is the user's text; the field and the detail quote only escaped pieces.
    : std::runtime_error(terminalSafe(source, kQuotedPathBytes) + ": " + field + ": " + detail),
      source_(std::move(source)),
      field_(std::move(field)),
      detail_(std::move(detail)) {}

namespace {

// The parser's input: the bytes of the text, with the furthest position read kept where the SAX
// handler can see it (nlohmann tells a handler where it is only on errors).
class TrackingIterator {
 public:
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;
  TrackingIterator(const char* at, const char** furthest) : at_(at), furthest_(furthest) {}
  reference operator*() const { return *at_; }
  TrackingIterator& operator++() {
    *furthest_ = ++at_;
    return *this;
  }
  bool operator==(const TrackingIterator& other) const { return at_ == other.at_; }
  bool operator!=(const TrackingIterator& other) const { return at_ != other.at_; }

 private:
  const char* at_;
  const char** furthest_;
};

// Builds the document as nlohmann's own DOM parser does, in time linear in the input, and checks
// while it parses what the document cannot show afterwards: duplicate keys (nlohmann keeps the
// last one), the nesting depth (deep nesting costs stack when the document is destroyed), and
// numbers too small for a double (strtod rounds 1e-400 to 0 without a word). The first problem
// stops the parse. (nlohmann's callback parser, used before, scans the whole parent container
// for discarded values at the end of every object: quadratic in `[{},{},…]`.)
class SceneSax {
 public:
  enum class Problem { None, Syntax, NumberRange, TooSmall, TooDeep, Duplicate };

  SceneSax(std::string_view text, const char* const* furthest) : text_(text), furthest_(furthest) {}

  bool null() { return value(nullptr); }
  bool boolean(bool b) { return value(b); }
  bool number_integer(json::number_integer_t n) { return value(n); }
  bool number_unsigned(json::number_unsigned_t n) { return value(n); }
  bool number_float(json::number_float_t x, const std::string& token) {
    if (x == 0 && token.find_first_of("123456789") < token.find_first_of("eE")) {
      // The token ends where reading stopped, or one byte before (the lexer reads one ahead).
      const std::size_t read = static_cast<std::size_t>(*furthest_ - text_.data());
      std::size_t start = read >= token.size() ? read - token.size() : 0;
      if (text_.substr(start, token.size()) != token && start > 0) --start;
      return stop(Problem::TooSmall, start + 1, token);
    }
    return value(x);
  }
  bool string(std::string& text) { return value(std::move(text)); }
  bool binary(json::binary_t&) { return stop(Problem::Syntax, 0, "binary value"); }  // not in JSON text
  bool start_object(std::size_t) { return open(json::value_t::object); }
  bool start_array(std::size_t) { return open(json::value_t::array); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }
  bool key(std::string& key) {
    Frame& object = frames_.back();
    if (object.container->find(key) != object.container->end()) {
      detail_ = Reader::join(pathOfOpenContainer(), key);
      problem_ = Problem::Duplicate;
      return false;
    }
    object.key = std::move(key);
    return true;
  }
  bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& e) {
    // 406: a number beyond double's range; nlohmann's message names it, the position follows it.
    if (e.id == 406) {
      const std::string what = e.what();
      const std::size_t open = what.find('\''), close = what.rfind('\'');
      const std::string number =
          open != std::string::npos && close > open + 1 ? what.substr(open + 1, close - open - 1) : "";
      return stop(Problem::NumberRange, position >= number.size() ? position - number.size() + 1 : 1, number);
    }
    return stop(Problem::Syntax, position, e.what());
  }

  json& document() { return root_; }
  Problem problem() const { return problem_; }
  std::size_t byte() const { return byte_; }  // 1-based, as nlohmann counts
  const std::string& detail() const { return detail_; }

 private:
  struct Frame {
    json* container;
    std::size_t elements = 0;  // arrays: the elements so far (the open one is the last)
    std::string key;           // objects: the key of the value being read
  };

  template <typename T>
  bool value(T&& v) {
    place(json(std::forward<T>(v)));
    return true;
  }
  json* place(json&& v) {
    if (frames_.empty()) {
      root_ = std::move(v);
      return &root_;
    }
    Frame& parent = frames_.back();
    if (parent.container->is_array()) {
      ++parent.elements;
      parent.container->push_back(std::move(v));  // only the closed siblings move
      return &parent.container->back();
    }
    json& slot = (*parent.container)[parent.key];
    slot = std::move(v);
    return &slot;
  }
  bool open(json::value_t type) {
    if (static_cast<int>(frames_.size()) >= kMaxJsonDepth) {
      problem_ = Problem::TooDeep;
      return false;
    }
    frames_.push_back(Frame{place(json(type)), 0, {}});
    return true;
  }
  bool close() {
    frames_.pop_back();
    return true;
  }
  bool stop(Problem problem, std::size_t byte, std::string detail) {
    problem_ = problem;
    byte_ = byte;
    detail_ = std::move(detail);
    return false;
  }
  // lights[1].attenuation: the JSON path of the innermost open container.
  std::string pathOfOpenContainer() const {
    std::string out;
    for (std::size_t k = 0; k + 1 < frames_.size(); ++k) {
      const Frame& parent = frames_[k];
      out = parent.container->is_array() ? out + "[" + std::to_string(parent.elements - 1) + "]"
                                         : Reader::join(out, parent.key);
    }
    return out;
  }

  std::string_view text_;
  const char* const* furthest_;
  json root_;
  std::vector<Frame> frames_;
  Problem problem_ = Problem::None;
  std::size_t byte_ = 0;
  std::string detail_;
};

}  // namespace

Scene parseScene(std::string_view text, const std::string& sourceName) {
  // nlohmann ends the input at a NUL byte, as if the text stopped there: whatever follows one
  // would be ignored. JSON text has none (not even inside strings, where control characters
  // must be escaped), so the first is an error.
  if (const std::size_t nul = text.find('\0'); nul != std::string_view::npos)
    throw SceneError(sourceName, locate(text, nul + 1),
                     "invalid JSON: a NUL byte (a scene file is UTF-8 text, which has none)");
  const char* furthest = text.data();
  SceneSax sax(text, &furthest);
  json::sax_parse(TrackingIterator(text.data(), &furthest),
                  TrackingIterator(text.data() + text.size(), &furthest), &sax, json::input_format_t::json,
                  /*strict=*/true, /*ignore_comments=*/false);
  switch (sax.problem()) {
    case SceneSax::Problem::None: break;
    case SceneSax::Problem::Syntax:
      throw SceneError(sourceName, locate(text, sax.byte()), "invalid JSON: " + syntaxDetail(sax.detail()));
    case SceneSax::Problem::NumberRange:
      throw SceneError(
          sourceName, locate(text, sax.byte()),
          "numbers must be finite doubles (about ±1.8e308 at most) (got " + terminalSafe(sax.detail()) + ")");
    case SceneSax::Problem::TooSmall:
      throw SceneError(
          sourceName, locate(text, sax.byte()),
          "numbers must be 0 or at least about 4.9e-324 in magnitude, the smallest double (got " +
              terminalSafe(sax.detail()) + ", which would silently become 0)");
    case SceneSax::Problem::TooDeep:
      throw SceneError(sourceName, "(top level)",
                       "nested more than " + std::to_string(kMaxJsonDepth) + " levels deep");
    case SceneSax::Problem::Duplicate:
      throw SceneError(sourceName, sax.detail(), "key appears twice in the same object (each key once)");
  }
  return readScene(Reader(sourceName), sax.document());
}

Scene loadSceneFile(const std::string& path) {
  // Not a regular file (a FIFO, a device, a socket): refused before it is opened, so Open in the
  // viewer or --scene never blocks (README, "Robustness rules").
  std::string text;
  try {
    text = readRegularFile(path, kMaxSceneFileBytes, "is larger than 1 MiB, the most a scene file may be");
  } catch (const FileInputError& e) {
    if (e.kind() == FileInputError::Kind::Directory)
      throw SceneError(path, "(file)", "is a directory, not a scene file");
    throw SceneError(path, "(file)", e.what());
  }
  return parseScene(text, path);
}

std::string sceneToJson(const Scene& s) {
  std::ostringstream o;
  auto colour = [](const Colour& c) {
    return "[" + formatNumber(c.x) + ", " + formatNumber(c.y) + ", " + formatNumber(c.z) + "]";
  };
  auto quoted = [](const char* text) { return json(text).dump(); };
  o << "{\n"
    << "  \"format\": \"eggshade-scene\",\n"
    << "  \"version\": 1,\n"
    << "  \"shading\": " << quoted(toString(s.shading)) << ",\n"
    << "  \"specular\": " << quoted(toString(s.specularModel)) << ",\n"
    << "  \"srgb\": " << (s.srgb ? "true" : "false") << ",\n"
    << "  \"egg\": { \"subdivisions\": " << s.subdivisions << " },\n"
    << "  \"material\": {\n"
    << "    \"ambient\": " << colour(s.material.ambient) << ",\n"
    << "    \"diffuse\": " << colour(s.material.diffuse) << ",\n"
    << "    \"specular\": " << colour(s.material.specular) << ",\n"
    << "    \"emission\": " << colour(s.material.emission) << ",\n"
    << "    \"shininess\": " << formatNumber(s.material.shininess) << "\n"
    << "  },\n"
    << "  \"ambient\": " << colour(s.globalAmbient) << ",\n"
    << "  \"lights\": [";
  for (std::size_t i = 0; i < s.lights.size(); ++i) {
    const Light& l = s.lights[i];
    o << (i ? ",\n" : "\n") << "    {\n"
      << "      \"enabled\": " << (l.enabled ? "true" : "false") << ",\n"
      << "      \"ambient\": " << colour(l.ambient) << ",\n"
      << "      \"diffuse\": " << colour(l.diffuse) << ",\n"
      << "      \"specular\": " << colour(l.specular) << ",\n"
      << "      \"azimuth\": " << formatNumber(l.azimuth) << ",\n"
      << "      \"elevation\": " << formatNumber(l.elevation) << ",\n"
      << "      \"distance\": " << formatNumber(l.distance) << ",\n"
      << "      \"attenuation\": { \"constant\": " << formatNumber(l.attenuation.constant)
      << ", \"linear\": " << formatNumber(l.attenuation.linear)
      << ", \"quadratic\": " << formatNumber(l.attenuation.quadratic) << " }\n"
      << "    }";
  }
  o << (s.lights.empty() ? "],\n" : "\n  ],\n")
    << "  \"camera\": { \"azimuth\": " << formatNumber(s.camera.azimuth)
    << ", \"elevation\": " << formatNumber(s.camera.elevation)
    << ", \"distance\": " << formatNumber(s.camera.distance) << ", \"fov\": " << formatNumber(s.camera.fov)
    << " },\n"
    << "  \"background\": " << colour(s.background) << "\n"
    << "}\n";
  return o.str();
}

void saveSceneFile(const std::string& path, const Scene& scene) {
  writeFileAtomically(path, sceneToJson(scene));
}

}  // namespace eggshade
