// The renderer's own state between frames (gl/renderer.hpp's Impl): shared by renderer.cpp, which
// draws, and renderer_programs.cpp, which builds and keeps the programs. Inside gl/ only.
#pragma once

#include <array>
#include <cstddef>
#include <deque>
#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "core/equation.hpp"
#include "gl/gl.hpp"
#include "gl/lighting_uniforms.hpp"
#include "gl/lighting_variant.hpp"
#include "gl/mesh_buffers.hpp"
#include "gl/offscreen_target.hpp"
#include "gl/pass_state.hpp"
#include "gl/program.hpp"
#include "gl/renderer.hpp"

namespace eggshade {

// Everything the renderer keeps between frames; its members are the renderer's own, so they are
// all public to it.
class Renderer::Impl {
 public:
  Impl(ShaderLibrary library, ShaderFallback fallback);
  std::string reloadShaders();
  void draw(const FramePlan& plan, EggMeshCache& meshes, const FrameTarget& target);

  // Which program: the four shadings, and the debug views (which do no lighting).
  enum class Kind { Gouraud, Phong, Flat, Analytic, Normals, Coverage };
  static bool isLit(Kind kind) { return kind != Kind::Normals && kind != Kind::Coverage; }
  static const char* fragmentFile(Kind kind);  // its fragment stage's file
  // The kind, the variant, and whether it is lit with the scene's own equation (ownSource_).
  using ProgramKey = std::tuple<Kind, LightingVariant, bool>;
  // A program with its uniforms located.
  struct SurfaceProgram {
    SurfaceProgram(Program built, const std::vector<EquationParameter>& parameters);
    Program program;
    GLint viewProjection, facet, analytic;
    LightingUniforms lighting;
    std::vector<GLint> parameters;  // the own equation's, in ownParameters_'s order
  };
  using ProgramCache = std::map<ProgramKey, SurfaceProgram>;
  // Throws std::runtime_error naming the program; GlslCompileError's log is kept in `log`.
  // `library` holds the own equation's text for an own key, whose `parameters` are located.
  static SurfaceProgram build(const ShaderLibrary& library, const ProgramKey& key,
                              const std::vector<EquationParameter>& parameters = {});
  // The library an own key's programs are built from: compiled_ with ownSource_ as equation.glsl.
  ShaderLibrary ownLibrary(const ShaderLibrary& base) const;
  // The four kinds with the default scene's variant: what a --shaders directory is checked with.
  static std::vector<ProgramKey> defaultKeys();
  const SurfaceProgram& program(const ProgramKey& key);
  // Makes `source` the own equation the programs are built with, dropping those of another.
  void useEquation(const std::string& source);
  std::vector<EquationProblem> compileEquation(const std::string& source, const LightingInputs& lighting);

  // The egg of `look` with `surface` in `region`, through the pass `state`.
  void drawEgg(const FramePlan& plan, const ViewRegion& region, const EggLook& look, SurfaceView surface,
               EggMeshCache& meshes, const FrameTarget& target, const PassState& state);
  // An image kept from an earlier frame, pixel for pixel into the region's viewport.
  void drawImage(GLuint texture, bool topRowFirst, const ViewRegion& region, const FrameTarget& target);
  // What a kept image was made from: when it changes, the image is made again.
  struct KeptImage {
    ViewRegion region;  // with its viewport at (0, 0)
    LightingInputs lighting;
    UserEquation equation;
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
  // The scene's own equation the own programs are built from (equation.glsl's text in their
  // library), and the parameters it declares.
  std::string ownSource_;
  std::vector<EquationParameter> ownParameters_;
  bool ownBroken_ = false;         // ownSource_ did not compile: the shipped equation draws instead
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

}  // namespace eggshade
