// Draws a frame plan into a target it is given (a window's default framebuffer or an FBO). GL
// only: it never touches the window system. It keeps no modes between frames: what a frame shows
// is all in its FramePlan. Free of GL headers (its GL objects are behind a pointer to its
// implementation), so that the app can hold and call it without seeing GL.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/difference.hpp"
#include "core/egg.hpp"
#include "core/equation.hpp"
#include "core/frame_plan.hpp"
#include "gl/frame_target.hpp"
#include "gl/shader_library.hpp"

namespace eggshade {

// What to do when a combination first needed later does not compile from a --shaders directory:
// fail (render, bench, probe: an image from other shaders than asked would be a lie), or draw
// it from the embedded sources and hand over the log (the viewer, which must go on).
enum class ShaderFallback { Fail, Embedded };

class Renderer {
 public:
  // Programs are compiled when a frame first needs them (one per shading and LightingVariant,
  // kept for the next time). Sources read from disk (--shaders) are compiled here at once, with
  // the default scene's variant, so that a broken file is reported before anything is drawn:
  // throws std::runtime_error with the compiler log.
  explicit Renderer(ShaderLibrary library = {}, ShaderFallback fallback = ShaderFallback::Fail);
  ~Renderer();  // needs the GL context it was made in, still current
  Renderer(Renderer&&) noexcept;
  Renderer& operator=(Renderer&&) noexcept;

  // Reads the library's files again and recompiles the programs of the last few combinations
  // drawn (and the default ones); the others are dropped and built again when needed. On failure
  // everything stays as it was, the last good sources included, and the compiler's log is
  // returned; on success an empty string.
  std::string reloadShaders();
  // Compiles `source` as the scene's own equation (docs/equation.md) into every lit shading at
  // once, for the variant `lighting` needs, after core/equation.hpp's checks. On success the
  // programs are kept for the frames that draw it and nothing is returned; on failure the
  // problems, at their lines of `source` where the compiler says so, and the programs that drew
  // before stay. A frame drawing an equation not compiled here compiles it then (ShaderFallback
  // decides what a failure does: the shipped equation draws in the viewer, with the log).
  std::vector<EquationProblem> compileEquation(const std::string& source, const LightingInputs& lighting);
  // ShaderFallback::Embedded: the log of a combination that did not compile from disk and is
  // drawn from the embedded sources instead; returned once, then an empty string.
  std::string takeFallbackLog();

  // Clears every region of `plan` to its background and draws the egg there with the meshes of
  // its looks (taken from `meshes`, uploaded when not on the GPU yet). A reference region's image
  // is drawn once for its inputs and then copied; a difference region's heat map likewise.
  void draw(const FramePlan& plan, EggMeshCache& meshes, const FrameTarget& target);
  // The numbers of the difference region last drawn (empty when none was).
  const std::optional<DifferenceStats>& differenceStats() const;
  // Returns once the GL has finished everything asked of it (a benchmark's frame ends there).
  static void finish();
  // Returns once what was drawn into `target` is there, by reading one of its pixels back: where
  // glFinish returns before the work is done (WebGL's, before the browser's GPU process has drawn),
  // this still waits. The page's timed frames end here (app/web_main.cpp).
  static void finishByReadBack(const FrameTarget& target);
  const ShaderLibrary& library() const;

 private:
  // The programs, the meshes on the GPU and the kept images: GL objects the app never sees
  // (gl/renderer.cpp). Made once with the renderer; nothing is allocated per frame for it.
  class Impl;
  std::unique_ptr<Impl> impl_;
};

// GL_RENDERER and GL_VERSION of the current context, for reports.
std::string glRendererString();
std::string glVersionString();

}  // namespace eggshade
