# The scene parser's fuzz target; run by tools/check-deep for a bounded time, seeded with the
# corpus of malformed scenes and a few valid ones.
add_executable(fuzz_scene fuzz_scene.cpp)
target_compile_options(fuzz_scene PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(fuzz_scene PRIVATE -fsanitize=fuzzer,address,undefined)
# The core library itself is instrumented for coverage too.
target_compile_options(eggshade_core PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
target_link_libraries(fuzz_scene PRIVATE eggshade_core)
