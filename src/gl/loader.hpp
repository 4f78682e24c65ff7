// Loading GL's entry points for a context that was just made current: what the code that makes
// contexts (the headless commands, the viewer, the tests) calls, without GL's headers.
#pragma once

namespace eggshade {

using GlProcLoader = void (*(*)(const char*))();  // eglGetProcAddress / glfwGetProcAddress shape

// Loads the GL 3.3 core entry points for the current context (gl/debug.cpp). Returns the GL
// version as major*10+minor, or 0 when the context cannot provide GL 3.3. (In the browser: 30
// when the current context is WebGL 2, whatever `loader` is.)
int loadGlFunctions(GlProcLoader loader);

}  // namespace eggshade
