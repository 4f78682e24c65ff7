# Tests: CPU unit tests, GL image tests (headless EGL, llvmpipe), CLI tests. See tests/README.md.
find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(unit_tests
  test_egg.cpp
  test_scene_json.cpp
  test_camera.cpp
  test_lighting.cpp
)
target_link_libraries(unit_tests PRIVATE eggshade_core eggshade_warnings GTest::gtest_main)
gtest_discover_tests(unit_tests DISCOVERY_TIMEOUT 60)
