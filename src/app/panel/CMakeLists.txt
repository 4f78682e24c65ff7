# eggshade_app_panel: Dear ImGui over the state: the panel's sections, widgets, dialogs and file
# browser, the words and marks drawn over the scene, the damage of ImGui's draw lists. No GL.
add_library(eggshade_app_panel STATIC
  panel_comparison.cpp
  field_focus.cpp
  panel_damage.cpp
  panel_dialogs.cpp
  panel_equation.cpp
  panel_export.cpp
  panel_files.cpp
  panel_lights.cpp
  panel_lobe.cpp
  panel_menu.cpp
  panel_probe.cpp
  panel_slice.cpp
  panel_scene.cpp
  panel_text.cpp
  panel_toasts.cpp
  panel_widgets.cpp
  scene_decorations.cpp
  viewer_panel.cpp
)
eggshade_publish_headers(eggshade_app_panel app/panel)
target_link_libraries(eggshade_app_panel PUBLIC eggshade_app_state PkgConfig::IMGUI
                      PRIVATE eggshade_platform eggshade_warnings)
