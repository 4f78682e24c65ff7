// Overlay geometry (a UV sphere, normal segments) and the GL state each overlay needs.
#include "gl/overlays.hpp"

#include <cmath>
#include <cstddef>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/light_markers.hpp"
#include "gl/lighting_uniforms.hpp"
#include "gl/objects.hpp"
#include "gl/pass_state.hpp"
#include "gl/program.hpp"

namespace eggshade {
namespace {

constexpr double kPi = glm::pi<double>();

// A unit sphere as rings × segments quads; positions double as normals.
void buildSphere(int rings, int segments, std::vector<glm::vec3>& vertices,
                 std::vector<std::uint32_t>& indices) {
  for (int i = 0; i <= rings; ++i) {
    const double theta = kPi * i / rings;
    for (int j = 0; j <= segments; ++j) {
      const double phi = 2 * kPi * j / segments;
      vertices.emplace_back(std::sin(theta) * std::cos(phi), std::cos(theta),
                            std::sin(theta) * std::sin(phi));
    }
  }
  const auto at = [&](int i, int j) { return static_cast<std::uint32_t>(i * (segments + 1) + j); };
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      // Counter-clockwise seen from outside, so back-face culling keeps the near half.
      indices.insert(indices.end(), {at(i, j), at(i, j + 1), at(i + 1, j)});
      indices.insert(indices.end(), {at(i + 1, j), at(i, j + 1), at(i + 1, j + 1)});
    }
}

glm::mat4 viewProjectionMatrix(const ViewRegion& region) {
  return glm::mat4(region.camera.projection * region.camera.view);
}

bool drawable(const ViewRegion& region) { return !region.scissor.empty() && !region.viewport.empty(); }

// A --shaders directory holds the lesson's shaders; the overlays' own files may be missing or
// older there, and the overlays are not what is being taught: the embedded copies stand in.
// Typed: the program with its uniforms located (a --shaders copy may also declare others).
template <typename Typed>
Typed overlayProgram(const ShaderLibrary& library, const char* vertex, const char* fragment,
                     const char* label) {
  if (library.fromDisk() && library.has(vertex) && library.has(fragment)) {
    try {
      return Typed(Program(library, vertex, fragment, label));
    } catch (const std::exception&) {
    }
  }
  return Typed(Program(library.embedded(), vertex, fragment, label));
}

}  // namespace

