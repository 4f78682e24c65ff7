# The app in rooms (docs/architecture.md, "Layers and rooms"): each folder is a library of its
# own that links only what its files need, so that a room cannot use what it does not link.
#   state     plain C++ and GLM over core: the viewer's state, commands, undo, lessons, messages
#   cli       the command line's words and numbers (CLI11), the probe's JSON
#   panel     Dear ImGui: the panel's sections and widgets, what is drawn over the scene
#   loop      the window's viewer: GL, GLFW and ImGui together, one frame at a time
#   commands  the subcommands main.cpp runs: render, bench, probe (EGL), mesh, scene, view (the loop)
#   web       the browser page's glue (Emscripten only)
# The page's build (cmake/Web.cmake) adds this folder too: the same rooms, the same lists.
add_subdirectory(state)
add_subdirectory(cli)
if(EGGSHADE_HAVE_VIEWER)
  add_subdirectory(panel)
  add_subdirectory(loop)
endif()
if(EMSCRIPTEN)
  add_subdirectory(web)
else()
  add_subdirectory(commands)
endif()
