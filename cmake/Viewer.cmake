# The interactive viewer (GLFW window, Dear ImGui panel); only included when both are found.
# eggshade_viewer_state is the pure logic (no GL, no GLFW), also linked by its unit tests.
add_library(eggshade_viewer_state STATIC
  src/app/viewer_state.cpp
  src/app/viewer_presets.cpp)
target_include_directories(eggshade_viewer_state PUBLIC src)
target_link_libraries(eggshade_viewer_state PUBLIC glm::glm PRIVATE eggshade_core eggshade_warnings)
target_compile_definitions(eggshade_viewer_state PUBLIC GLM_FORCE_XYZW_ONLY)

add_library(eggshade_viewer STATIC
  src/app/viewer.cpp
  src/app/viewer_panel.cpp
  src/gl/overlays.cpp
  src/gl/framebuffer_read.cpp
  src/platform/glfw_window.cpp
  src/platform/imgui_backend.cpp)
target_link_libraries(eggshade_viewer
  PUBLIC eggshade_viewer_state
  PRIVATE eggshade_core eggshade_warnings imgui_backends glfw)
