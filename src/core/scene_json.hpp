// Scene files (docs/scene-files.md): strict parsing and validation with precise messages, and writing.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

#include "core/scene.hpp"

namespace eggshade {

// A user's mistake in a scene: what() is "FILE: FIELD: WHAT IS ALLOWED (got …)", one line.
class SceneError : public std::runtime_error {
 public:
  SceneError(std::string source, std::string field, std::string detail);
  const std::string& source() const { return source_; }
  const std::string& field() const { return field_; }  // JSON path such as lights[1].distance
  const std::string& detail() const { return detail_; }

 private:
  std::string source_, field_, detail_;
};

inline constexpr std::size_t kMaxSceneFileBytes = 1 << 20;  // 1 MiB: scenes are a few KiB
inline constexpr int kMaxJsonDepth = 16;                    // the format nests 3 deep

// Parses and validates `text`; `sourceName` names it in errors. Throws SceneError.
Scene parseScene(std::string_view text, const std::string& sourceName);
// Reads and parses a file. Throws SceneError (unreadable, too large, invalid).
Scene loadSceneFile(const std::string& path);
// The scene as a scene file: every field written, numbers in shortest round-trip form, so that
// parseScene(sceneToJson(s)) == s.
std::string sceneToJson(const Scene& scene);
// Only what differs from `base` (the built-in default scene, or a lesson's), as compact JSON (no
// spaces; a light as its changes from the base's light i, or default light i mod 2 where the base
// has none): expandSceneJson() with the same base makes it whole again. A link's form; with the
// default scene as the base, parseScene() reads it as it is.
std::string compactSceneJson(const Scene& scene, const Scene& base = defaultScene());
// `compact` put over `base`, as a whole scene file's JSON for parseScene(); `compact` as it is where
// it is not changes of that shape (not JSON, not an object, lights not a list of objects), for
// parseScene() to say what is wrong.
std::string expandSceneJson(std::string_view compact, const Scene& base);
// Writes atomically (see atomic_file.hpp). Throws std::runtime_error naming the file.
void saveSceneFile(const std::string& path, const Scene& scene);

}  // namespace eggshade
