# eggshade_app_state: the viewer's state and the document, plain C++ and GLM over core: no GL,
# no Dear ImGui, no window, no browser (unit-tested alone).
add_library(eggshade_app_state STATIC
  animation_export.cpp
  canvas_words.cpp
  controls.cpp
  data_paths.cpp
  dropped_files.cpp
  ${EGGSHADE_BUILD_INFO_SOURCE}
  error_curve.cpp
  errors.cpp
  file_actions.cpp
  file_browser.cpp
  layout_log.cpp
  lesson_steps.cpp
  lessons.cpp
  light_rigs.cpp
  messages.cpp
  messages_pl.cpp
  messages_pl_controls.cpp
  messages_pl_export.cpp
  presentation.cpp
  recent_files.cpp
  shader_watcher.cpp
  slice_anchor.cpp
  toasts.cpp
  typed_values.cpp
  undo_history.cpp
  viewer_commands.cpp
  viewer_config.cpp
  viewer_presets.cpp
  viewer_state.cpp
)
eggshade_publish_headers(eggshade_app_state app/state platform/input_events.hpp)
target_link_libraries(eggshade_app_state PUBLIC eggshade_core PRIVATE eggshade_warnings nlohmann_json::nlohmann_json)
