# eggshade_app: the application. The command line and the headless commands, and the viewer: its
# state logic (no GL, unit-tested alone), the panel, the probe tracker and the frame loop.
add_library(eggshade_app STATIC
  canvas_words.cpp
  cli.cpp
  cli_numbers.cpp
  cli_text.cpp
  commands.cpp
  controls.cpp
  data_paths.cpp
  dropped_files.cpp
  ${EGGSHADE_BUILD_INFO_SOURCE}
  error_curve.cpp
  errors.cpp
  file_actions.cpp
  file_browser.cpp
  lessons.cpp
  messages.cpp
  messages_pl.cpp
  messages_pl_controls.cpp
  light_rigs.cpp
  page_options.cpp
  probe_json.cpp
  recent_files.cpp
  toasts.cpp
  typed_values.cpp
  undo_history.cpp
  viewer_commands.cpp
  viewer_presets.cpp
  viewer_state.cpp
)
target_link_libraries(eggshade_app PUBLIC eggshade_core eggshade_gl eggshade_platform
                      PRIVATE eggshade_warnings CLI11::CLI11 nlohmann_json::nlohmann_json)
if(EGGSHADE_HAVE_VIEWER)
  target_sources(eggshade_app PRIVATE
    frame_timings.cpp
    layout_log.cpp
    panel_comparison.cpp
    panel_damage.cpp
    panel_dialogs.cpp
    panel_files.cpp
    panel_lights.cpp
    panel_menu.cpp
    panel_probe.cpp
    panel_scene.cpp
    panel_text.cpp
    panel_toasts.cpp
    panel_widgets.cpp
    probe_tracker.cpp
    scene_decorations.cpp
    shader_watcher.cpp
    viewer.cpp
    viewer_frame.cpp
    viewer_config.cpp
    viewer_panel.cpp)
  target_link_libraries(eggshade_app PRIVATE imgui_backends)
else()
  target_sources(eggshade_app PRIVATE view_unavailable.cpp)
endif()
