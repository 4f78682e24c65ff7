// Per region: clear, the matching program, its uniforms from the plan, one (chunked) draw.
#include "gl/renderer.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "gl/debug.hpp"
#include "gl/lighting_uniforms.hpp"
#include "gl/lighting_variant.hpp"
#include "gl/mesh_buffers.hpp"
#include "gl/offscreen_target.hpp"
#include "gl/pass_state.hpp"
#include "gl/program.hpp"

namespace eggshade {
namespace {

const char* fragmentFile(int kind) {
  static const char* const files[] = {"gouraud.frag",  "phong.frag",   "flat.frag",
                                      "analytic.frag", "normals.frag", "coverage.frag"};
  return files[kind];
}

// The background of a difference region: the heat of no difference.
Colour heatBackground() {
  const auto zero = heatColour(0);
  return Colour(zero[0], zero[1], zero[2]) / 255.0;
}

// The variant the default scene draws with: what a --shaders directory is checked against.
LightingVariant defaultVariant() { return lightingVariant(lightingInputs(defaultScene())); }

}  // namespace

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
  using ProgramKey = std::pair<Kind, LightingVariant>;
  // A program with its uniforms located.
  struct SurfaceProgram {
    explicit SurfaceProgram(Program built);
    Program program;
    GLint viewProjection, facet, analytic;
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

Renderer::Impl::SurfaceProgram::SurfaceProgram(Program built)
    : program(std::move(built)),
      viewProjection(program.location("u_viewProjection")),
      facet(program.location("u_facet")),
      analytic(program.location("u_analytic")),
      lighting(program) {
  program.checkEveryUniformIsSet();
}

Renderer::Impl::SurfaceProgram Renderer::Impl::build(const ShaderLibrary& library, const ProgramKey& key) {
  const auto [kind, variant] = key;
  const int k = static_cast<int>(kind);
  const char* vertex = kind == Kind::Gouraud ? "gouraud.vert" : "phong.vert";
  // A --shaders directory copied before a debug view or the analytic shading existed lacks its
  // file: that program then uses the embedded copy rather than making the lesson's shaders
  // unusable (docs/viewer.md "Teaching tools", the shader watch).
  const bool lit = isLit(kind);
  const bool ownFile = (lit && kind != Kind::Analytic) || library.has(fragmentFile(k));
  const std::string label =
      std::string(fragmentFile(k)) + " program (" + (lit ? variant.describe() : "no lighting") + ")";
  try {
    return SurfaceProgram(
        Program(ownFile ? library : library.embedded(), vertex, fragmentFile(k), label, variant.defines()));
  } catch (const std::exception& e) {
    // Which program failed belongs to the error's one line; only a compiler's own log follows it.
    const std::string what = e.what();
    const std::size_t firstLineEnd = std::min(what.find('\n'), what.size());
    throw std::runtime_error(what.substr(0, firstLineEnd) + " (compiled for " + label + ")" +
                             what.substr(firstLineEnd));
  }
}

std::vector<Renderer::Impl::ProgramKey> Renderer::Impl::defaultKeys() {
  std::vector<ProgramKey> keys;
  for (Kind kind : {Kind::Gouraud, Kind::Phong, Kind::Flat, Kind::Analytic, Kind::Normals})
    keys.emplace_back(kind, kind == Kind::Normals ? LightingVariant{} : defaultVariant());
  // Coverage is not checked here: it has no file of the lesson's to check.
  return keys;
}

Renderer::Impl::Impl(ShaderLibrary library, ShaderFallback fallback)
    : source_(std::move(library)), compiled_(source_.snapshot()), fallback_(fallback) {
  if (!source_.fromDisk()) return;  // the embedded sources are checked by the tests
  for (const ProgramKey& key : defaultKeys()) programs_.emplace(key, build(compiled_, key));
}

std::string Renderer::Impl::reloadShaders() {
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

const Renderer::Impl::SurfaceProgram& Renderer::Impl::program(const ProgramKey& key) {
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
    return programs_.emplace(key, build(compiled_.embedded(), key)).first->second;
  }
}

MeshBuffers& Renderer::Impl::buffersFor(const EggMesh& mesh) {
  for (std::size_t k = 0; k < buffers_.size(); ++k)
    if (buffers_[k].subdivisions() == mesh.subdivisions) return buffers_[lastBuffers_ = k];
  lastBuffers_ = (lastBuffers_ + 1) % buffers_.size();  // the one not used last
  buffers_[lastBuffers_].upload(mesh);
  return buffers_[lastBuffers_];
}

void Renderer::Impl::drawEgg(const FramePlan& plan, const ViewRegion& region, const EggLook& look,
                             SurfaceView surface, EggMeshCache& meshes, const FrameTarget& target,
                             const PassState& state) {
  MeshBuffers& buffers = buffersFor(meshes.get(look.subdivisions));
  applyPass(target, region.viewport, region.scissor, state);
  const Kind kind = surface == SurfaceView::Normals    ? Kind::Normals
                    : surface == SurfaceView::Coverage ? Kind::Coverage
                    : look.shading == Shading::Gouraud ? Kind::Gouraud
                    : look.shading == Shading::Phong   ? Kind::Phong
                    : look.shading == Shading::Flat    ? Kind::Flat
                                                       : Kind::Analytic;
  const bool lit = isLit(kind);
  // A comparison side may have its own specular model (docs/viewer.md "The comparison").
  LightingInputs lighting = plan.lighting;
  lighting.specularModel = look.specular;
  const SurfaceProgram& p = program({kind, lit ? lightingVariant(lighting) : LightingVariant{}});
  p.program.use();
  const ViewProjection& vp = region.camera;
  setUniform(p.viewProjection, glm::mat4(vp.projection * vp.view));
  if (kind == Kind::Normals) {
    setUniform(p.facet, look.shading == Shading::Flat ? 1 : 0);
    setUniform(p.analytic, look.shading == Shading::Analytic ? 1 : 0);
  }
  if (lit) p.lighting.set(lighting, vp.eye);
  buffers.draw(trianglesPerFlush_);
}

void Renderer::Impl::drawImage(GLuint texture, bool topRowFirst, const ViewRegion& region,
                               const FrameTarget& target) {
  if (!imageProgram_) {
    imageProgram_.emplace(compiled_.embedded(), "image.vert", "image.frag", "kept image program");
    imageAt_ = imageProgram_->location("u_image");
    imageOrigin_ = imageProgram_->location("u_origin");
    imageTopRowFirst_ = imageProgram_->location("u_topRowFirst");
    imageProgram_->checkEveryUniformIsSet();
    emptyArray_ = makeVertexArray();
    glBindVertexArray(emptyArray_.get());
    glBindVertexArray(0);
    labelObject(GL_VERTEX_ARRAY, emptyArray_.get(), "kept image vertex array (empty)");
  }
  PassState state;
  state.depthTest = false;
  state.depthWrite = false;
  state.cull = Cull::None;
  applyPass(target, region.viewport, region.scissor, state);
  imageProgram_->use();
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, texture);
  setUniform(imageAt_, 0);
  const PixelRect& v = region.viewport;
  glUniform2i(imageOrigin_, v.x, target.height - v.y - v.height);
  setUniform(imageTopRowFirst_, topRowFirst ? 1 : 0);
  glBindVertexArray(emptyArray_.get());
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
  glBindTexture(GL_TEXTURE_2D, 0);
}

bool Renderer::Impl::KeptImage::sameInputs(const KeptImage& o) const {
  return target && region == o.region && lighting == o.lighting && background == o.background &&
         samples == o.samples;
}

namespace {

// The region as drawn into an image of its own: its viewport at the image's origin.
ViewRegion alone(const ViewRegion& region) {
  ViewRegion r = region;
  r.viewport.x = r.viewport.y = 0;
  r.scissor = r.viewport;
  return r;
}

}  // namespace

Renderer::Impl::KeptImage Renderer::Impl::KeptImage::wantedFor(const FramePlan& plan,
                                                               const ViewRegion& region, int samples) {
  KeptImage wanted;
  wanted.region = alone(region);
  wanted.lighting = plan.lighting;
  wanted.background = plan.background;
  wanted.samples = samples;
  return wanted;
}

void Renderer::Impl::KeptImage::takeInputs(const KeptImage& wanted) {
  region = wanted.region, lighting = wanted.lighting, background = wanted.background;
  samples = wanted.samples;
}

GLuint Renderer::Impl::referenceImage(KeptImage& kept, const FramePlan& plan, const ViewRegion& region,
                                      EggMeshCache& meshes, int samples) {
  const KeptImage wanted = KeptImage::wantedFor(plan, region, samples);
  if (!kept.sameInputs(wanted)) {
    const PixelRect& size = wanted.region.viewport;
    if (!kept.target || kept.target->width() != size.width || kept.target->height() != size.height ||
        kept.samples != samples || kept.heatMap)
      kept.target.emplace(size.width, size.height, samples, /*sampleable=*/true);
    kept.takeInputs(wanted);
    kept.heatMap.reset();
    const FrameTarget into = kept.target->target();
    applyPass(into, size, size, PassState{});
    clearPass(plan.background);
    drawEgg(plan, kept.region, kept.region.look, kept.region.surface, meshes, into, PassState{});
    kept.target->resolveToTexture();  // once per change, like the drawing: frames only sample it
  }
  return kept.target->colourTexture();
}

GLuint Renderer::Impl::differenceImage(KeptImage& kept, const FramePlan& plan, const ViewRegion& region,
                                       EggMeshCache& meshes, int samples) {
  const KeptImage wanted = KeptImage::wantedFor(plan, region, samples);
  if (!kept.sameInputs(wanted) || !kept.heatMap) {
    const PixelRect& size = wanted.region.viewport;
    if (!kept.target || kept.target->width() != size.width || kept.target->height() != size.height ||
        kept.samples != samples)
      kept.target.emplace(size.width, size.height, samples);
    kept.takeInputs(wanted);
    const FrameTarget into = kept.target->target();
    // Both sides as `render` would draw them at this size, and the egg's pixels on either side.
    auto image = [&](const EggLook& look, SurfaceView surface, const Colour& background) {
      applyPass(into, size, size, PassState{});
      clearPass(background);
      drawEgg(plan, kept.region, look, surface, meshes, into, PassState{});
      return kept.target->read();
    };
    const Image left = image(kept.region.look, kept.region.surface, plan.background);
    const Image right = image(kept.region.compared, kept.region.surface, plan.background);
    Image mask = image(kept.region.look, SurfaceView::Coverage, Colour(0));
    if (kept.region.compared.subdivisions != kept.region.look.subdivisions) {
      const Image other = image(kept.region.compared, SurfaceView::Coverage, Colour(0));
      for (std::size_t k = 0; k < mask.rgba.size(); ++k) mask.rgba[k] = std::max(mask.rgba[k], other.rgba[k]);
    }
    Image heat = differenceHeatMap(left, right, mask, kept.region.gain, kept.stats);
    if (!kept.heatMap) {
      kept.heatMap = makeTexture();
      glBindTexture(GL_TEXTURE_2D, kept.heatMap.get());
      labelObject(GL_TEXTURE, kept.heatMap.get(), "difference heat map");
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    }
    glBindTexture(GL_TEXTURE_2D, kept.heatMap.get());
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, heat.width, heat.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 heat.rgba.data());
    glBindTexture(GL_TEXTURE_2D, 0);
  }
  differenceStats_ = kept.stats;
  return kept.heatMap.get();
}

