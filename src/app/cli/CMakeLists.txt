# eggshade_app_cli: the command line's words and numbers (CLI11), the browser address's options
# in the same terms, the probe's JSON. No GL, no Dear ImGui.
add_library(eggshade_app_cli STATIC
  cli.cpp
  cli_animation.cpp
  cli_numbers.cpp
  cli_options.cpp
  cli_text.cpp
  page_options.cpp
  probe_json.cpp
  slice_json.cpp
)
eggshade_publish_headers(eggshade_app_cli app/cli)
target_link_libraries(eggshade_app_cli PUBLIC eggshade_app_state
                      PRIVATE eggshade_warnings CLI11::CLI11 nlohmann_json::nlohmann_json)
