# The libFuzzer targets, run by tools/check-deep for a bounded time each, seeded: the scene parser
# (with the corpus of malformed scenes and a few valid ones), the command line's numbers, and
# the shader preprocessor against an in-memory directory (seeded with shaders/).
add_executable(fuzz_scene fuzz_scene.cpp)
add_executable(fuzz_cli fuzz_cli.cpp ${PROJECT_SOURCE_DIR}/src/app/cli.cpp ${PROJECT_SOURCE_DIR}/src/app/cli_numbers.cpp)
# shader_library.cpp is compiled here, instrumented; the embedded shaders come from eggshade_core
# (whose generated source only its own directory can build).
add_executable(fuzz_shaders fuzz_shaders.cpp ${PROJECT_SOURCE_DIR}/src/gl/shader_library.cpp)
foreach(target fuzz_scene fuzz_cli fuzz_shaders)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${target} PRIVATE eggshade_model)
endforeach()
target_link_libraries(fuzz_cli PRIVATE CLI11::CLI11)
target_link_libraries(fuzz_shaders PRIVATE eggshade_core)
# The model library itself is instrumented for coverage too.
target_compile_options(eggshade_model PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
