// Legacy GL through the system's GL/gl.h and GLVND's libOpenGL (not glad): the oracle shares
// no code with the renderer it checks, apart from the mesh and the camera matrices.
#define GL_GLEXT_PROTOTYPES 1
#include "fixed_function.hpp"

#include <GL/gl.h>
#include <GL/glext.h>

#include <stdexcept>
#include <string>

#include "core/camera.hpp"
#include "fixed_function_lighting.hpp"
#include "legacy_target.hpp"

namespace eggshade::testing {
namespace {

void checkGl(const char* where) {
  const GLenum e = glGetError();
  if (e != GL_NO_ERROR) throw std::runtime_error(std::string("fixed-function oracle: GL error at ") + where);
}

void GLAPIENTRY onDebugMessage(GLenum, GLenum type, GLuint, GLenum, GLsizei, const GLchar* message,
                               const void*) {
  if (type == GL_DEBUG_TYPE_ERROR) std::fprintf(stderr, "fixed-function oracle: GL error: %s\n", message);
}

}  // namespace

FixedFunctionOracle::FixedFunctionOracle() : context_(HeadlessOptions{true, true}) {
  glEnable(GL_DEBUG_OUTPUT);
  glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
  glDebugMessageCallback(&onDebugMessage, nullptr);
}

Image FixedFunctionOracle::render(const Scene& scene, const EggMesh& mesh, int width, int height,
                                  const Colour& background) {
  context_.makeCurrent();
  const LegacyTarget target(width, height, 1, "fixed-function oracle");
  target.bind();
  glClearColor(float(background.x), float(background.y), float(background.z), 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  const ViewProjection vp = viewProjection(scene.camera, width, height);
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixd(&vp.projection[0][0]);
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixd(&vp.view[0][0]);  // light positions below are transformed by the view, as world

  setFixedFunctionLighting(lightingInputs(scene));
  glEnable(GL_NORMALIZE);  // the mesh's normals are unit and the view rigid: a safeguard only
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glFrontFace(GL_CCW);

  // Client-side vertex arrays: the same vertices and indices the renderer uploads.
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glVertexPointer(3, GL_FLOAT, sizeof(EggVertex), &mesh.vertices[0].position);
  glNormalPointer(GL_FLOAT, sizeof(EggVertex), &mesh.vertices[0].normal);
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(mesh.indices.size()), GL_UNSIGNED_INT,
                 mesh.indices.data());
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisableClientState(GL_NORMAL_ARRAY);
  checkGl("draw");

  return target.read();
}

}  // namespace eggshade::testing
