// `eggshade view` in a build without GLFW or Dear ImGui: says what is missing.
#include "app/commands/commands.hpp"
#include "app/state/errors.hpp"

namespace eggshade {

int runView(const Invocation&) {
  reportError(
      "this eggshade was built without the viewer (it needs libglfw3-dev and libimgui-dev: run "
      "`make deps`, then `make build`); `eggshade render` works headless");
  return 1;
}

}  // namespace eggshade
