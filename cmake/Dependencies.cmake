# How eggshade finds each third-party dependency: all come from Debian packages (see
# third_party/README.md); nothing is downloaded and no third-party source is copied in.
find_package(PkgConfig REQUIRED)
find_package(glm REQUIRED CONFIG)                 # libglm-dev
find_package(nlohmann_json 3.10 REQUIRED CONFIG)  # nlohmann-json3-dev
find_package(CLI11 REQUIRED CONFIG)               # libcli11-dev
find_package(OpenGL REQUIRED COMPONENTS EGL OpenGL) # libegl-dev, libopengl-dev (GLVND)
find_package(ZLIB REQUIRED)                       # zlib1g-dev
find_package(GIF 5 REQUIRED)                      # libgif-dev: animated GIFs (core/gif.cpp)
find_package(Threads REQUIRED)                    # the mesh is generated on all cores at large N

# stb (libstb-dev): stb_image (PNG reading) is compiled into libstb, only headers are ours to
# include. PNG writing uses zlib (zlib1g-dev) directly: see src/core/png.cpp for why.
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
add_library(stb::stb ALIAS PkgConfig::STB)
# libimagequant-dev: the GIF frames' palettes and dithering (core/gif.cpp).
pkg_check_modules(IMAGEQUANT REQUIRED IMPORTED_TARGET imagequant)
add_library(EGL::EGL ALIAS OpenGL::EGL)

# glad 2 (python3-glad): the GL 3.3 core loader plus the extensions we use, generated offline
# (--reproducible uses the specification files shipped in the package) into the build tree.
find_program(GLAD_EXECUTABLE glad REQUIRED)
set(GLAD_API "gl:core=3.3")
set(GLAD_EXTENSIONS "GL_KHR_debug")
set(GLAD_OUT ${CMAKE_BINARY_DIR}/glad)
add_custom_command(
  OUTPUT ${GLAD_OUT}/src/gl.c ${GLAD_OUT}/include/glad/gl.h
  COMMAND ${GLAD_EXECUTABLE} --quiet --reproducible --api ${GLAD_API}
          --extensions ${GLAD_EXTENSIONS} --out-path ${GLAD_OUT} c
  COMMENT "Generating the glad GL loader (${GLAD_API} + ${GLAD_EXTENSIONS})"
  VERBATIM)
add_library(glad_gl STATIC ${GLAD_OUT}/src/gl.c)
target_include_directories(glad_gl SYSTEM PUBLIC ${GLAD_OUT}/include)
target_link_libraries(glad_gl PUBLIC ${CMAKE_DL_LIBS})
set_target_properties(glad_gl PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The viewer's dependencies are optional at configure time so that a missing one is reported
# clearly (`eggshade view` then says what is missing) instead of failing the whole build.
find_package(glfw3 3.3 CONFIG QUIET)              # libglfw3-dev
pkg_check_modules(IMGUI QUIET IMPORTED_TARGET imgui)  # libimgui-dev (requires stb)
pkg_check_modules(FONTCONFIG QUIET IMPORTED_TARGET fontconfig)  # libfontconfig-dev: finds the panel's font
set(IMGUI_BACKENDS_DIR /usr/share/doc/libimgui-dev/examples/backends
    CACHE PATH "Where Debian's libimgui-dev ships the backend sources")
if(glfw3_FOUND AND IMGUI_FOUND AND FONTCONFIG_FOUND AND EXISTS ${IMGUI_BACKENDS_DIR}/imgui_impl_glfw.cpp)
  set(EGGSHADE_HAVE_VIEWER ON)
  # Debian ships the backends as sources only; we compile them with our loader and GLFW.
  add_library(imgui_backends STATIC
    ${IMGUI_BACKENDS_DIR}/imgui_impl_glfw.cpp
    ${IMGUI_BACKENDS_DIR}/imgui_impl_opengl3.cpp)
  target_include_directories(imgui_backends SYSTEM PUBLIC /usr/include/imgui/backends)
  target_link_libraries(imgui_backends PUBLIC PkgConfig::IMGUI glfw)
else()
  set(EGGSHADE_HAVE_VIEWER OFF)
  message(WARNING "eggshade: the viewer needs libglfw3-dev, libimgui-dev and libfontconfig-dev (run `make deps`); "
                  "building the headless commands only")
endif()
