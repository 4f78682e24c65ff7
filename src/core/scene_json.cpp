// Strict scene-file reader: every key known, every type and range checked, nothing clamped.
#include "core/scene_json.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <sstream>
#include <utility>
#include <vector>

#include "core/atomic_file.hpp"
#include "core/egg.hpp"
#include "core/equation.hpp"
#include "core/file_input.hpp"
#include "core/scene_json_syntax.hpp"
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

  static std::string join(const std::string& path, const std::string& key) { return fieldPath(path, key); }

  double number(const json& value, const std::string& path, const NumberRule& rule) const {
    if (!value.is_number() || !rule.allows(value.get<double>()))
      fail(path, mustBe(rule.allowed, describe(value)));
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
  optional(j, path, "shininess",
           [&](const json& v, const std::string& p) { m.shininess = r.number(v, p, rules::kShininess); });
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
  optional(j, path, "elevation", [&](const json& v, const std::string& p) {
    l.elevation = r.number(v, p, rules::kLightElevation);
  });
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
  if (!isValidAttenuation(l.attenuation))
    r.fail(Reader::join(path, "attenuation"), rules::kAttenuationNotAllZero);
}

void readCamera(const Reader& r, const json& j, const std::string& path, Camera& c) {
  r.requireObject(j, path, {"azimuth", "elevation", "distance", "fov"});
  optional(j, path, "azimuth",
           [&](const json& v, const std::string& p) { c.azimuth = r.number(v, p, rules::kAngle); });
  optional(j, path, "elevation", [&](const json& v, const std::string& p) {
    c.elevation = r.number(v, p, rules::kCameraElevation);
  });
  optional(j, path, "distance",
           [&](const json& v, const std::string& p) { c.distance = r.number(v, p, rules::kCameraDistance); });
  optional(j, path, "fov", [&](const json& v, const std::string& p) { c.fov = r.number(v, p, rules::kFov); });
}

// "equation": {"source": GLSL, "parameters": {name: value}}; the source checked as the panel and
// --equation check it (core/equation.hpp), each value within its slider's range. Whether it
// compiles is the renderer's to say, when it draws (docs/equation.md).
UserEquation readEquation(const Reader& r, const json& j, const std::string& path) {
  r.requireObject(j, path, {"source", "parameters"});
  UserEquation equation;
  const std::string sourcePath = Reader::join(path, "source");
  if (!j.contains("source")) r.fail(sourcePath, "missing (the GLSL text of the equation's lightTerms())");
  equation.source = r.string(j.at("source"), sourcePath, "a string (the GLSL text of lightTerms())");
  const EquationCheck check = checkEquation(equation.source);
  if (!check.problems.empty()) r.fail(sourcePath, describe(check.problems.front()));
  optional(j, path, "parameters", [&](const json& values, const std::string& p) {
    if (!values.is_object())
      r.fail(p, mustBe("an object of the declared parameters' values", describe(values)));
    for (const auto& item : values.items()) {
      const std::string at = Reader::join(p, item.key());
      const EquationParameter* declared = nullptr;
      for (const EquationParameter& parameter : check.parameters)
        if (parameter.name == item.key()) declared = &parameter;
      if (!declared) {
        std::string names;
        for (const EquationParameter& parameter : check.parameters)
          names += (names.empty() ? "" : ", ") + parameter.name;
        r.fail(at, "the equation declares no such parameter (declared: " + (names.empty() ? "none" : names) +
                       ")");
      }
      const json& v = item.value();
      if (!v.is_number() || !(v.get<double>() >= declared->min && v.get<double>() <= declared->max))
        r.fail(at, mustBe("a number " + formatNumber(declared->min) + " to " + formatNumber(declared->max) +
                              " (its slider, line " + std::to_string(declared->line) + ")",
                          describe(v)));
      equation.values[item.key()] = v.get<double>();
    }
  });
  return equation;
}

Scene readScene(const Reader& r, const json& j) {
  Scene s = defaultScene();
  r.requireObject(j, "",
                  {"format", "version", "shading", "specular", "srgb", "egg", "material", "ambient", "lights",
                   "camera", "background", "equation"});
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
    if (!parseSpecularModel(r.string(v, p, allowed), s.specularModel))
      r.fail(p, mustBe(allowed, describe(v)));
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
      r.fail(p, mustBe(rules::kLightsAllowed,
                       v.is_array() ? std::to_string(v.size()) + " lights" : describe(v)));
    s.lights.clear();
    for (std::size_t i = 0; i < v.size(); ++i) {
      Light light = defaultLight(static_cast<int>(i));
      readLight(r, v[i], p + "[" + std::to_string(i) + "]", light);
      s.lights.push_back(light);
    }
  });
  optional(j, "", "camera", [&](const json& v, const std::string& p) { readCamera(r, v, p, s.camera); });
  optional(j, "", "background", [&](const json& v, const std::string& p) { s.background = r.colour(v, p); });
  optional(j, "", "equation",
           [&](const json& v, const std::string& p) { s.equation = readEquation(r, v, p); });
  return s;
}

}  // namespace

SceneError::SceneError(std::string source, std::string field, std::string detail)
    // The file name is the user's text; the field and the detail quote only escaped pieces.
    : std::runtime_error(terminalSafe(source, kQuotedPathBytes) + ": " + field + ": " + detail),
      source_(std::move(source)),
      field_(std::move(field)),
      detail_(std::move(detail)) {}

