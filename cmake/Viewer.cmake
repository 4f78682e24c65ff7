# The interactive viewer (GLFW window, Dear ImGui panel); only included when both are found.
add_library(eggshade_viewer STATIC src/app/view_unavailable.cpp)
target_link_libraries(eggshade_viewer PRIVATE eggshade_core eggshade_warnings imgui_backends glfw)