// What the overlays keep between frames; its members are the overlays' own, so they are all
// public to them.
class Overlays::Impl {
 public:
  explicit Impl(const ShaderLibrary& library);
  void drawWireframe(const FramePlan& plan, const FrameTarget& target, EggMeshCache& meshes);
  void drawNormals(const FramePlan& plan, const FrameTarget& target, EggMeshCache& meshes);
  void drawLightMarkers(const FramePlan& plan, const FrameTarget& target, int selected, int highlighted,
                        double radiusPixels);
  void drawProbe(const FramePlan& plan, const FrameTarget& target, const glm::vec3& point,
                 const std::vector<ProbeArrow>& arrows);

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

Overlays::Impl::LineProgram::LineProgram(Program built)
    : program(std::move(built)),
      viewProjection(program.location("u_viewProjection")),
      colour(program.location("u_colour")),
      alpha(program.location("u_alpha")),
      eye(program.location("u_eye")),
      towardsEye(program.location("u_towardsEye")) {
  program.checkEveryUniformIsSet();
}

Overlays::Impl::SphereProgram::SphereProgram(Program built)
    : program(std::move(built)),
      viewProjection(program.location("u_viewProjection")),
      eye(program.location("u_eye")),
      centre(program.location("u_centre")),
      radius(program.location("u_radius")),
      colour(program.location("u_colour")) {
  program.checkEveryUniformIsSet();
}

Overlays::Impl::Impl(const ShaderLibrary& library)
    : library_(library),
      spheres_(overlayProgram<SphereProgram>(library, "overlay_marker.vert", "overlay_marker.frag",
                                             "light marker program")),
      wireArray_(makeVertexArray()),
      wireVertices_(makeBuffer()),
      wireEdges_(makeBuffer()),
      normalsArray_(makeVertexArray()),
      normalsBuffer_(makeBuffer()),
      sphereArray_(makeVertexArray()),
      sphereVertices_(makeBuffer()),
      sphereIndices_(makeBuffer()),
      probeArray_(makeVertexArray()),
      probeBuffer_(makeBuffer()) {
  glBindVertexArray(wireArray_.get());
  glBindBuffer(GL_ARRAY_BUFFER, wireVertices_.get());
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, wireEdges_.get());  // recorded in the vertex array
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(EggVertex),
                        reinterpret_cast<const void*>(offsetof(EggVertex, position)));

  glBindVertexArray(normalsArray_.get());
  glBindBuffer(GL_ARRAY_BUFFER, normalsBuffer_.get());
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), nullptr);

  glBindVertexArray(probeArray_.get());
  glBindBuffer(GL_ARRAY_BUFFER, probeBuffer_.get());
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), nullptr);

  std::vector<glm::vec3> vertices;
  std::vector<std::uint32_t> indices;
  buildSphere(12, 24, vertices, indices);
  sphereIndexCount_ = indices.size();
  glBindVertexArray(sphereArray_.get());
  glBindBuffer(GL_ARRAY_BUFFER, sphereVertices_.get());
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(glm::vec3)), vertices.data(),
               GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, sphereIndices_.get());
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)),
               indices.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), nullptr);
  glBindVertexArray(0);

  labelObject(GL_VERTEX_ARRAY, wireArray_.get(), "wireframe vertex array");
  labelObject(GL_BUFFER, wireVertices_.get(), "wireframe vertices");
  labelObject(GL_BUFFER, wireEdges_.get(), "wireframe edges");
  labelObject(GL_VERTEX_ARRAY, normalsArray_.get(), "normals vertex array");
  labelObject(GL_BUFFER, normalsBuffer_.get(), "normals lines");
  labelObject(GL_VERTEX_ARRAY, sphereArray_.get(), "light marker vertex array");
  labelObject(GL_BUFFER, sphereVertices_.get(), "light marker vertices");
  labelObject(GL_BUFFER, sphereIndices_.get(), "light marker indices");
  labelObject(GL_VERTEX_ARRAY, probeArray_.get(), "probe arrows vertex array");
  labelObject(GL_BUFFER, probeBuffer_.get(), "probe arrows");
}

const Overlays::Impl::LineProgram& Overlays::Impl::lines() {
  if (!lines_)
    lines_.emplace(overlayProgram<LineProgram>(library_, "overlay_line.vert", "overlay_line.frag",
                                               "overlay line program"));
  return *lines_;
}

void Overlays::Impl::updateWireframe(const EggMesh& mesh) {
  if (wireSubdivisions_ == mesh.subdivisions) return;
  const std::vector<std::uint32_t> edges = eggEdgeIndices(mesh);
  glBindVertexArray(wireArray_.get());
  glBindBuffer(GL_ARRAY_BUFFER, wireVertices_.get());
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.vertices.size() * sizeof(EggVertex)),
               mesh.vertices.data(), GL_STATIC_DRAW);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(edges.size() * sizeof(std::uint32_t)),
               edges.data(), GL_STATIC_DRAW);
  glBindVertexArray(0);
  wireIndexCount_ = edges.size();
  wireSubdivisions_ = mesh.subdivisions;
}

void Overlays::Impl::drawWireframe(const FramePlan& plan, const FrameTarget& target, EggMeshCache& meshes) {
  const LineProgram& lines = this->lines();
  PassState state;
  state.depthFunc = GL_LEQUAL;
  state.depthWrite = false;
  state.alphaBlend = true;
  for (const ViewRegion& region : plan.regions) {
    if (!drawable(region) || region.look.reference || region.difference) continue;
    updateWireframe(meshes.get(region.look.subdivisions));
    applyPass(target, region.viewport, region.scissor, state);
    lines.program.use();
    setUniform(lines.viewProjection, viewProjectionMatrix(region));
    setUniform(lines.colour, glm::vec3(1.0f));
    setUniform(lines.alpha, 0.35f);
    setUniform(lines.eye, glm::vec3(region.camera.eye));
    setUniform(lines.towardsEye, kWireTowardsEye);
    glBindVertexArray(wireArray_.get());
    glDrawElements(GL_LINES, static_cast<GLsizei>(wireIndexCount_), GL_UNSIGNED_INT, nullptr);
  }
  glBindVertexArray(0);
}

