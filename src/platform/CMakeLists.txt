# eggshade_platform: contexts and windows. The headless EGL context, the process's heap policy,
# and (with GLFW and Dear ImGui) the window, its input events and ImGui's platform side. It uses
# core's plain values (core/pixel_rect.hpp) and nothing of gl/ (no GL call, no GL header).
add_library(eggshade_platform STATIC
  allocator_policy.cpp
  egl_context.cpp
  user_files.cpp
)
eggshade_publish_headers(eggshade_platform platform)
target_link_libraries(eggshade_platform PUBLIC eggshade_core PRIVATE eggshade_warnings EGL::EGL)
if(EGGSHADE_HAVE_VIEWER)
  include(${CMAKE_CURRENT_SOURCE_DIR}/window_sources.cmake)
  target_sources(eggshade_platform PRIVATE ${EGGSHADE_PLATFORM_WINDOW_SOURCES})
  target_link_libraries(eggshade_platform PRIVATE imgui_backends glfw PkgConfig::FONTCONFIG)
  # A drop's raw text/uri-list on X11 (x11_drop.hpp): GLFW's own decoding is too loose to trust.
  find_package(X11)
  if(X11_FOUND AND NOT EMSCRIPTEN)
    target_sources(eggshade_platform PRIVATE x11_drop.cpp)
    target_link_libraries(eggshade_platform PRIVATE X11::X11)
    target_compile_definitions(eggshade_platform PRIVATE EGGSHADE_X11_DROP=1)
  endif()
endif()
