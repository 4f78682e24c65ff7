# eggshade_app_web: the browser page's glue, in the page's build only (cmake/Web.cmake): its
# file actions (page_files.cpp: the file chooser, downloads, the share link) for the one Scene
# section, and the shortcuts it keeps from the browser (page_keys.cpp). web_main.cpp (the entry point) and web_page_dialect.cpp (its GLSL) make the page,
# cmake/Web.cmake's eggshade_web_page.
add_library(eggshade_app_web STATIC page_files.cpp page_keys.cpp)
eggshade_publish_headers(eggshade_app_web app/web)
target_link_libraries(eggshade_app_web PUBLIC eggshade_app_state PRIVATE eggshade_app_cli eggshade_platform
                      eggshade_warnings)