void Overlays::Impl::updateNormals(const EggMesh& mesh) {
  if (normalsSubdivisions_ == mesh.subdivisions) return;
  std::vector<glm::vec3> lines;
  auto segment = [&](const glm::vec3& p, const glm::vec3& n) {
    lines.push_back(p);
    lines.push_back(p + kNormalLength * n);
  };
  if (mesh.subdivisions <= kMaxNormalGrid) {
    lines.reserve(2 * mesh.vertices.size());
    for (const EggVertex& v : mesh.vertices) segment(v.position, v.normal);
  } else {
    // The same surface and normals as the mesh (core/egg), on a coarser grid.
    const int n = kMaxNormalGrid;
    segment(glm::vec3(eggPosition(0, 0)), glm::vec3(eggNormal(0, 0)));
    segment(glm::vec3(eggPosition(0.5, 0)), glm::vec3(eggNormal(0.5, 0)));
    for (int i = 1; i < n; ++i) {
      if (i == n / 2) continue;
      for (int j = 0; j < n; ++j) {
        const double u = double(i) / n, v = double(j) / n;
        segment(glm::vec3(eggPosition(u, v)), glm::vec3(eggNormal(u, v)));
      }
    }
  }
  glBindBuffer(GL_ARRAY_BUFFER, normalsBuffer_.get());
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(lines.size() * sizeof(glm::vec3)), lines.data(),
               GL_STATIC_DRAW);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  normalsVertexCount_ = lines.size();
  normalsSubdivisions_ = mesh.subdivisions;
}

void Overlays::Impl::drawNormals(const FramePlan& plan, const FrameTarget& target, EggMeshCache& meshes) {
  const LineProgram& lines = this->lines();
  PassState state;
  state.depthFunc = GL_LEQUAL;
  for (const ViewRegion& region : plan.regions) {
    if (!drawable(region)) continue;
    updateNormals(meshes.get(region.look.subdivisions));
    applyPass(target, region.viewport, region.scissor, state);
    lines.program.use();
    setUniform(lines.viewProjection, viewProjectionMatrix(region));
    setUniform(lines.colour, glm::vec3(1.0f, 0.85f, 0.2f));
    setUniform(lines.alpha, 1.0f);
    setUniform(lines.eye, glm::vec3(region.camera.eye));
    setUniform(lines.towardsEye, 0.0f);
    glBindVertexArray(normalsArray_.get());
    glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(normalsVertexCount_));
  }
  glBindVertexArray(0);
}

void Overlays::Impl::drawSphere(const glm::vec3& centre, float radius, const glm::vec3& colour) const {
  setUniform(spheres_.centre, centre);
  setUniform(spheres_.radius, radius);
  setUniform(spheres_.colour, colour);
  glBindVertexArray(sphereArray_.get());
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(sphereIndexCount_), GL_UNSIGNED_INT, nullptr);
  glBindVertexArray(0);
}

void Overlays::Impl::drawLightMarkers(const FramePlan& plan, const FrameTarget& target, int selected,
                                      int highlighted, double radiusPixels) {
  PassState outside, rim;
  rim.cull = Cull::Front;  // a larger sphere's inside: visible only around the marker's silhouette
  for (const ViewRegion& region : plan.regions) {
    // A difference region shows the heat map of the egg alone: a marker there would read as a
    // difference.
    if (!drawable(region) || region.difference) continue;
    for (const LitLight& lit : plan.lighting.lights) {
      const glm::vec3 centre(lit.position);
      // The same size on screen at any distance (core/light_markers.hpp).
      const auto radius = static_cast<float>(markerWorldRadius(region, lit.position, radiusPixels));
      if (radius <= 0) continue;  // behind the eye
      auto begin = [&](const PassState& state) {
        applyPass(target, region.viewport, region.scissor, state);
        spheres_.program.use();
        setUniform(spheres_.viewProjection, viewProjectionMatrix(region));
        setUniform(spheres_.eye, glm::vec3(region.camera.eye));
      };
      if (lit.sceneIndex == highlighted) {  // under the pointer, or being dragged: a wide yellow rim
        begin(rim);
        drawSphere(centre, kMarkerRimScale * radius, glm::vec3(1.0f, 0.85f, 0.2f));
      } else if (lit.sceneIndex == selected) {
        begin(rim);
        drawSphere(centre, kMarkerSelectedScale * radius, glm::vec3(1.0f));
      }
      begin(outside);
      // Above-1 colours are allowed in scenes; a marker can only show the clamped colour, and a
      // black diffuse light would be invisible on the dark background, so it is drawn grey.
      glm::vec3 colour = glm::clamp(glm::vec3(lit.light.diffuse), 0.0f, 1.0f);
      if (glm::max(colour.x, glm::max(colour.y, colour.z)) < 0.05f) colour = glm::vec3(0.5f);
      drawSphere(centre, radius, colour);
    }
  }
}

