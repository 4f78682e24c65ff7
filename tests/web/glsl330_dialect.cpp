// For the test page test-pages/glsl330.html only: the page with its shaders left as desktop GLSL
// (#version 330 core), which WebGL 2 must refuse. tests/web/browser_test.py checks that the page
// then fails with the compiler's message: the browser tests would notice such a shader.
#include "gl/shader_library.hpp"

namespace eggshade {
extern const GlslDialect kPageGlslDialect = GlslDialect::Core330;
}
