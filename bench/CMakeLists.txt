# Benchmarks (`make bench`): mesh generation against memset/memcpy (Google Benchmark), the frame
# baselines (legacy fixed-function pipeline, constant-colour floor) and the image-error tool.
# Nothing here is a test: speed is measured here, never asserted in CTest.
find_package(benchmark REQUIRED)  # libbenchmark-dev

add_executable(eggshade_mesh_bench mesh_bench.cpp)
target_link_libraries(eggshade_mesh_bench PRIVATE eggshade_gl eggshade_platform eggshade_warnings
                      benchmark::benchmark)

# Scene parsing time against the input's size (linear; a 1 MiB file refused at once).
add_executable(eggshade_parse_bench parse_bench.cpp)
target_link_libraries(eggshade_parse_bench PRIVATE eggshade_core eggshade_warnings benchmark::benchmark
                      nlohmann_json::nlohmann_json)

# legacy_pipeline.cpp uses GL/gl.h with libOpenGL (GLVND) directly; frame_bench.cpp uses glad.
# The fixed-function light set-up and the target are the test oracle's own: the test support
# library (tests/CMakeLists.txt), so the benchmarks need the tests configured.
add_executable(eggshade_frame_bench frame_bench.cpp legacy_pipeline.cpp)
target_link_libraries(eggshade_frame_bench PRIVATE eggshade_test_support eggshade_warnings OpenGL::OpenGL
                      nlohmann_json::nlohmann_json)
# The floor's shaders are bench-only, read from the source tree (not embedded in eggshade).
target_compile_definitions(eggshade_frame_bench PRIVATE
  EGGSHADE_BENCH_SHADER_DIR="${CMAKE_CURRENT_SOURCE_DIR}/shaders")

add_executable(eggshade_image_error image_error.cpp)
target_link_libraries(eggshade_image_error PRIVATE eggshade_core eggshade_warnings
                      nlohmann_json::nlohmann_json)

# The viewer's start-up floor: a bare GLFW window like the viewer's (only with the viewer).
if(EGGSHADE_HAVE_VIEWER)
  add_executable(eggshade_window_floor window_floor.cpp)
  target_link_libraries(eggshade_window_floor PRIVATE eggshade_gl glad_gl eggshade_platform eggshade_warnings glfw)
endif()
