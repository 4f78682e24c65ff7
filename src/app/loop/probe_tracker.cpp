// Picking, following and explaining the probed point; the log the window tests read.
#include "app/loop/probe_tracker.hpp"

#include <cstdlib>
#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "app/cli/probe_json.hpp"
#include "core/atomic_file.hpp"

namespace eggshade {
namespace {

// The probe follows its point while the point shows at its projected pixel: the surface found
// there may lie a little off the kept point (another mesh, or the pixel's centre), but a point
// turned to the back of the egg is a whole egg's depth away.
constexpr double kVisibleTolerance = 0.25;

std::array<int, 3> pixelAt(OffscreenTarget& scene, int x, int y) {
  scene.resolve();
  return scene.resolvedPixel(x, y);
}

// Where a world-space point lies in the target, through the region's camera: false behind it.
bool project(const ViewRegion& region, const glm::dvec3& point, double& x, double& y) {
  const glm::dvec4 clip = region.camera.projection * region.camera.view * glm::dvec4(point, 1.0);
  if (clip.w <= 0) return false;
  x = region.viewport.x + (clip.x / clip.w * 0.5 + 0.5) * region.viewport.width;
  y = region.viewport.y + (0.5 - clip.y / clip.w * 0.5) * region.viewport.height;
  return true;
}

}  // namespace

ProbeTracker::ProbeTracker() {
  const char* path = std::getenv("EGGSHADE_PROBE_LOG");
  logPath_ = path ? path : "";
}

void ProbeTracker::log(const std::string& json) {
  if (logPath_.empty() || logFailed_) return;
  try {
    writeFileAtomically(logPath_, json + "\n");
  } catch (const std::exception& e) {
    // A debugging aid must not take the user's work down with it: said once, then not tried again.
    logFailed_ = true;
    logError_ = std::string("EGGSHADE_PROBE_LOG: ") + e.what() + "; the probe log is off";
  }
}

void ProbeTracker::pick(ViewerState& state, const ProbeRequest& request, const FramePlan& plan,
                        EggMeshCache& meshes, double windowWidth, double windowHeight) {
  picked_ = true;
  int px = 0, py = 0;
  // The plan is drawn into a target of its size (the framebuffer's).
  if (!framebufferPixel(request.x, request.y, windowWidth, windowHeight, plan.width, plan.height, px, py))
    return;
  if (const auto hit = probePixel(plan, meshes, px, py)) {
    const ViewRegion* picked = plan.regionAt(px, py);
    state.setProbe(
        {hit->position, hit->normal, hit->u, hit->v, static_cast<std::size_t>(picked - plan.regions.data())});
  } else {
    state.clearProbe();  // a probe click on the background ends the probe
    backgroundPick_ = {px, py};
  }
}

namespace {

// The lobe the Probe window plots: of the light chosen in it when the point has that light
// (enabled, not left out by solo); else of the selected light when it lights the point, else of
// the light brightest in specular there. A chosen light need not light the point: its lobe is
// then empty, which is what that light does there.
std::optional<SpecularLobe> lobeOf(const ViewerState& state, const FramePlan& plan, EggMeshCache& meshes,
                                   const ProbeResult& hit) {
  const std::vector<LightContribution>& lights = hit.lighting.lights;
  for (std::size_t k = 0; k < lights.size(); ++k)
    if (lights[k].index == state.view.lobeLight)
      return specularLobe(hit, meshes.get(hit.subdivisions), plan.lighting, k);
  for (std::size_t k = 0; k < lights.size(); ++k)
    if (lights[k].index == state.selectedLight() && lights[k].nDotL > 0)
      return specularLobe(hit, meshes.get(hit.subdivisions), plan.lighting, k);
  return probeLobe(hit, meshes, plan.lighting);
}

}  // namespace

void ProbeTracker::update(const ViewerState& state, const FramePlan& plan, EggMeshCache& meshes,
                          OffscreenTarget& scene) {
  picked_ = false;
  if (const auto background = std::exchange(backgroundPick_, std::nullopt)) {
    const auto [px, py] = *background;
    signature_ = probeJson(plan, px, py, std::nullopt, pixelAt(scene, px, py));
    log(signature_);
  }
  if (!state.probe()) {
    display_ = ProbeDisplay{};
    return;
  }
  const ProbeAnchor& anchor = *state.probe();
  ProbeDisplay d;
  d.active = true;
  d.specular = plan.lighting.specularModel;
  d.terms = plan.lighting.terms;
  d.normalsView = state.view.normalsView;
  d.wipe = plan.regions.size() > 1;
  // Where the kept point is on screen now: the probe is re-run at that pixel, so the numbers are
  // those of the pixel that shows the point (and comparable with what was written there).
  // The region it was picked in first (the same point may show in another egg too).
  std::vector<const ViewRegion*> order;
  if (anchor.region < plan.regions.size()) order.push_back(&plan.regions[anchor.region]);
  for (const ViewRegion& region : plan.regions)
    if (order.empty() || &region != order.front()) order.push_back(&region);
  for (const ViewRegion* candidate : order) {
    const ViewRegion& region = *candidate;
    double sx = 0, sy = 0;
    if (!project(region, anchor.position, sx, sy) || !region.shows(int(sx), int(sy))) continue;
    if (sx < 0 || sy < 0) continue;
    const int px = static_cast<int>(sx), py = static_cast<int>(sy);
    const auto hit = probePixel(plan, meshes, px, py);
    if (!hit || glm::length(hit->position - anchor.position) > kVisibleTolerance) continue;
    d.visible = true;
    d.result = *hit;
    d.specular = hit->specular;
    d.x = px;
    d.y = py;
    d.pixel = pixelAt(scene, px, py);
    const glm::dvec3 expected = glm::round(hit->shaded * 255.0);
    d.expected = {int(expected.x), int(expected.y), int(expected.z)};
    d.lobe = lobeOf(state, plan, meshes, *hit);
    break;
  }
  if (!d.visible) {
    // Turned away or out of the frame: the equation at the kept point, but no pixel to compare.
    ProbeResult& r = d.result;
    r.u = anchor.u;
    r.v = anchor.v;
    r.position = anchor.position;
    r.normal = anchor.normal;
    r.surfaceNormal = eggNormal(anchor.u, anchor.v);
    r.eye = plan.regions.front().camera.eye;
    r.shading = state.scene.shading;
    r.specular = plan.lighting.specularModel;
    r.lighting = evaluateLighting(plan.lighting, anchor.position, anchor.normal, r.eye);
    r.shaded = outputColour(plan.lighting, r.lighting.total);
  }
  display_ = d;
  std::string signature = probeJson(plan, d.x, d.y, d.result, d.pixel);
  if (!d.visible) signature = "hidden " + signature;
  if (signature == signature_) return;
  signature_ = std::move(signature);
  if (d.visible) log(signature_);
}

std::vector<ProbeArrow> ProbeTracker::arrows(const FramePlan& plan) const {
  const ProbeResult& r = display_.result;
  std::vector<ProbeArrow> arrows;
  arrows.push_back({glm::vec3(r.normal), glm::vec3(1.0f)});
  arrows.push_back({glm::vec3(glm::normalize(r.eye - r.position)), glm::vec3(0.3f, 1.0f, 0.3f)});
  for (const LightContribution& c : r.lighting.lights) {
    glm::vec3 colour(1.0f);
    for (const LitLight& lit : plan.lighting.lights)
      if (lit.sceneIndex == c.index) colour = glm::clamp(glm::vec3(lit.light.diffuse), 0.0f, 1.0f);
    if (glm::max(colour.x, glm::max(colour.y, colour.z)) < 0.05f) colour = glm::vec3(0.5f);
    arrows.push_back({glm::vec3(c.toLight), colour});
    arrows.push_back({glm::vec3(c.specularVector), glm::vec3(1.0f, 0.4f, 1.0f)});
  }
  return arrows;
}

}  // namespace eggshade
