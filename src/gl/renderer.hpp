// Draws a frame plan into a target it is given (a window's default framebuffer or an FBO). GL
// only: it never touches the window system. It keeps no modes between frames: what a frame shows
// is all in its FramePlan.
#pragma once

#include <array>
#include <cstddef>
#include <deque>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/difference.hpp"
#include "core/egg.hpp"
#include "core/frame_plan.hpp"
#include "gl/lighting_uniforms.hpp"
#include "gl/lighting_variant.hpp"
#include "gl/mesh_buffers.hpp"
#include "gl/offscreen_target.hpp"
#include "gl/pass_state.hpp"
#include "gl/program.hpp"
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

  // Reads the library's files again and recompiles the programs of the last few combinations
  // drawn (and the default ones); the others are dropped and built again when needed. On failure
  // everything stays as it was, the last good sources included, and the compiler's log is
  // returned; on success an empty string.
  std::string reloadShaders();
  // ShaderFallback::Embedded: the log of a combination that did not compile from disk and is
  // drawn from the embedded sources instead; returned once, then an empty string.
  std::string takeFallbackLog() { return std::exchange(fallbackLog_, {}); }

  // Clears every region of `plan` to its background and draws the egg there with the meshes of
  // its looks (taken from `meshes`, uploaded when not on the GPU yet). A reference region's image
  // is drawn once for its inputs and then copied; a difference region's heat map likewise.
  void draw(const FramePlan& plan, EggMeshCache& meshes, const FrameTarget& target);
  // The numbers of the difference region last drawn (empty when none was).
  const std::optional<DifferenceStats>& differenceStats() const { return differenceStats_; }
  // Returns once the GL has finished everything asked of it (a benchmark's frame ends there).
  static void finish();
  const ShaderLibrary& library() const { return source_; }

 private:
  // Which program: the three shadings, and the debug views (which do no lighting).
  enum class Kind { Gouraud, Phong, Flat, Normals, Coverage };
  using ProgramKey = std::pair<Kind, LightingVariant>;
  // A program with its uniforms located.
  struct SurfaceProgram {
    explicit SurfaceProgram(Program built);
    Program program;
    GLint viewProjection, facet;
    LightingUniforms lighting;
  };
  using ProgramCache = std::map<ProgramKey, SurfaceProgram>;
  static SurfaceProgram build(const ShaderLibrary& library, const ProgramKey& key);
  // The four kinds with the default scene's variant: what a --shaders directory is checked with.
  static std::vector<ProgramKey> defaultKeys();
  const SurfaceProgram& program(const ProgramKey& key);

  // The egg of `look` with `surface` in `region`, through the pass `state`.
  void drawEgg(const FramePlan& plan, const ViewRegion& region, const EggLook& look, SurfaceView surface,
               EggMeshCache& meshes, const FrameTarget& target, const PassState& state);
  // An image kept from an earlier frame, pixel for pixel into the region's viewport.
  void drawImage(GLuint texture, bool topRowFirst, const ViewRegion& region, const FrameTarget& target);
  // What a kept image was made from: when it changes, the image is made again.
  struct KeptImage {
    ViewRegion region;  // with its viewport at (0, 0)
    LightingInputs lighting;
    Colour background{0};
    int samples = 0;
    std::optional<OffscreenTarget> target;  // where it was drawn
    Texture heatMap;                        // difference regions: the heat map
    DifferenceStats stats;
    bool sameInputs(const KeptImage& o) const;
    // What `region` of `plan` asks for (the region, lighting, background, samples; no image).
    static KeptImage wantedFor(const FramePlan& plan, const ViewRegion& region, int samples);
    void takeInputs(const KeptImage& wanted);  // once drawn for them
  };
  // The reference region's image, drawn again only when its inputs changed.
  GLuint referenceImage(KeptImage& kept, const FramePlan& plan, const ViewRegion& region,
                        EggMeshCache& meshes, int samples);
  // The difference region's heat map, likewise.
  GLuint differenceImage(KeptImage& kept, const FramePlan& plan, const ViewRegion& region,
                         EggMeshCache& meshes, int samples);
  MeshBuffers& buffersFor(const EggMesh& mesh);

  ShaderLibrary source_;    // the embedded sources or a directory, read again by reloadShaders()
  ShaderLibrary compiled_;  // the sources programs are built from: the last that compiled
  ShaderFallback fallback_;
  std::deque<ProgramKey> recent_;  // the last combinations drawn, newest first: what a reload checks
  std::size_t trianglesPerFlush_ = trianglesPerFlush();  // of the context current at construction
  ProgramCache programs_;
  std::string fallbackLog_;
  std::array<MeshBuffers, 2> buffers_;  // the scene's mesh and a reference's, on the GPU
  std::size_t lastBuffers_ = 0;         // the one used last (the other is replaced first)
  std::optional<Program> imageProgram_;
  GLint imageAt_ = -1, imageOrigin_ = -1, imageTopRowFirst_ = -1;
  VertexArray emptyArray_;         // core profile draws need a vertex array, even with no attributes
  std::array<KeptImage, 2> kept_;  // per region index: the layouts have at most two regions
  std::optional<DifferenceStats> differenceStats_;
};

// GL_RENDERER and GL_VERSION of the current context, for reports.
std::string glRendererString();
std::string glVersionString();

}  // namespace eggshade
