# The browser build (make web; docs/browser.md): the same core and renderer sources
# compiled by Debian's Emscripten for WebGL 2, with the browser platform and the page's entry
# point. Writes EGGSHADE_WEB_SITE (default: the parent of this build tree, build-web/) with
# index.html, index.js and index.wasm, and test-pages/ in the build tree for the browser tests.
set(EGGSHADE_WEB_SITE ${CMAKE_BINARY_DIR}/.. CACHE PATH "Where the page's files are written")
get_filename_component(EGGSHADE_WEB_SITE ${EGGSHADE_WEB_SITE} ABSOLUTE)

include(${CMAKE_CURRENT_LIST_DIR}/EmbedShaders.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/BuildInfo.cmake)  # the version line of cli.cpp (app/state/build_info.hpp)
include(${CMAKE_CURRENT_LIST_DIR}/FontSubset.cmake)
eggshade_page_fonts(eggshade_web_fonts ${CMAKE_BINARY_DIR}/page-fonts page_fonts)

# Debian's Emscripten quirks, for every compile and link even when `cmake --build` is run by
# hand: its JS optimiser needs Debian's node modules (acorn) on NODE_PATH, and emcc must run
# under Debian's python3, not whichever python3 comes first on PATH.
set(emscripten_env ${CMAKE_COMMAND} -E env NODE_PATH=/usr/share/nodejs EMSDK_PYTHON=/usr/bin/python3)
set(CMAKE_C_COMPILER_LAUNCHER ${emscripten_env})
set(CMAKE_CXX_COMPILER_LAUNCHER ${emscripten_env})
set(CMAKE_CXX_LINKER_LAUNCHER ${emscripten_env})

# -O2 rather than Release's -O3: the same frame time (the GPU work decides it), less build time.
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")
set(CMAKE_C_FLAGS_RELEASE "-O2 -DNDEBUG")

# Header-only Debian packages, seen through links: /usr/include itself must not be on the path
# (its glibc headers would shadow Emscripten's libc). stb for stb_image_write (core/png_web.cpp).
set(debian_headers ${CMAKE_BINARY_DIR}/debian-headers)
foreach(dir glm nlohmann CLI imgui stb)
  if(NOT EXISTS /usr/include/${dir})
    message(FATAL_ERROR "eggshade web: /usr/include/${dir} is missing (run make deps)")
  endif()
  file(MAKE_DIRECTORY ${debian_headers})
  file(CREATE_LINK /usr/include/${dir} ${debian_headers}/${dir} SYMBOLIC)
endforeach()

# Warnings as in the desktop build; C++ exceptions are how the core reports a user's mistake,
# so they are caught (Emscripten's default is to abort on a throw).
add_library(eggshade_web_flags INTERFACE)
target_compile_options(eggshade_web_flags INTERFACE -Wall -Wextra -Wpedantic -Wshadow -fexceptions
                       $<$<BOOL:${EGGSHADE_WERROR}>:-Werror>)
