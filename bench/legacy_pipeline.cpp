// Legacy GL through the system's GL/gl.h and GLVND's libOpenGL (not glad), as the fixed-function
// oracle in tests/support does: the report's way of drawing, kept apart from the renderer.
#define GL_GLEXT_PROTOTYPES 1
#include "legacy_pipeline.hpp"

#include <GL/gl.h>
#include <GL/glext.h>

#include <vector>

#include "core/camera.hpp"
#include "core/egg.hpp"
#include "platform/egl_context.hpp"
#include "support/fixed_function_lighting.hpp"
#include "support/legacy_target.hpp"

namespace eggshade::bench {
namespace {

struct GridPoint {
  GLfloat position[3];
  GLfloat normal[3];
};

}  // namespace

struct LegacyPipeline::State {
  HeadlessContext context{HeadlessOptions{false, true}};
  int width, height;
  // Declared after the context: destroyed first, while it is still current.
  eggshade::testing::LegacyTarget target;
  int n = 0;
  std::vector<GridPoint> grid;  // (n+1)² points, row i = u = i/n

  State(int w, int h, int s) : width(w), height(h), target(w, h, s, "legacy pipeline") {}
  const GridPoint& at(int i, int j) const { return grid[static_cast<std::size_t>(i) * (n + 1) + j]; }
};

LegacyPipeline::LegacyPipeline(int width, int height, int samples)
    : state_(std::make_unique<State>(width, height, samples)) {}
LegacyPipeline::~LegacyPipeline() { state_->context.makeCurrent(); }

void LegacyPipeline::setSubdivisions(int n) {
  State& s = *state_;
  s.n = n;
  s.grid.resize(static_cast<std::size_t>(n + 1) * (n + 1));
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) {
      const double u = double(i) / n, v = double(j) / n;
      const glm::dvec3 p = eggPosition(u, v), q = eggNormal(u, v);
      s.grid[static_cast<std::size_t>(i) * (n + 1) + j] = {{float(p.x), float(p.y), float(p.z)},
                                                           {float(q.x), float(q.y), float(q.z)}};
    }
}

std::size_t LegacyPipeline::triangleCount() const {
  return 2 * static_cast<std::size_t>(state_->n) * state_->n;
}

void LegacyPipeline::drawFrame(const Scene& scene) {
  const State& s = *state_;
  s.target.bind();
  glClearColor(float(scene.background.x), float(scene.background.y), float(scene.background.z), 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  const ViewProjection vp = viewProjection(scene.camera, s.width, s.height);
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixd(&vp.projection[0][0]);
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixd(&vp.view[0][0]);  // light positions below are then given in world space

  eggshade::testing::setFixedFunctionLighting(lightingInputs(scene));  // the same state as the test oracle's
  // The report enables the depth test only: no back-face culling, as in its code.
  glEnable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);

  // Each cell (i, j)…(i+1, j+1) of the grid as two triangles, every vertex sent with its normal,
  // in one glBegin/glEnd (the cheapest way to issue the report's triangles in immediate mode).
  auto vertex = [&](int i, int j) {
    const GridPoint& g = s.at(i, j);
    glNormal3fv(g.normal);
    glVertex3fv(g.position);
  };
  glBegin(GL_TRIANGLES);
  for (int i = 0; i < s.n; ++i)
    for (int j = 0; j < s.n; ++j) {
      vertex(i, j), vertex(i + 1, j), vertex(i + 1, j + 1);
      vertex(i, j), vertex(i + 1, j + 1), vertex(i, j + 1);
    }
  glEnd();
}

void LegacyPipeline::finish() { glFinish(); }

Image LegacyPipeline::read() { return state_->target.read(); }

std::string LegacyPipeline::renderer() const {
  const GLubyte* r = glGetString(GL_RENDERER);
  return r ? reinterpret_cast<const char*>(r) : "unknown";
}

}  // namespace eggshade::bench
