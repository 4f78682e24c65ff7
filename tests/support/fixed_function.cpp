// Legacy GL through the system's GL/gl.h and GLVND's libOpenGL (not glad): the oracle shares
// no code with the renderer it checks, apart from the mesh and the camera matrices.
#define GL_GLEXT_PROTOTYPES 1
#include "fixed_function.hpp"

#include <GL/gl.h>
#include <GL/glext.h>

#include <cstring>
#include <stdexcept>
#include <string>

#include "core/camera.hpp"
#include "fixed_function_lighting.hpp"

namespace eggshade::testing {
namespace {

// Owners for the few GL objects of one oracle render (test code; same rule: one owner each).
struct RenderbufferGuard {
  GLuint name = 0;
  RenderbufferGuard() { glGenRenderbuffers(1, &name); }
  ~RenderbufferGuard() { glDeleteRenderbuffers(1, &name); }
};
struct FramebufferGuard {
  GLuint name = 0;
  FramebufferGuard() { glGenFramebuffers(1, &name); }
  ~FramebufferGuard() { glDeleteFramebuffers(1, &name); }
};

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
  RenderbufferGuard colour, depth;
  FramebufferGuard framebuffer;
  glBindRenderbuffer(GL_RENDERBUFFER, colour.name);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glBindRenderbuffer(GL_RENDERBUFFER, depth.name);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer.name);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour.name);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth.name);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("fixed-function oracle: framebuffer incomplete");

  glViewport(0, 0, width, height);
  glClearColor(float(background.x), float(background.y), float(background.z), 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  const ViewProjection vp = viewProjection(scene.camera, width, height);
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixd(&vp.projection[0][0]);
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixd(&vp.view[0][0]);  // light positions below are transformed by the view, as world

  setFixedFunctionLighting(scene);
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

  Image bottomUp(width, height);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, bottomUp.rgba.data());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  checkGl("read");
  Image image(width, height);
  for (int y = 0; y < height; ++y)
    std::memcpy(image.pixel(0, y), bottomUp.pixel(0, height - 1 - y), width * 4);
  return image;
}

}  // namespace eggshade::testing
