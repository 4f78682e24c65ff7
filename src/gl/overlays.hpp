// What the viewer draws over the egg: light markers, the wireframe, the normals and the probe's
// arrows. GL only, into a target it is given, in every region of the frame plan the egg was drawn
// with, through each region's camera.
#pragma once

#include <cstddef>
#include <glm/vec3.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/egg.hpp"
#include "core/frame_plan.hpp"
#include "gl/lighting_uniforms.hpp"
#include "gl/objects.hpp"
#include "gl/pass_state.hpp"
#include "gl/program.hpp"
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
  // The line program (wireframe, normals, arrows) and the sphere program (markers), located.
  struct LineProgram {
    explicit LineProgram(Program built);
    Program program;
    GLint viewProjection, colour, alpha, eye, towardsEye;
  };
  struct SphereProgram {
    explicit SphereProgram(Program built);
    Program program;
    GLint viewProjection, eye, centre, radius, colour;
  };
  void updateNormals(const EggMesh& mesh);
  void updateWireframe(const EggMesh& mesh);
  const LineProgram& lines();
  void drawSphere(const glm::vec3& centre, float radius, const glm::vec3& colour) const;

  ShaderLibrary library_;
  std::optional<LineProgram> lines_;
  SphereProgram spheres_;
  // The wireframe: the mesh's vertices and each edge once, for GL_LINES (WebGL 2 has no polygon
  // modes, and one way for both builds keeps them alike); uploaded only while it is shown.
  VertexArray wireArray_;
  Buffer wireVertices_, wireEdges_;
  int wireSubdivisions_ = 0;
  std::size_t wireIndexCount_ = 0;
  VertexArray normalsArray_;
  Buffer normalsBuffer_;
  int normalsSubdivisions_ = 0;
  std::size_t normalsVertexCount_ = 0;
  VertexArray sphereArray_;
  Buffer sphereVertices_, sphereIndices_;
  std::size_t sphereIndexCount_ = 0;
  VertexArray probeArray_;
  Buffer probeBuffer_;  // the arrows' segments, rewritten at each draw (a few dozen vertices)
};

}  // namespace eggshade
