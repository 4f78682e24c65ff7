// libFuzzer target: any bytes through the scene parser and validator must either be rejected
// with a SceneError or give a scene that survives a save → parse round trip unchanged.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/scene_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace eggshade;
  const std::string text(reinterpret_cast<const char*>(data), size);
  Scene scene;
  try {
    scene = parseScene(text, "fuzz.json");
  } catch (const SceneError&) {
    return 0;  // rejected with a message: fine
  }
  const std::string saved = sceneToJson(scene);
  Scene again;
  try {
    again = parseScene(saved, "saved.json");
  } catch (const SceneError& e) {
    std::fprintf(stderr, "a saved scene does not load back: %s\n%s\n", e.what(), saved.c_str());
    std::abort();
  }
  if (again != scene || sceneToJson(again) != saved) {
    std::fprintf(stderr, "round trip changed the scene:\n%s\n", saved.c_str());
    std::abort();
  }
  return 0;
}
