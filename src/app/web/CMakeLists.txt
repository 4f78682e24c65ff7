# The browser page's glue, in the page's build only (cmake/Web.cmake): its Scene section joins the
# panel's library (instead of panel/panel_scene.cpp); web_main.cpp (the entry point) and
# web_page_dialect.cpp (its GLSL) make the page, cmake/Web.cmake's eggshade_web_page.
target_sources(eggshade_app_panel PRIVATE panel_scene_web.cpp)
target_link_libraries(eggshade_app_panel PRIVATE eggshade_app_cli eggshade_platform)  # the address's options, the page