void Renderer::Impl::draw(const FramePlan& plan, EggMeshCache& meshes, const FrameTarget& target) {
  assert(target.width == plan.width && target.height == plan.height);
  differenceStats_.reset();
  // One clear of the whole target when no region has a background of its own (only the
  // difference's heat map does): a software rasteriser clears a whole target by marking its tiles,
  // a scissored part by a pass over its samples (side by side and wipe paid two such passes).
  // The regions' scissors tile the target, so the pixels are the same.
  // Where every region is a difference (the difference layout), the whole clear is the heat of
  // no difference instead.
  const auto isDifference = [](const ViewRegion& r) { return r.difference; };
  const bool allDifference = std::all_of(plan.regions.begin(), plan.regions.end(), isDifference);
  const bool clearedWhole =
      allDifference || std::none_of(plan.regions.begin(), plan.regions.end(), isDifference);
  if (clearedWhole) {
    const PixelRect whole{0, 0, target.width, target.height};
    applyPass(target, whole, whole, PassState{});
    clearPass(allDifference ? heatBackground() : plan.background);
  }
  for (std::size_t k = 0; k < plan.regions.size(); ++k) {
    const ViewRegion& region = plan.regions[k];
    if (region.scissor.empty() || region.viewport.empty()) continue;
    if (!region.difference && !region.look.reference) {
      drawEgg(plan, region, region.look, region.surface, meshes, target, PassState{});
      continue;
    }
    // A kept image (made offscreen first when its inputs changed), then the depth of the
    // scene's own mesh, so that the overlays drawn over it hide behind the egg as elsewhere.
    KeptImage& kept = kept_[std::min(k, kept_.size() - 1)];
    const GLuint image = region.difference ? differenceImage(kept, plan, region, meshes, target.samples)
                                           : referenceImage(kept, plan, region, meshes, target.samples);
    if (region.difference && !clearedWhole) {
      applyPass(target, region.viewport, region.scissor, PassState{});
      clearPass(heatBackground());
    }
    // Outside the egg's box the kept image is what the clear drew there: the scene's background
    // (the reference) or the heat of no difference (both sides showed the background). Only the
    // box is a pass over the image.
    ViewRegion shown = region;
    if (clearedWhole || region.difference) shown.scissor = eggBox(region, 0);
    if (!shown.scissor.empty()) drawImage(image, region.difference, shown, target);
    PassState depthOnly;
    depthOnly.colourWrite = false;
    drawEgg(plan, region, {region.look.shading, plan.subdivisions, false, region.look.specular},
            SurfaceView::Lit, meshes, target, depthOnly);
  }
}

Renderer::Renderer(ShaderLibrary library, ShaderFallback fallback)
    : impl_(std::make_unique<Impl>(std::move(library), fallback)) {}
Renderer::~Renderer() = default;
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;

std::string Renderer::reloadShaders() { return impl_->reloadShaders(); }
std::string Renderer::takeFallbackLog() { return std::exchange(impl_->fallbackLog_, {}); }
void Renderer::draw(const FramePlan& plan, EggMeshCache& meshes, const FrameTarget& target) {
  impl_->draw(plan, meshes, target);
}
const std::optional<DifferenceStats>& Renderer::differenceStats() const { return impl_->differenceStats_; }
const ShaderLibrary& Renderer::library() const { return impl_->source_; }

void Renderer::finish() { glFinish(); }

void Renderer::finishByReadBack(const FrameTarget& target) {
  std::uint8_t pixel[4];
  glBindFramebuffer(GL_READ_FRAMEBUFFER, target.framebuffer);
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel);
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
