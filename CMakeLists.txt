# eggshade: build of the core library, the executable, the tests and the benchmarks.
cmake_minimum_required(VERSION 3.25)
project(eggshade VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(EGGSHADE_WERROR "Treat compiler warnings as errors (CI turns this on)" OFF)
option(EGGSHADE_BUILD_TESTS "Build the test suite" ON)

# Warnings are a property of our own targets, never of third-party code.
add_library(eggshade_warnings INTERFACE)
target_compile_options(eggshade_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                       $<$<BOOL:${EGGSHADE_WERROR}>:-Werror>)

# Sanitizers (make check-deep): carried by the same interface target, so exactly our own code is
# instrumented and every executable of ours links the runtimes.
option(EGGSHADE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(EGGSHADE_SANITIZE)
  target_compile_options(eggshade_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                         -fno-sanitize-recover=undefined)
  target_link_options(eggshade_warnings INTERFACE -fsanitize=address,undefined)
endif()
# libFuzzer target for the scene parser (needs clang): tests/fuzz.
option(EGGSHADE_FUZZ "Build the libFuzzer target fuzz_scene (configure with CXX=clang++)" OFF)

include(cmake/Dependencies.cmake)
include(cmake/EmbedShaders.cmake)

# --- Core library: geometry and scene maths (no GL), renderer (GL only), headless platform ----
eggshade_embed_shaders(eggshade_shaders_embedded ${CMAKE_CURRENT_SOURCE_DIR}/shaders)

# Geometry, scene, scene files, camera and lighting maths, images: pure C++, no GL.
add_library(eggshade_model STATIC
  src/core/egg.cpp
  src/core/scene.cpp
  src/core/scene_json.cpp
  src/core/camera.cpp
  src/core/lighting.cpp
  src/core/raycast.cpp
  src/core/probe.cpp
  src/core/image.cpp
  src/core/atomic_file.cpp
  src/core/obj_export.cpp
  src/core/terminal_text.cpp
  src/core/file_input.cpp
  src/core/signal_cleanup.cpp
  src/core/standard_output.cpp
)
target_include_directories(eggshade_model PUBLIC src)
target_link_libraries(eggshade_model PUBLIC glm::glm PRIVATE eggshade_warnings nlohmann_json::nlohmann_json stb::stb ZLIB::ZLIB Threads::Threads)
target_compile_definitions(eggshade_model PUBLIC GLM_FORCE_XYZW_ONLY EGGSHADE_VERSION="${PROJECT_VERSION}")

# The renderer (GL only) and the headless EGL platform, over the model.
add_library(eggshade_core STATIC
  src/gl/debug.cpp
  src/gl/shader_library.cpp
  src/gl/program.cpp
  src/gl/lighting_variant.cpp
  src/gl/mesh_buffers.cpp
  src/gl/offscreen_target.cpp
  src/gl/renderer.cpp
  src/gl/lighting_probe.cpp
  src/platform/egl_context.cpp
  src/platform/allocator_policy.cpp
  ${eggshade_shaders_embedded}
)
target_link_libraries(eggshade_core PUBLIC eggshade_model glad_gl PRIVATE eggshade_warnings EGL::EGL)

# --- The executable: CLI, headless commands and (when GLFW and ImGui are found) the viewer ----
add_executable(eggshade
  src/app/main.cpp
  src/app/cli.cpp
  src/app/cli_numbers.cpp
  src/app/commands.cpp
)
target_link_libraries(eggshade PRIVATE eggshade_core eggshade_warnings CLI11::CLI11)
if(EGGSHADE_HAVE_VIEWER)
  include(cmake/Viewer.cmake)  # defines eggshade_viewer: the window, the panel, runView()
  target_link_libraries(eggshade PRIVATE eggshade_viewer)
else()
  target_sources(eggshade PRIVATE src/app/view_unavailable.cpp)
endif()

if(EGGSHADE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

option(EGGSHADE_BUILD_BENCH "Build the benchmarks (make bench; needs libbenchmark-dev)" ON)
if(EGGSHADE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
