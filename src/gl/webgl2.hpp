// WebGL 2 through Emscripten's OpenGL ES 3.0 headers, plus the few names the renderer's shared
// code uses that ES 3.0 lacks. Included by gl/gl.hpp only, in the browser build only.
#pragma once

#include <GLES3/gl3.h>

#include <cstdlib>

// The object identifiers of KHR_debug's glObjectLabel (gl/debug_webgl.cpp makes labels no-ops:
// WebGL has no KHR_debug).
#ifndef GL_BUFFER
#define GL_BUFFER 0x82E0
#endif
#ifndef GL_SHADER
#define GL_SHADER 0x82E1
#endif
#ifndef GL_PROGRAM
#define GL_PROGRAM 0x82E2
#endif
#ifndef GL_VERTEX_ARRAY
#define GL_VERTEX_ARRAY 0x8074
#endif

// Desktop GL's double-precision clear depth; ES has only the float one.
inline void glClearDepth(double depth) { glClearDepthf(static_cast<float>(depth)); }

namespace eggshade {
// GLSL ES 3.00, for programs not written in shaders/ (Dear ImGui's backend compiles its own).
inline constexpr const char* kGlslVersionLine = "#version 300 es";
}  // namespace eggshade
