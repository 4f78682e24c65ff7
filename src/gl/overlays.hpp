// What the viewer draws over the egg: light markers, the wireframe, the normals and the probe's
// arrows. GL only, into a target it is given, in every region of the frame plan the egg was drawn
// with, through each region's camera. Free of GL headers (its GL objects are behind a pointer to
// its implementation), so that the app can hold and call it without seeing GL.
#pragma once

#include <glm/vec3.hpp>
#include <memory>
#include <vector>

#include "core/egg.hpp"
#include "core/frame_plan.hpp"
#include "gl/frame_target.hpp"
#include "gl/shader_library.hpp"

namespace eggshade {

// One arrow of the probe's marker: a unit direction from the probed point, and its colour.
struct ProbeArrow {
  glm::vec3 direction{0};
  glm::vec3 colour{1};
};

class Overlays {
 public:
  // Compiles the light markers' program from `library` now and the line program (wireframe,
  // normals, probe arrows) when first drawn, which keeps a compile out of start-up. A program
  // that does not compile from a --shaders directory is taken from the embedded sources.
  explicit Overlays(const ShaderLibrary& library);
  ~Overlays();  // needs the GL context it was made in, still current
  Overlays(Overlays&&) noexcept;
  Overlays& operator=(Overlays&&) noexcept;

  // Each draws with depth testing against what the renderer left in the depth buffer, so hidden
  // parts stay hidden. The wireframe and the normals are those of each region's own mesh (from
  // `meshes`, the renderer's); a reference or difference region shows no wireframe (a reference's
  // triangles are smaller than its pixels).
  void drawWireframe(const FramePlan& plan, const FrameTarget& target, EggMeshCache& meshes);
  void drawNormals(const FramePlan& plan, const FrameTarget& target, EggMeshCache& meshes);
  // A small sphere in the diffuse colour of each light drawn, `radiusPixels` in radius on screen
  // whatever its distance, in every region but a difference one; the light at scene index
  // `selected` (−1 for none) gets a white rim around it, the one at `highlighted` (under the
  // pointer, or dragged) a wider yellow one.
  void drawLightMarkers(const FramePlan& plan, const FrameTarget& target, int selected, int highlighted,
                        double radiusPixels);
  // The lighting probe's marker: a small white sphere at `point` and an arrow per entry
  // (N, V, each light's L, H or R), depth-tested so a point turned away from the camera hides.
  void drawProbe(const FramePlan& plan, const FrameTarget& target, const glm::vec3& point,
                 const std::vector<ProbeArrow>& arrows);

  // The finest grid whose normals are drawn one by one; a finer mesh is sampled on this grid
  // (denser lines would hide the surface).
  static constexpr int kMaxNormalGrid = 128;
  static constexpr float kNormalLength = 0.4f;
  // A rim's radius in marker radii: the selected light's, the highlighted one's (the widest).
  static constexpr float kMarkerSelectedScale = 1.4f, kMarkerRimScale = 1.7f;
  static constexpr float kProbeArrowLength = 2.5f;  // world units; the egg is 10 tall
  static constexpr float kProbeMarkerRadius = 0.12f;
  // The wireframe's lines lie on the surface they outline: each point is moved this share of
  // its distance towards the eye so that the depth test keeps the near side's edges (about two
  // pixels' worth in depth at any zoom) and hides the far side's.
  static constexpr float kWireTowardsEye = 0.002f;

 private:
  // The programs and the overlays' buffers: GL objects the app never sees (gl/overlays.cpp).
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace eggshade
