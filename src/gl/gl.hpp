// The one place the GL loader is included; the renderer layer includes this, nothing else does.
#pragma once

#include <glad/gl.h>

namespace eggshade {

using GlProcLoader = void (*(*)(const char*))();  // eglGetProcAddress / glfwGetProcAddress shape

// Loads the GL 3.3 core entry points for the current context. Returns the GL version as
// major*10+minor, or 0 when the context cannot provide GL 3.3.
int loadGlFunctions(GlProcLoader loader);

}  // namespace eggshade
