# eggshade_app_commands: the subcommands main.cpp runs, each returning the exit status: render
# (one image or an animation), bench and probe in a headless EGL context, mesh and scene without
# GL, view through the loop (or, in a build without the viewer, a message saying what is missing).
add_library(eggshade_app_commands STATIC commands.cpp animation_command.cpp)
eggshade_publish_headers(eggshade_app_commands app/commands)
target_link_libraries(eggshade_app_commands PUBLIC eggshade_app_cli
                      PRIVATE eggshade_gl eggshade_platform eggshade_warnings nlohmann_json::nlohmann_json)
if(EGGSHADE_HAVE_VIEWER)
  target_sources(eggshade_app_commands PRIVATE view_command.cpp)
  target_link_libraries(eggshade_app_commands PRIVATE eggshade_app_loop)
else()
  target_sources(eggshade_app_commands PRIVATE view_unavailable.cpp)
endif()
