// What every headless command shares (commands.cpp, animation_command.cpp): the scene the options
// ask for, the EGL context with the renderer and an offscreen target, and the one-line errors.
#pragma once

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/cli/cli.hpp"
#include "app/state/errors.hpp"
#include "core/frame_plan.hpp"
#include "core/scene_json.hpp"
#include "gl/debug.hpp"
#include "gl/loader.hpp"
#include "gl/offscreen_target.hpp"
#include "gl/renderer.hpp"
#include "platform/egl_context.hpp"

namespace eggshade {

inline Scene loadScene(const CommonOptions& options) {
  Scene scene = options.scenePath ? loadSceneFile(*options.scenePath) : defaultScene();
  applyOverrides(options, scene);
  applyEquationOption(options, scene);
  return scene;
}

// Everything a headless command needs; members are destroyed in reverse order, so every GL
// object goes before the context.
class HeadlessSession {
 public:
  explicit HeadlessSession(const CommonOptions& options)
      : options_(options), context_(HeadlessOptions{glDebugRequested(), false}) {
    if (!loadGlFunctions(&HeadlessContext::getProcAddress))
      throw std::runtime_error("the headless EGL context does not provide OpenGL 3.3 core");
    messenger_.emplace(glDebugRequested());
    const FramebufferLimits limits = queryFramebufferLimits();
    const int samples = options.samples.value_or(std::min(kDefaultSamples, std::max(limits.maxSamples, 1)));
    renderer_.emplace(options.shaderDirectory ? ShaderLibrary(*options.shaderDirectory) : ShaderLibrary());
    target_.emplace(options.width, options.height, samples);
  }

  // The frame the command line asks for: the whole image, with --terms and the comparison's
  // --layout, --left, --right and --diff-gain.
  FramePlan plan(const Scene& scene) const {
    FrameOptions frame;
    frame.comparison = options_.comparison;
    return planFrame(scene, frame, options_.width, options_.height);
  }
  // The scene's own equation compiled before anything is drawn with it: its errors are the
  // command's one line, at their line of the file they came from (--equation or the scene's).
  void compileEquation(const Scene& scene) {
    if (scene.equation.empty()) return;
    const std::vector<EquationProblem> problems =
        renderer_->compileEquation(scene.equation.source, plan(scene).lighting);
    if (problems.empty()) return;
    const std::string origin =
        options_.equationPath ? *options_.equationPath : options_.scenePath.value_or("scene") + " (equation)";
    throw std::runtime_error(describeIn(origin, problems.front()) + " (GLSL, docs/equation.md)");
  }
  EggMeshCache& meshes() { return meshes_; }
  void draw(const FramePlan& plan) { renderer_->draw(plan, meshes_, target_->target()); }
  Renderer& renderer() { return *renderer_; }
  int samples() const { return target_->target().samples; }
  OffscreenTarget& target() { return *target_; }
  // Throws when GL reported an error (glGetError, or KHR_debug where the driver has it), debug
  // context or not: a command whose GL calls failed must not report success (docs/robustness.md,
  // "Robustness rules").
  void checkGl(const char* where) {
    messenger_->checkErrors(where);
    const std::vector<std::string> errors = messenger_->takeErrors();
    if (!errors.empty()) throw std::runtime_error("GL error: " + errors.front());
  }

 private:
  const CommonOptions& options_;
  HeadlessContext context_;
  std::optional<GlDebugMessenger> messenger_;
  EggMeshCache meshes_;
  std::optional<Renderer> renderer_;
  std::optional<OffscreenTarget> target_;
};

// Runs `body`, turning the user-facing failures into one error line and exit 1.
template <typename F>
int guarded(F body) {
  try {
    return body();
  } catch (const std::exception& e) {
    reportError(e.what());
    return 1;
  }
}

}  // namespace eggshade