Scene parseScene(std::string_view text, const std::string& sourceName) {
  return readScene(Reader(sourceName), parseSceneDocument(text, sourceName));
}

Scene loadSceneFile(const std::string& path) {
  // Not a regular file (a FIFO, a device, a socket): refused before it is opened, so Open in the
  // viewer or --scene never blocks (docs/robustness.md).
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
    << "  \"background\": " << colour(s.background);
  if (!s.equation.empty()) {
    // Text that is not UTF-8 (from a --equation file) is saved with U+FFFD in its place.
    o << ",\n  \"equation\": {\n    \"source\": "
      << json(s.equation.source).dump(-1, ' ', false, json::error_handler_t::replace);
    if (!s.equation.values.empty()) {
      o << ",\n    \"parameters\": {";
      const char* separator = " ";
      for (const auto& [name, value] : s.equation.values)
        o << std::exchange(separator, ", ") << json(name).dump() << ": " << formatNumber(value);
      o << " }";
    }
    o << "\n  }";
  }
  o << "\n}\n";
  return o.str();
}

void saveSceneFile(const std::string& path, const Scene& scene) {
  writeFileAtomically(path, sceneToJson(scene));
}

}  // namespace eggshade

namespace eggshade {
namespace {

// `value`'s members that differ from `base`'s: objects member by member, anything else whole.
nlohmann::ordered_json changedMembers(const nlohmann::ordered_json& value,
                                      const nlohmann::ordered_json& base) {
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  for (auto it = value.begin(); it != value.end(); ++it) {
    const auto before = base.find(it.key());
    if (before != base.end() && *before == it.value()) continue;
    if (it->is_object() && before != base.end() && before->is_object()) {
      nlohmann::ordered_json inner = changedMembers(*it, *before);
      if (!inner.empty()) out[it.key()] = std::move(inner);
    } else {
      out[it.key()] = *it;
    }
  }
  return out;
}

// Whole numbers written as integers ("64", not "64.0"): the same value, shorter.
void wholeNumbersAsIntegers(nlohmann::ordered_json& value) {
  if (value.is_structured()) {
    for (nlohmann::ordered_json& member : value) wholeNumbersAsIntegers(member);
  } else if (value.is_number_float()) {
    const double number = value.get<double>();
    if (std::abs(number) < 1e15 && number == std::floor(number)) value = static_cast<std::int64_t>(number);
  }
}

// Members of `patch` put over `target`'s: objects member by member, anything else replaced.
void mergeMembers(nlohmann::ordered_json& target, const nlohmann::ordered_json& patch) {
  for (auto it = patch.begin(); it != patch.end(); ++it) {
    auto at = target.find(it.key());
    if (at != target.end() && at->is_object() && it->is_object())
      mergeMembers(*at, *it);
    else
      target[it.key()] = *it;
  }
}

// Light i of `base`'s, or where it has none, default light i mod 2 (docs/scene-files.md).
const nlohmann::ordered_json& baseLight(const nlohmann::ordered_json& base,
                                        const nlohmann::ordered_json& defaults, std::size_t i) {
  return i < base["lights"].size() ? base["lights"][i] : defaults[i % defaults.size()];
}

}  // namespace

std::string compactSceneJson(const Scene& scene, const Scene& base) {
  using nlohmann::ordered_json;
  const ordered_json value = ordered_json::parse(sceneToJson(scene));
  const ordered_json before = ordered_json::parse(sceneToJson(base));
  const ordered_json defaults = ordered_json::parse(sceneToJson(defaultScene()))["lights"];
  assert(defaults.size() == 2);
  ordered_json out = changedMembers(value, before);
  // `lights`, when written, lists every light, each as its changes from the base's light i.
  if (out.contains("lights")) {
    ordered_json lights = ordered_json::array();
    for (std::size_t i = 0; i < value["lights"].size(); ++i)
      lights.push_back(changedMembers(value["lights"][i], baseLight(before, defaults, i)));
    out["lights"] = std::move(lights);
  }
  wholeNumbersAsIntegers(out);
  return out.dump();
}

std::string expandSceneJson(std::string_view compact, const Scene& base) {
  using nlohmann::ordered_json;
  const ordered_json patch = ordered_json::parse(compact, nullptr, false);
  // Not JSON, or not shaped as changes: as it is, for the scene parser to say what is wrong.
  if (patch.is_discarded() || !patch.is_object()) return std::string(compact);
  ordered_json full = ordered_json::parse(sceneToJson(base));
  const ordered_json defaults = ordered_json::parse(sceneToJson(defaultScene()))["lights"];
  for (auto it = patch.begin(); it != patch.end(); ++it) {
    if (it.key() != "lights") {
      mergeMembers(full, ordered_json{{it.key(), *it}});
      continue;
    }
    if (!it->is_array()) return std::string(compact);
    ordered_json lights = ordered_json::array();
    for (std::size_t i = 0; i < it->size(); ++i) {
      if (!(*it)[i].is_object()) return std::string(compact);
      ordered_json light = baseLight(full, defaults, i);
      mergeMembers(light, (*it)[i]);
      lights.push_back(std::move(light));
    }
    full["lights"] = std::move(lights);
  }
  return full.dump();
}

}  // namespace eggshade
