# Tests: CPU unit tests, GL image tests (headless EGL, llvmpipe), CLI tests. See tests/README.md.
find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(unit_tests
  test_egg.cpp
  test_scene_json.cpp
  test_camera.cpp
  test_lighting.cpp
  test_image.cpp
  test_terminal_text.cpp
  test_cli_numbers.cpp
  ${PROJECT_SOURCE_DIR}/src/app/cli_numbers.cpp  # the command line's integers (no GL, no CLI11)
)
target_link_libraries(unit_tests PRIVATE eggshade_model eggshade_warnings GTest::gtest_main)  # no GL
gtest_discover_tests(unit_tests DISCOVERY_TIMEOUT 60)

# GL image tests on the headless EGL context (llvmpipe here), with Mesa's fixed-function
# pipeline as an independent oracle. A KHR_debug error fails the test.
add_library(gl_test_support STATIC support/gl_test.cpp support/fixed_function.cpp
            support/fixed_function_lighting.cpp support/legacy_target.cpp)
target_include_directories(gl_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gl_test_support PUBLIC eggshade_core GTest::gtest OpenGL::OpenGL OpenGL::EGL
                      PRIVATE eggshade_warnings)

add_executable(image_tests
  test_fixed_function_parity.cpp
  test_glsl_lighting.cpp
  test_phong_accuracy.cpp
  test_semantics.cpp
  test_probe_and_terms.cpp
  test_shader_reload.cpp
  test_shader_library.cpp
)
target_link_libraries(image_tests PRIVATE gl_test_support eggshade_warnings GTest::gtest_main)
target_compile_definitions(image_tests PRIVATE EGGSHADE_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders")
gtest_discover_tests(image_tests DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "EGGSHADE_TEST_FAILURES=${CMAKE_BINARY_DIR}/test-failures")

# The command line as users and scripts call it (exit codes, one-line errors, atomic output).
add_test(NAME cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_cli.sh $<TARGET_FILE:eggshade>)

# Malformed and hostile scene files: exit 1 and one precise line each, no crash, no output.
add_test(NAME scene_corpus COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/corpus/run_corpus.sh $<TARGET_FILE:eggshade>)

if(EGGSHADE_HAVE_VIEWER)
  add_subdirectory(window)  # the viewer: state logic, and the real window under Xvfb
endif()

if(EGGSHADE_FUZZ)
  add_subdirectory(fuzz)
endif()

# Long run: thousands of changing frames, memory and GL object counts stable (a few seconds).
add_executable(soak_test test_soak.cpp)
target_link_libraries(soak_test PRIVATE gl_test_support eggshade_warnings GTest::gtest_main)
gtest_discover_tests(soak_test DISCOVERY_TIMEOUT 60)

# Atomic output under a full disk, a killed process and a read-only directory.
add_test(NAME atomic_output COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/atomic/test_atomic_output.sh $<TARGET_FILE:eggshade>)
