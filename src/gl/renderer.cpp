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
#include "gl/renderer_impl.hpp"

namespace eggshade {
namespace {

// The background of a difference region: the heat of no difference.
Colour heatBackground() {
  const auto zero = heatColour(0);
  return Colour(zero[0], zero[1], zero[2]) / 255.0;
}

}  // namespace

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
  const bool own = lit && look.ownEquation;
  if (own) useEquation(plan.equation.source);
  const SurfaceProgram& p = program({kind, lit ? lightingVariant(lighting) : LightingVariant{}, own});
  p.program.use();
  const ViewProjection& vp = region.camera;
  setUniform(p.viewProjection, glm::mat4(vp.projection * vp.view));
  if (kind == Kind::Normals) {
    setUniform(p.facet, look.shading == Shading::Flat ? 1 : 0);
    setUniform(p.analytic, look.shading == Shading::Analytic ? 1 : 0);
  }
  if (lit) p.lighting.set(lighting, vp.eye);
  // The own equation's parameters (none on a shipped program, or one drawing in its place).
  for (std::size_t k = 0; k < p.parameters.size() && k < ownParameters_.size(); ++k)
    setUniform(p.parameters[k], static_cast<float>(parameterValue(plan.equation, ownParameters_[k])));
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
  return target && region == o.region && lighting == o.lighting && equation == o.equation &&
         background == o.background && samples == o.samples;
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
  wanted.equation = plan.equation;
  wanted.background = plan.background;
  wanted.samples = samples;
  return wanted;
}

void Renderer::Impl::KeptImage::takeInputs(const KeptImage& wanted) {
  region = wanted.region, lighting = wanted.lighting, equation = wanted.equation;
  background = wanted.background;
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
std::vector<EquationProblem> Renderer::compileEquation(const std::string& source,
                                                       const LightingInputs& lighting) {
  return impl_->compileEquation(source, lighting);
}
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