void Overlays::Impl::drawProbe(const FramePlan& plan, const FrameTarget& target, const glm::vec3& point,
                               const std::vector<ProbeArrow>& arrows) {
  PassState state;
  state.depthFunc = GL_LEQUAL;
  for (const ViewRegion& region : plan.regions) {
    if (!drawable(region)) continue;
    const glm::vec3 eye(region.camera.eye);
    // Each arrow: a shaft and a two-stroke head, the head opened in the plane that faces the
    // camera so it reads as an arrow from any side.
    std::vector<glm::vec3> lines;
    lines.reserve(6 * arrows.size());
    const glm::vec3 toEye = glm::normalize(eye - point);
    for (const ProbeArrow& a : arrows) {
      const glm::vec3 tip = point + kProbeArrowLength * a.direction;
      glm::vec3 side = glm::cross(a.direction, toEye);
      if (glm::length(side) < 1e-4f) side = glm::cross(a.direction, glm::vec3(0, 1, 0));
      if (glm::length(side) < 1e-4f) side = glm::vec3(1, 0, 0);
      side = glm::normalize(side);
      const glm::vec3 back = tip - 0.22f * kProbeArrowLength * a.direction;
      const float spread = 0.09f * kProbeArrowLength;
      lines.insert(lines.end(), {point, tip, tip, back + spread * side, tip, back - spread * side});
    }
    glBindBuffer(GL_ARRAY_BUFFER, probeBuffer_.get());
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(lines.size() * sizeof(glm::vec3)), lines.data(),
                 GL_STREAM_DRAW);
    glBindBuffer(GL_ARRAY_BUFFER, 0);

    applyPass(target, region.viewport, region.scissor, state);
    const LineProgram& lineProgram = this->lines();
    lineProgram.program.use();
    setUniform(lineProgram.viewProjection, viewProjectionMatrix(region));
    setUniform(lineProgram.alpha, 1.0f);
    setUniform(lineProgram.eye, eye);
    setUniform(lineProgram.towardsEye, 0.0f);
    glBindVertexArray(probeArray_.get());
    for (std::size_t k = 0; k < arrows.size(); ++k) {
      setUniform(lineProgram.colour, arrows[k].colour);
      glDrawArrays(GL_LINES, static_cast<GLint>(6 * k), 6);
    }
    glBindVertexArray(0);

    spheres_.program.use();
    setUniform(spheres_.viewProjection, viewProjectionMatrix(region));
    setUniform(spheres_.eye, eye);
    drawSphere(point, kProbeMarkerRadius, glm::vec3(1.0f));
  }
}

Overlays::Overlays(const ShaderLibrary& library) : impl_(std::make_unique<Impl>(library)) {}
Overlays::~Overlays() = default;
Overlays::Overlays(Overlays&&) noexcept = default;
Overlays& Overlays::operator=(Overlays&&) noexcept = default;

void Overlays::drawWireframe(const FramePlan& plan, const FrameTarget& target, EggMeshCache& meshes) {
  impl_->drawWireframe(plan, target, meshes);
}
void Overlays::drawNormals(const FramePlan& plan, const FrameTarget& target, EggMeshCache& meshes) {
  impl_->drawNormals(plan, target, meshes);
}
void Overlays::drawLightMarkers(const FramePlan& plan, const FrameTarget& target, int selected,
                                int highlighted, double radiusPixels) {
  impl_->drawLightMarkers(plan, target, selected, highlighted, radiusPixels);
}
void Overlays::drawProbe(const FramePlan& plan, const FrameTarget& target, const glm::vec3& point,
                         const std::vector<ProbeArrow>& arrows) {
  impl_->drawProbe(plan, target, point, arrows);
}

}  // namespace eggshade
