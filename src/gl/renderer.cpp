// Uniforms from the scene, the matching program, depth test and back-face culling, one draw.
#include "gl/renderer.hpp"

#include <algorithm>
#include <stdexcept>
#include <cassert>
#include <string>

#include "core/camera.hpp"

namespace eggshade {

void setLightingUniforms(const Program& program, const Scene& scene, const glm::dvec3& eye, int termMask) {
  program.set("u_eye", glm::vec3(eye));
  const Material& m = scene.material;
  program.set("u_material.ambient", glm::vec3(m.ambient));
  program.set("u_material.diffuse", glm::vec3(m.diffuse));
  program.set("u_material.specular", glm::vec3(m.specular));
  program.set("u_material.emission", glm::vec3(m.emission));
  program.set("u_material.shininess", float(m.shininess));
  program.set("u_sceneAmbient", glm::vec3(scene.ambient));
  // The shipped lighting.glsl takes these four as #defines (LightingVariant); they are still set
  // for a --shaders directory whose lighting.glsl predates that and reads them as uniforms.
  program.set("u_specularModel", scene.specular == SpecularModel::Blinn ? 0 : 1);
  program.set("u_srgb", scene.srgb ? 1 : 0);
  program.set("u_termMask", termMask);
  int count = 0;
  for (const Light& light : scene.lights) {
    if (!light.enabled) continue;
    const std::string prefix = "u_lights[" + std::to_string(count++) + "].";
    program.set((prefix + "position").c_str(), glm::vec3(lightPosition(light)));
    program.set((prefix + "ambient").c_str(), glm::vec3(light.ambient));
    program.set((prefix + "diffuse").c_str(), glm::vec3(light.diffuse));
    program.set((prefix + "specular").c_str(), glm::vec3(light.specular));
    program.set((prefix + "attenuation").c_str(),
                glm::vec3(light.attenuation.constant, light.attenuation.linear, light.attenuation.quadratic));
  }
  program.set("u_lightCount", count);
}

namespace {

const char* fragmentFile(int kind) {
  static const char* const files[] = {"gouraud.frag", "phong.frag", "flat.frag", "normals.frag"};
  return files[kind];
}

// The variant the default scene draws with: what a --shaders directory is checked against.
LightingVariant defaultVariant() { return lightingVariant(defaultScene(), kAllTerms); }

}  // namespace

Program Renderer::build(const ShaderLibrary& library, const ProgramKey& key) {
  const auto [kind, variant] = key;
  const int k = static_cast<int>(kind);
  const char* vertex = kind == Kind::Gouraud ? "gouraud.vert" : "phong.vert";
  // A --shaders directory copied before the normals view existed lacks normals.frag: that
  // debug view then uses the embedded copy rather than making the lesson's shaders unusable.
  const bool ownFile = kind != Kind::Normals || library.has(fragmentFile(k));
  const std::string label = std::string(fragmentFile(k)) + " program (" +
                            (kind == Kind::Normals ? "no lighting" : variant.describe()) + ")";
  try {
    return Program(ownFile ? library : ShaderLibrary(), vertex, fragmentFile(k), label, variant.defines());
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

const Program& Renderer::program(const ProgramKey& key) {
  constexpr std::size_t kRecent = 4;  // the split view draws two; a few more for switching back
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

void Renderer::prepareMesh(int subdivisions) {
  if (buffers_.subdivisions() == subdivisions) return;
  buildEggMesh(subdivisions, mesh_);
  buffers_.upload(mesh_);
}

void Renderer::render(const Scene& scene, const FrameTarget& target) {
  renderRegion(scene, target, scene.shading, {0, 0, target.width, target.height});
}

void Renderer::renderRegion(const Scene& scene, const FrameTarget& target, Shading shading,
                            PixelRect region) {
  assert(target.width > 0 && target.height > 0);
  glBindFramebuffer(GL_FRAMEBUFFER, target.framebuffer);
  glViewport(0, 0, target.width, target.height);
  glEnable(GL_SCISSOR_TEST);
  glScissor(region.x, region.y, region.width, region.height);
  glClearColor(float(scene.background.x), float(scene.background.y), float(scene.background.z), 1.0f);
  glClearDepth(1.0);
  glDepthMask(GL_TRUE);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  draw(scene, target, shading);
  glDisable(GL_SCISSOR_TEST);
}

void Renderer::draw(const Scene& scene, const FrameTarget& target, Shading shading) {
  prepareMesh(scene.subdivisions);
  const ViewProjection vp = viewProjection(scene.camera, target.width, target.height);
  const Kind kind = surfaceView_ == SurfaceView::Normals ? Kind::Normals
                    : shading == Shading::Gouraud        ? Kind::Gouraud
                    : shading == Shading::Phong          ? Kind::Phong
                                                         : Kind::Flat;
  const Program& program =
      this->program({kind, kind == Kind::Normals ? LightingVariant{} : lightingVariant(scene, termMask_)});
  program.use();
  program.set("u_viewProjection", glm::mat4(vp.projection * vp.view));
  if (surfaceView_ == SurfaceView::Normals)
    program.set("u_facet", shading == Shading::Flat ? 1 : 0);
  else
    setLightingUniforms(program, scene, vp.eye, termMask_);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glFrontFace(GL_CCW);
  buffers_.draw(trianglesPerFlush_);
  glUseProgram(0);
}

std::string glRendererString() {
  const GLubyte* s = glGetString(GL_RENDERER);
  return s ? reinterpret_cast<const char*>(s) : "unknown";
}
std::string glVersionString() {
  const GLubyte* s = glGetString(GL_VERSION);
  return s ? reinterpret_cast<const char*>(s) : "unknown";
}

}  // namespace eggshade
