# eggshade: build of the core library, the executable, the tests and the benchmarks.
cmake_minimum_required(VERSION 3.25)
project(eggshade VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(EGGSHADE_WERROR "Treat compiler warnings as errors (CI turns this on)" OFF)
option(EGGSHADE_BUILD_TESTS "Build the test suite" ON)

# Warnings are a property of our own targets, never of third-party code.
add_library(eggshade_warnings INTERFACE)
target_compile_options(eggshade_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                       $<$<BOOL:${EGGSHADE_WERROR}>:-Werror>)

# Sanitizers (make check-deep): carried by the same interface target, so exactly our own code is
# instrumented and every executable of ours links the runtimes.
option(EGGSHADE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(EGGSHADE_SANITIZE)
  target_compile_options(eggshade_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                         -fno-sanitize-recover=undefined)
  target_link_options(eggshade_warnings INTERFACE -fsanitize=address,undefined)
endif()
# libFuzzer target for the scene parser (needs clang): tests/fuzz.
option(EGGSHADE_FUZZ "Build the libFuzzer target fuzz_scene (configure with CXX=clang++)" OFF)

# Who sees a library's headers: what links it, alone. Each library puts its own folder (or single
# headers of another, named here) on the include path of what links it, through a root of links
# in the build tree, never all of src/: a file that includes a folder its library does not link
# fails to compile (docs/architecture.md, "Layers and rooms"; tests/support/check_layers.py checks
# the includes against the same rules).
function(eggshade_publish_headers target)
  set(root ${CMAKE_BINARY_DIR}/include-roots/${target})
  foreach(path ${ARGN})
    get_filename_component(parent ${root}/${path} DIRECTORY)
    file(MAKE_DIRECTORY ${parent})
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/src/${path} ${root}/${path} SYMBOLIC)
  endforeach()
  target_include_directories(${target} PUBLIC ${root})
endfunction()

if(EMSCRIPTEN)  # the browser build (make web): all of it is in cmake/Web.cmake
  include(cmake/Web.cmake)
  return()
endif()

include(cmake/Dependencies.cmake)
include(cmake/EmbedShaders.cmake)
include(cmake/BuildInfo.cmake)  # version, commit, where the installed data lie: src/app's build_info.cpp

# --- The layers, each a library of its own folder, depending one way: core <- gl <- app, and
# platform <- app (docs/architecture.md) -------------------------------------------------------
add_subdirectory(src/core)
add_subdirectory(src/gl)
add_subdirectory(src/platform)
add_subdirectory(src/app)

# The executable: one file that glues the layers together.
add_executable(eggshade src/main.cpp)
target_link_libraries(eggshade PRIVATE eggshade_app_commands eggshade_platform eggshade_warnings)

if(EGGSHADE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

option(EGGSHADE_BUILD_BENCH "Build the benchmarks (make bench; needs libbenchmark-dev and the tests)" ON)
if(EGGSHADE_BUILD_BENCH AND EGGSHADE_BUILD_TESTS)
  add_subdirectory(bench)
endif()

# What `cmake --install` installs, and the Debian package of it (`make package`).
include(cmake/Install.cmake)
