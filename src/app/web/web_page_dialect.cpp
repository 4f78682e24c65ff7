// The GLSL dialect of the browser page: WebGL 2 compiles GLSL ES 3.00 (see web_main.cpp).
#include "gl/shader_library.hpp"

namespace eggshade {
extern const GlslDialect kPageGlslDialect = GlslDialect::Es300;
}
