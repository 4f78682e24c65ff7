// The scene file's JSON syntax (docs/scene-files.md): the text to a document in linear time,
// with the problems a document cannot show afterwards found while parsing.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace eggshade {

// The document of a scene file's text, or a SceneError (core/scene_json.hpp) naming `sourceName`
// and where in the text: a syntax error, a NUL byte, a number beyond a double's range either way,
// a duplicate key, nesting deeper than kMaxJsonDepth. The values are checked by parseScene.
nlohmann::json parseSceneDocument(std::string_view text, const std::string& sourceName);

// "lights[1].attenuation" + "linear": a field's path in messages. The key is the user's text (an
// unknown key is quoted as it was typed): escaped and bounded.
std::string fieldPath(const std::string& path, const std::string& key);

}  // namespace eggshade
