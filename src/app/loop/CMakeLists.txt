# eggshade_app_loop: the viewer in a window: GL, GLFW and Dear ImGui together; each frame the
# scene, the panel, the probe and the timings; the session the browser steps.
add_library(eggshade_app_loop STATIC
  frame_timings.cpp
  probe_tracker.cpp
  slice_tracker.cpp
  viewer.cpp
  viewer_equation.cpp
  viewer_export.cpp
  viewer_frame.cpp
  viewer_outputs.cpp
  viewer_presentation.cpp
  viewer_progressive.cpp
)
eggshade_publish_headers(eggshade_app_loop app/loop)
target_link_libraries(eggshade_app_loop PUBLIC eggshade_app_panel eggshade_app_cli eggshade_gl eggshade_platform
                      PRIVATE eggshade_warnings imgui_backends nlohmann_json::nlohmann_json)
