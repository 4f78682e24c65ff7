// The one place the GL loader is included; the renderer layer includes this, nothing else does.
#pragma once

// The browser build (Emscripten, WebGL 2) has no loader: its GL is Emscripten's GLES 3.0
// binding. This is the renderer's only platform switch (docs/browser.md).
#ifdef __EMSCRIPTEN__
#include "gl/webgl2.hpp"
#else
#include <glad/gl.h>
#endif

namespace eggshade {

#ifndef __EMSCRIPTEN__
// The #version line of this GL's GLSL, for programs not written in shaders/ (Dear ImGui's
// backend compiles its own). gl/webgl2.hpp has WebGL 2's.
inline constexpr const char* kGlslVersionLine = "#version 330";
#endif

using GlProcLoader = void (*(*)(const char*))();  // eglGetProcAddress / glfwGetProcAddress shape

// Loads the GL 3.3 core entry points for the current context. Returns the GL version as
// major*10+minor, or 0 when the context cannot provide GL 3.3. (In the browser: 30 when the
// current context is WebGL 2, whatever `loader` is.)
int loadGlFunctions(GlProcLoader loader);

}  // namespace eggshade
