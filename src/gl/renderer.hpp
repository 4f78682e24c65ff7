// Draws a Scene into a target it is given (a window's default framebuffer or an FBO). GL only:
// it never touches the window system.
#pragma once

#include <cstddef>
#include <deque>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "core/egg.hpp"
#include "core/scene.hpp"
#include "gl/lighting_variant.hpp"
#include "gl/mesh_buffers.hpp"
#include "gl/program.hpp"
#include "gl/shader_library.hpp"

namespace eggshade {

struct FrameTarget {
  GLuint framebuffer = 0;  // 0: the default framebuffer
  int width = 0, height = 0;
};

// A rectangle of the target in GL's convention (pixels, origin at the bottom-left).
struct PixelRect {
  int x = 0, y = 0, width = 0, height = 0;
};

// Which parts of the equation are drawn (CONTRACT 2, --terms): ambient includes emission and the
// global ambient term.
enum TermMask : int { kAmbientTerm = 1, kDiffuseTerm = 2, kSpecularTerm = 4, kAllTerms = 7 };

// What the egg's pixels show: the lit colour, or (a viewer's debug view) the shading normal as a
// colour, RGB = N·0.5+0.5 (the interpolated normal; the facet's for Flat).
enum class SurfaceView { Lit, Normals };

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

  // Reads the library's files again and recompiles the programs of the last few combinations
  // drawn (and the default ones); the others are dropped and built again when needed. On failure
  // everything stays as it was, the last good sources included, and the compiler's log is
  // returned; on success an empty string.
  std::string reloadShaders();
  // ShaderFallback::Embedded: the log of a combination that did not compile from disk and is
  // drawn from the embedded sources instead; returned once, then an empty string.
  std::string takeFallbackLog() { return std::exchange(fallbackLog_, {}); }

  void render(const Scene& scene, const FrameTarget& target);
  // Draws the egg with `shading` inside `region` only (scissored), after clearing that region:
  // the split comparison view calls this twice with the same scene.
  void renderRegion(const Scene& scene, const FrameTarget& target, Shading shading, PixelRect region);

  void setTermMask(int mask) { termMask_ = mask; }
  void setSurfaceView(SurfaceView view) { surfaceView_ = view; }
  // Regenerates and uploads the mesh when the scene's subdivisions differ from the current one.
  void prepareMesh(int subdivisions);
  const EggMesh& mesh() const { return mesh_; }
  std::size_t triangleCount() const { return mesh_.triangleCount(); }
  const ShaderLibrary& library() const { return source_; }

 private:
  // Which program: the three shadings, and the normals view (Shading::Flat's facet normals or
  // the interpolated ones; its variant is always the default one: it does no lighting).
  enum class Kind { Gouraud, Phong, Flat, Normals };
  using ProgramKey = std::pair<Kind, LightingVariant>;
  using ProgramCache = std::map<ProgramKey, Program>;
  static Program build(const ShaderLibrary& library, const ProgramKey& key);
  // The four kinds with the default scene's variant: what a --shaders directory is checked with.
  static std::vector<ProgramKey> defaultKeys();
  const Program& program(const ProgramKey& key);
  void draw(const Scene& scene, const FrameTarget& target, Shading shading);

  ShaderLibrary source_;    // the embedded sources or a directory, read again by reloadShaders()
  ShaderLibrary compiled_;  // the sources programs are built from: the last that compiled
  ShaderFallback fallback_;
  std::deque<ProgramKey> recent_;  // the last combinations drawn, newest first: what a reload checks
  std::size_t trianglesPerFlush_ = trianglesPerFlush();  // of the context current at construction
  ProgramCache programs_;
  std::string fallbackLog_;
  EggMesh mesh_;
  MeshBuffers buffers_;
  int termMask_ = kAllTerms;
  SurfaceView surfaceView_ = SurfaceView::Lit;
};

// Sets the uniforms of shaders/lighting.glsl on `program` (in use) from the scene.
void setLightingUniforms(const Program& program, const Scene& scene, const glm::dvec3& eye, int termMask);

// GL_RENDERER and GL_VERSION of the current context, for reports.
std::string glRendererString();
std::string glVersionString();

}  // namespace eggshade
