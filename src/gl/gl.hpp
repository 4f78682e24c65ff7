// The one place the GL loader is included; src/gl (and the GL tests) include this, nothing else
// does: eggshade_gl links glad privately, so code above it cannot (src/gl/CMakeLists.txt).
#pragma once

// The browser build (Emscripten, WebGL 2) has no loader: its GL is Emscripten's GLES 3.0
// binding. This is the renderer's only platform switch (docs/browser.md).
#ifdef __EMSCRIPTEN__
#include "gl/webgl2.hpp"
#else
#include <glad/gl.h>
#endif

#include "gl/loader.hpp"

namespace eggshade {

#ifndef __EMSCRIPTEN__
// The #version line of this GL's GLSL, for programs not written in shaders/ (Dear ImGui's
// backend compiles its own). gl/webgl2.hpp has WebGL 2's.
inline constexpr const char* kGlslVersionLine = "#version 330";
#endif

}  // namespace eggshade