target_link_options(eggshade_web_flags INTERFACE -fexceptions)
target_include_directories(eggshade_web_flags SYSTEM INTERFACE ${debian_headers})
target_include_directories(eggshade_web_flags INTERFACE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(eggshade_web_flags INTERFACE GLM_FORCE_XYZW_ONLY EGGSHADE_VERSION="${PROJECT_VERSION}")

# Dear ImGui for the panel: the core sources from Debian's source package (make deps:
# tools/fetch-imgui-sources), the GLFW and OpenGL 3 backends as libimgui-dev ships them, the latter
# for GLSL ES 3.00 (1.86 picks ES 2 on Emscripten unless told; gl/webgl2.hpp's kGlslVersionLine
# initialises it with "#version 300 es"). With its test-engine hooks, which
# platform/imgui_items.cpp implements: where the panel's widgets are, for scripts and the tests.
set(EGGSHADE_IMGUI_SOURCES ${PROJECT_SOURCE_DIR}/.cache/imgui-1.86 CACHE PATH "Dear ImGui's core sources (make deps)")
if(NOT EXISTS ${EGGSHADE_IMGUI_SOURCES}/imgui.cpp OR NOT EXISTS ${EGGSHADE_IMGUI_SOURCES}/imgui_stdlib.cpp)
  message(FATAL_ERROR "eggshade web: Dear ImGui's core sources are not in ${EGGSHADE_IMGUI_SOURCES} (run make deps)")
endif()
set(imgui_backends /usr/share/doc/libimgui-dev/examples/backends)
add_library(eggshade_web_imgui STATIC
  ${EGGSHADE_IMGUI_SOURCES}/imgui.cpp ${EGGSHADE_IMGUI_SOURCES}/imgui_draw.cpp
  ${EGGSHADE_IMGUI_SOURCES}/imgui_tables.cpp ${EGGSHADE_IMGUI_SOURCES}/imgui_widgets.cpp
  ${EGGSHADE_IMGUI_SOURCES}/imgui_stdlib.cpp
  ${imgui_backends}/imgui_impl_glfw.cpp ${imgui_backends}/imgui_impl_opengl3.cpp
  ${PROJECT_SOURCE_DIR}/src/platform/imgui_items.cpp)
target_include_directories(eggshade_web_imgui SYSTEM PUBLIC ${debian_headers}/imgui ${debian_headers}/imgui/backends)
target_include_directories(eggshade_web_imgui PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_include_directories(eggshade_web_imgui SYSTEM PRIVATE ${debian_headers})
target_compile_definitions(eggshade_web_imgui PUBLIC IMGUI_IMPL_OPENGL_ES3 IMGUI_ENABLE_TEST_ENGINE)
target_compile_options(eggshade_web_imgui PRIVATE -fexceptions)

# src/core and src/gl as the desktop builds them, less what the browser cannot have: PNG files
# through zlib (core/png_web.cpp writes them, and the chunks of apng.cpp's animated PNGs, with stb
# instead), GIF files (libimagequant and giflib: core/gif_web.cpp refuses them), the GL loader
# and KHR_debug (gl/debug_webgl.cpp stands in for gl/debug.cpp). A new file there joins both
# builds by itself; the *_web.cpp files are the page's alone (src/core/CMakeLists.txt lists the
# desktop's).
file(GLOB web_core_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/core/*.cpp ${PROJECT_SOURCE_DIR}/src/gl/*.cpp)
list(REMOVE_ITEM web_core_sources ${PROJECT_SOURCE_DIR}/src/core/png.cpp ${PROJECT_SOURCE_DIR}/src/gl/debug.cpp
     ${PROJECT_SOURCE_DIR}/src/core/gif.cpp)
eggshade_embed_shaders(eggshade_shaders_embedded ${PROJECT_SOURCE_DIR}/shaders)
add_library(eggshade_web_core STATIC ${web_core_sources} ${eggshade_shaders_embedded})
target_link_libraries(eggshade_web_core PUBLIC eggshade_web_flags eggshade_web_imgui)
target_include_directories(eggshade_web_core SYSTEM PRIVATE ${debian_headers}/stb)

set(web_link_options
  -sUSE_GLFW=3 -sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2
  -sALLOW_MEMORY_GROWTH=1 -sENVIRONMENT=web
  # ccall: for eggshade_frame_stats() and the other hooks of web_main.cpp; ENV: the browser tests'
  # environment (window.eggshadeTestEnvironment in the shell)
  -sEXPORTED_RUNTIME_METHODS=ccall,ENV
  -sMINIFY_HTML=0  # Debian's emcc fails in minify_html at -O1 and above
  --shell-file ${PROJECT_SOURCE_DIR}/src/platform/browser_shell.html
  # The example scenes, where app/state/data_paths.cpp looks for them (XDG_DATA_DIRS's default).
  "SHELL:--embed-file ${PROJECT_SOURCE_DIR}/assets/scenes@/usr/share/eggshade/scenes"
  # The panel's fonts, subsets of fonts-dejavu-core's (cmake/FontSubset.cmake), where
  # platform/imgui_platform.cpp looks in the page. SHELL: keeps each option with its file (CMake
  # folds repeated options together otherwise).
  "SHELL:--embed-file ${CMAKE_BINARY_DIR}/page-fonts/DejaVuSans.ttf@/usr/share/eggshade/fonts/DejaVuSans.ttf"
  "SHELL:--embed-file ${CMAKE_BINARY_DIR}/page-fonts/DejaVuSansMono.ttf@/usr/share/eggshade/fonts/DejaVuSansMono.ttf")

# The platform as the page has it: the GLFW window (Emscripten's GLFW), ImGui's platform side and
# the page itself (platform/browser_page.cpp). Not the headless EGL context nor the heap policy.
# The window side's list is the desktop's own (src/platform/window_sources.cmake).
include(${PROJECT_SOURCE_DIR}/src/platform/window_sources.cmake)
list(TRANSFORM EGGSHADE_PLATFORM_WINDOW_SOURCES PREPEND ${PROJECT_SOURCE_DIR}/src/platform/)
add_library(
  eggshade_web_platform STATIC ${EGGSHADE_PLATFORM_WINDOW_SOURCES}
  ${PROJECT_SOURCE_DIR}/src/platform/browser_page.cpp ${PROJECT_SOURCE_DIR}/src/platform/browser_fullscreen.cpp
  ${PROJECT_SOURCE_DIR}/src/platform/browser_touch.cpp)
target_link_libraries(eggshade_web_platform PUBLIC eggshade_web_core)

# The app's rooms are built from their own CMakeLists.txt, as on the desktop (src/app/CMakeLists.txt),
# so that a file added to a room joins both builds: here the names the rooms link stand for the
# page's libraries (core and gl are one library here; CLI11's and nlohmann/json's headers are
# on eggshade_web_flags's path). The commands room has no place in a page (src/app/CMakeLists.txt
# leaves it out); the web room holds the page's file actions.
add_library(eggshade_core ALIAS eggshade_web_core)
add_library(eggshade_gl ALIAS eggshade_web_core)
add_library(eggshade_platform ALIAS eggshade_web_platform)
add_library(imgui_backends ALIAS eggshade_web_imgui)
add_library(PkgConfig::IMGUI ALIAS eggshade_web_imgui)
add_library(CLI11::CLI11 INTERFACE IMPORTED)
add_library(nlohmann_json::nlohmann_json INTERFACE IMPORTED)
set(EGGSHADE_HAVE_VIEWER ON)
add_subdirectory(${PROJECT_SOURCE_DIR}/src/app ${CMAKE_BINARY_DIR}/app)

# The page, and a page variant for the tests. Each is an executable named NAME.html in DIR.
function(eggshade_web_page target name dir dialect_source)
  add_executable(${target} ${PROJECT_SOURCE_DIR}/src/app/web/web_main.cpp ${dialect_source})
  target_link_libraries(${target} PRIVATE eggshade_app_loop eggshade_app_web eggshade_web_platform)
  target_link_options(${target} PRIVATE ${web_link_options})
  set_target_properties(${target} PROPERTIES OUTPUT_NAME ${name} SUFFIX .html RUNTIME_OUTPUT_DIRECTORY ${dir}
                        LINK_DEPENDS "${PROJECT_SOURCE_DIR}/src/platform/browser_shell.html;${page_fonts}")
  add_dependencies(${target} eggshade_web_fonts)
  # The .wasm's size into the page for its progress bar, and the .gz and .br copies that
  # `make serve-web` sends (tools/finish-page); the tests' pages need no copies (brotli is slow).
  set(copies)
  if(NOT dir STREQUAL EGGSHADE_WEB_SITE)
    set(copies --no-copies)
  endif()
  add_custom_command(TARGET ${target} POST_BUILD
                     COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/finish-page ${copies} ${dir}/${name}.html
                     VERBATIM)
endfunction()

eggshade_web_page(eggshade_web index ${EGGSHADE_WEB_SITE} ${PROJECT_SOURCE_DIR}/src/app/web/web_page_dialect.cpp)
# The same page with the shaders left as desktop GLSL (#version 330 core): the browser tests
# check that it fails with the compiler's message, i.e. that they would notice such a shader.
eggshade_web_page(eggshade_web_glsl330 glsl330 ${CMAKE_BINARY_DIR}/test-pages
                  ${PROJECT_SOURCE_DIR}/tests/web/glsl330_dialect.cpp)
