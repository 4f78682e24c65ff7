// Per region: clear, the matching program, its uniforms from the plan, one (chunked) draw.
#include "gl/renderer.hpp"

#include <algorithm>
#include <cassert>
#include <stdexcept>
#include <string>

namespace eggshade {
namespace {

const char* fragmentFile(int kind) {
  static const char* const files[] = {"gouraud.frag", "phong.frag", "flat.frag", "normals.frag"};
  return files[kind];
}

// The variant the default scene draws with: what a --shaders directory is checked against.
LightingVariant defaultVariant() { return lightingVariant(lightingInputs(defaultScene())); }

}  // namespace

Renderer::SurfaceProgram::SurfaceProgram(Program built)
    : program(std::move(built)),
      viewProjection(program.location("u_viewProjection")),
      facet(program.location("u_facet")),
      lighting(program) {
  program.checkEveryUniformIsSet();
}

Renderer::SurfaceProgram Renderer::build(const ShaderLibrary& library, const ProgramKey& key) {
  const auto [kind, variant] = key;
  const int k = static_cast<int>(kind);
  const char* vertex = kind == Kind::Gouraud ? "gouraud.vert" : "phong.vert";
  // A --shaders directory copied before the normals view existed lacks normals.frag: that
  // debug view then uses the embedded copy rather than making the lesson's shaders unusable.
  const bool ownFile = kind != Kind::Normals || library.has(fragmentFile(k));
  const std::string label = std::string(fragmentFile(k)) + " program (" +
                            (kind == Kind::Normals ? "no lighting" : variant.describe()) + ")";
  try {
    return SurfaceProgram(
        Program(ownFile ? library : ShaderLibrary(), vertex, fragmentFile(k), label, variant.defines()));
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string(e.what()) + "\n(compiled for " + label + ")");
  }
}

std::vector<Renderer::ProgramKey> Renderer::defaultKeys() {
  std::vector<ProgramKey> keys;
  for (Kind kind : {Kind::Gouraud, Kind::Phong, Kind::Flat, Kind::Normals})
    keys.emplace_back(kind, kind == Kind::Normals ? LightingVariant{} : defaultVariant());
  return keys;
}

Renderer::Renderer(ShaderLibrary library, ShaderFallback fallback)
    : source_(std::move(library)), compiled_(source_.snapshot()), fallback_(fallback) {
  if (!source_.fromDisk()) return;  // the embedded sources are checked by the tests
  for (const ProgramKey& key : defaultKeys()) programs_.emplace(key, build(compiled_, key));
}

std::string Renderer::reloadShaders() {
  try {
    const ShaderLibrary sources = source_.snapshot();
    ProgramCache rebuilt;
    for (const ProgramKey& key : defaultKeys()) rebuilt.emplace(key, build(sources, key));
    for (const ProgramKey& key : recent_)
      if (!rebuilt.count(key)) rebuilt.emplace(key, build(sources, key));
    compiled_ = sources;
    programs_ = std::move(rebuilt);
    return {};
  } catch (const std::exception& e) {
    return e.what();
  }
}

const Renderer::SurfaceProgram& Renderer::program(const ProgramKey& key) {
  constexpr std::size_t kRecent = 4;  // a wipe draws two; a few more for switching back
  const auto seen = std::find(recent_.begin(), recent_.end(), key);
  if (seen != recent_.begin()) {
    if (seen != recent_.end()) recent_.erase(seen);
    recent_.push_front(key);
    if (recent_.size() > kRecent) recent_.pop_back();
  }
  auto found = programs_.find(key);
  if (found != programs_.end()) return found->second;
  try {
    return programs_.emplace(key, build(compiled_, key)).first->second;
  } catch (const std::exception& e) {
    // The embedded sources always compile (the tests say so): only a directory gets here.
    if (!compiled_.fromDisk() || fallback_ == ShaderFallback::Fail) throw;
    fallbackLog_ = std::string(e.what()) + "\n(the embedded shaders draw this combination instead)";
    return programs_.emplace(key, build(ShaderLibrary(), key)).first->second;
  }
}

void Renderer::draw(const FramePlan& plan, const EggMesh& mesh, const FrameTarget& target) {
  assert(target.width == plan.width && target.height == plan.height);
  assert(mesh.subdivisions == plan.subdivisions);
  if (buffers_.subdivisions() != mesh.subdivisions) buffers_.upload(mesh);
  const LightingVariant variant = lightingVariant(plan.lighting);
  for (const ViewRegion& region : plan.regions) {
    if (region.scissor.width <= 0 || region.scissor.height <= 0) continue;
    applyPass(target, region.viewport, region.scissor, PassState{});
    clearPass(plan.background);
    const Kind kind = region.surface == SurfaceView::Normals ? Kind::Normals
                      : region.shading == Shading::Gouraud   ? Kind::Gouraud
                      : region.shading == Shading::Phong     ? Kind::Phong
                                                             : Kind::Flat;
    const SurfaceProgram& p = program({kind, kind == Kind::Normals ? LightingVariant{} : variant});
    p.program.use();
    const ViewProjection& vp = region.camera;
    setUniform(p.viewProjection, glm::mat4(vp.projection * vp.view));
    if (kind == Kind::Normals)
      setUniform(p.facet, region.shading == Shading::Flat ? 1 : 0);
    else
      p.lighting.set(plan.lighting, vp.eye);
    buffers_.draw(trianglesPerFlush_);
  }
}

void Renderer::finish() { glFinish(); }

std::string glRendererString() {
  const GLubyte* s = glGetString(GL_RENDERER);
  return s ? reinterpret_cast<const char*>(s) : "unknown";
}
std::string glVersionString() {
  const GLubyte* s = glGetString(GL_VERSION);
  return s ? reinterpret_cast<const char*>(s) : "unknown";
}

}  // namespace eggshade
