# The libFuzzer targets, run by tools/check-deep for a bounded time each, seeded: the scene parser
# (with the corpus of malformed scenes and a few valid ones), the command line's numbers, and
# the shader preprocessor against an in-memory directory (seeded with shaders/), the font
# checks, each font they accept built into an atlas by Debian's Dear ImGui (seeded with tiny_font.py's font and
# DejaVu Sans), and the recent-files list's reader (its escapes round-trip any name).
add_executable(fuzz_scene fuzz_scene.cpp)
add_executable(fuzz_cli fuzz_cli.cpp)
add_executable(fuzz_shaders fuzz_shaders.cpp)
add_executable(fuzz_font fuzz_font.cpp)
add_executable(fuzz_recent fuzz_recent.cpp)
foreach(target fuzz_scene fuzz_cli fuzz_shaders fuzz_font fuzz_recent)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
target_link_libraries(fuzz_scene PRIVATE eggshade_core)
target_link_libraries(fuzz_cli PRIVATE eggshade_app_cli)     # parseCommandLine, parseDecimalInteger
target_link_libraries(fuzz_shaders PRIVATE eggshade_gl)    # ShaderLibrary and the embedded shaders
target_link_libraries(fuzz_font PRIVATE eggshade_core PkgConfig::IMGUI)  # the font checks, Debian's ImGui and libstb
target_link_libraries(fuzz_recent PRIVATE eggshade_app_state)  # parseRecentFiles, formatRecentFiles
# The libraries the targets exercise are instrumented for coverage too.
foreach(library eggshade_core eggshade_gl eggshade_app_state eggshade_app_cli)
  target_compile_options(${library} PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
endforeach()
