// The start-up floor of `eggshade view --frames 1 --screenshot`: what any GLFW program pays to
// open the same window (1280x800, GL 3.3 core, one sample, as the viewer's window has since the scene is
// drawn offscreen), clear it and read it back, and nothing else: no shaders, no panel, no PNG. bench/run.py
// times it next to the viewer.
//   eggshade_window_floor [--samples S]
#include "gl/gl.hpp"  // glad first; GLFW then includes no GL header of its own
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "platform/allocator_policy.hpp"

int main(int argc, char** argv) {
  eggshade::useReusingHeapPolicy();  // as the viewer's main does
  int samples = 0;
  if (argc == 3 && std::string(argv[1]) == "--samples") samples = std::atoi(argv[2]);
  if (!glfwInit()) {
    std::fprintf(stderr, "eggshade_window_floor: no display\n");
    return 1;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_SAMPLES, samples > 1 ? samples : 0);
  glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);  // the viewer's other hints
  glfwWindowHint(GLFW_SRGB_CAPABLE, GLFW_FALSE);
  GLFWwindow* window = glfwCreateWindow(1280, 800, "eggshade window floor", nullptr, nullptr);
  if (!window) {
    std::fprintf(stderr, "eggshade_window_floor: no window\n");
    glfwTerminate();
    return 1;
  }
  glfwMakeContextCurrent(window);
  if (!eggshade::loadGlFunctions(&glfwGetProcAddress)) {
    std::fprintf(stderr, "eggshade_window_floor: no OpenGL 3.3 core\n");
    glfwDestroyWindow(window);
    glfwTerminate();
    return 1;
  }
  int width = 0, height = 0;
  glfwGetFramebufferSize(window, &width, &height);
  glClearColor(0.08f, 0.08f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  std::vector<unsigned char> pixels(static_cast<std::size_t>(width) * height * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());  // resolves the MSAA
  const bool ok = glGetError() == GL_NO_ERROR;
  glfwDestroyWindow(window);
  glfwTerminate();
  return ok ? 0 : 1;
}
