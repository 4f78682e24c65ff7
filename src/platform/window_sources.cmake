# The platform's window side, shared by the desktop's eggshade_platform (CMakeLists.txt here) and
# the page's eggshade_web_platform (cmake/Web.cmake): a file added here joins both builds. The
# GLFW window and its fullscreen, ImGui's platform side and the pointer it is shown.
set(EGGSHADE_PLATFORM_WINDOW_SOURCES glfw_window.cpp glfw_fullscreen.cpp imgui_platform.cpp imgui_pointer.cpp)
