# Tests, in folders by what they need (docs/architecture.md, "Tests"), each test labelled so:
#   unit/    CPU only (label unit): one executable per library it tests, core_tests, state_tests,
#            cli_tests, panel_tests
#   gl/      a headless GL context (EGL, llvmpipe here; label gl): image tests against oracles,
#            soak; cli/, corpus/, atomic/, install/: the installed command's behaviour (it renders)
#   window/  the real viewer under Xvfb (label window)
#   web/     the browser page (make web) in headless Chromium (label web)
# `labels` checks that every test has exactly one of the four.
find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(core_tests
  unit/test_animation.cpp
  unit/test_camera.cpp
  unit/test_damage.cpp
  unit/test_egg.cpp
  unit/test_equation.cpp
  unit/test_frame_plan.cpp
  unit/test_font_check.cpp
  unit/test_image.cpp
  unit/test_json_text.cpp
  unit/test_light_markers.cpp
  unit/test_lighting.cpp
  unit/test_lobe.cpp
  unit/test_obj_export.cpp
  unit/test_progressive.cpp
  unit/test_scene_json.cpp
  unit/test_slice.cpp
  unit/test_terms_and_names.cpp
  unit/test_terminal_text.cpp
)
target_link_libraries(core_tests PRIVATE eggshade_core eggshade_warnings nlohmann_json::nlohmann_json GTest::gtest_main
                      GIF::GIF)  # no GL; giflib's decoder reads the GIFs back
gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# Shared by the GL tests and the benchmarks: one debug GL context per test program, comparisons
# that write images on failure, Mesa's fixed-function pipeline as an independent oracle, and a
# harness that runs lighting.glsl at chosen points.
add_library(eggshade_test_support STATIC support/gl_test.cpp support/fixed_function.cpp
            support/fixed_function_lighting.cpp support/glsl_lighting.cpp support/legacy_target.cpp)
target_include_directories(eggshade_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# glad_gl: the GL tests call GL themselves (eggshade_gl keeps its GL headers to itself).
target_link_libraries(eggshade_test_support PUBLIC eggshade_gl glad_gl eggshade_platform GTest::gtest OpenGL::OpenGL
                      OpenGL::EGL PRIVATE eggshade_warnings)
target_compile_definitions(eggshade_test_support PRIVATE
  EGGSHADE_TEST_SUPPORT_SHADERS="${CMAKE_CURRENT_SOURCE_DIR}/support/shaders")

add_executable(image_tests
  gl/test_comparison.cpp
  gl/test_fixed_function_parity.cpp
  gl/test_glsl_egg.cpp
  gl/test_glsl_lighting.cpp
  gl/test_lessons.cpp
  gl/test_phong_accuracy.cpp
  gl/test_semantics.cpp
  gl/test_probe_and_terms.cpp
  gl/test_shader_reload.cpp
  gl/test_equation.cpp
  gl/test_glsl_dialect.cpp
  gl/test_shader_library.cpp
  gl/test_slice.cpp
)
target_link_libraries(image_tests PRIVATE eggshade_test_support eggshade_app_state eggshade_warnings GTest::gtest_main)
target_compile_definitions(image_tests PRIVATE EGGSHADE_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders")
gtest_discover_tests(image_tests DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "EGGSHADE_TEST_FAILURES=${CMAKE_BINARY_DIR}/test-failures" LABELS gl)

# Long run: thousands of changing frames, memory and GL object counts stable (a few seconds).
add_executable(soak_test gl/test_soak.cpp)
target_link_libraries(soak_test PRIVATE eggshade_test_support eggshade_warnings GTest::gtest_main)
gtest_discover_tests(soak_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS gl)

# The command line's parsers (app/cli): the browser page's address (page_options.cpp, with the
# command line's parser), the decimal-only integers (cli_numbers.cpp), "did you mean" and the
# help's wrapping (cli_text.cpp). CPU only.
add_executable(cli_tests unit/test_page_options.cpp unit/test_cli_numbers.cpp unit/test_cli_text.cpp)
target_link_libraries(cli_tests PRIVATE eggshade_app_cli eggshade_warnings GTest::gtest_main)
gtest_discover_tests(cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
# The panel's code shows no literal words: every string goes through the message table.
add_test(NAME panel_strings COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/support/panel_strings.py
                                    ${PROJECT_SOURCE_DIR}/src/app)
# Every #include of src/ keeps the layer rules of docs/architecture.md "Layers and rooms"
# (eggshade's folders and the third-party libraries), with no include cycle.
add_test(NAME layers COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/support/check_layers.py ${PROJECT_SOURCE_DIR})
# Every test has exactly one of the labels unit, gl, window, web (what it needs to run).
add_test(NAME labels COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/support/check_labels.py ${CMAKE_CTEST_COMMAND}
                             ${CMAKE_BINARY_DIR})
# The page's font subsets (cmake/FontSubset.cmake, built here as in the page) hold every character
# that the interface's strings and the example scenes use.
include(${PROJECT_SOURCE_DIR}/cmake/FontSubset.cmake)
eggshade_page_fonts(page_fonts ${CMAKE_CURRENT_BINARY_DIR}/page-fonts page_font_files)
add_test(NAME page_glyphs COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/support/page_glyphs.py
                                  ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/assets/scenes ${page_font_files})
set_tests_properties(panel_strings layers labels page_glyphs PROPERTIES LABELS unit)

# The documentation: every link and anchor between README.md and docs/*.md resolves to what is
# installed with them, every citation of a page and section in the tree names one that exists, and
# the counts the prose states are the code's constants (tests/docs/check_docs.py). CPU only.
add_test(NAME docs_links COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_docs.py ${PROJECT_SOURCE_DIR}
                                 $<TARGET_FILE:eggshade>)
set_tests_properties(docs_links PROPERTIES LABELS unit)

# The command line as users and scripts call it (exit codes, one-line errors, atomic output).
add_test(NAME cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_cli.sh $<TARGET_FILE:eggshade>)
# `eggshade render --animate`: GIF and APNG files read back, their frames against `render`.
add_test(NAME cli_animate COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_animate_cli.sh $<TARGET_FILE:eggshade>)
# `eggshade slice`: its JSON, its plot, its usage errors.
add_test(NAME cli_slice COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_slice_cli.sh $<TARGET_FILE:eggshade>)

# Malformed and hostile scene files: exit 1 and one precise line each, no crash, no output.
add_test(NAME scene_corpus COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/corpus/run_corpus.sh $<TARGET_FILE:eggshade>)

# Atomic output under a full disk, a killed process and a read-only directory.
add_test(NAME atomic_output COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/atomic/test_atomic_output.sh $<TARGET_FILE:eggshade>)
# They run `eggshade render` and the other commands: a headless GL context.
set_tests_properties(cli cli_slice cli_animate scene_corpus atomic_output PROPERTIES LABELS gl)

# The viewer's state without a window (app/state, CPU only): its input and commands, undo, the
# config and recent files, the words on the canvas, drops, toasts, rigs, the file browser, the
# message table and the controls table (with the docs' key table); then the window under Xvfb.
add_executable(state_tests unit/test_viewer_state.cpp unit/test_viewer_views.cpp unit/test_viewer_files.cpp
               unit/test_viewer_commands.cpp unit/test_file_actions.cpp
               unit/test_viewer_config.cpp
               unit/test_canvas_words.cpp unit/test_recent_files.cpp unit/test_dropped_files.cpp
               unit/test_toasts.cpp unit/test_undo_history.cpp unit/test_light_rigs.cpp unit/test_file_browser.cpp
               unit/test_messages.cpp unit/test_controls.cpp unit/test_presentation.cpp
               unit/test_animation_export.cpp unit/test_equation_editor.cpp)
target_link_libraries(state_tests PRIVATE eggshade_app_state eggshade_warnings GTest::gtest_main)
# The page whose key table must be the controls table (Controls.TheKeyTableOfTheDocsIsTheTable).
target_compile_definitions(state_tests PRIVATE EGGSHADE_KEYS_PAGE="${PROJECT_SOURCE_DIR}/docs/viewer.md")
gtest_discover_tests(state_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
if(EGGSHADE_HAVE_VIEWER)
  # The panel (app/panel): its damage works on Dear ImGui's draw lists, its field focus on
  # Dear ImGui frames without drawing them; and the pointer the platform shows ImGui (CPU only).
  add_executable(panel_tests unit/test_panel_damage.cpp unit/test_field_focus.cpp unit/test_imgui_pointer.cpp)
  target_link_libraries(panel_tests PRIVATE eggshade_app_panel eggshade_platform eggshade_warnings GTest::gtest_main)
  gtest_discover_tests(panel_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
  add_subdirectory(window)
else()
  # Not skipped quietly: a build without the viewer fails this test and says why.
  add_test(NAME window_viewer_built
           COMMAND sh -c "echo 'eggshade was built without the viewer (run make deps)'; exit 1")
  set_tests_properties(window_viewer_built PROPERTIES LABELS window)
endif()

add_subdirectory(web)  # the browser page (make web) in headless Chromium

# The installed program: its data paths, and the tree of `cmake --install` (docs/install.md).
add_subdirectory(install)

if(EGGSHADE_FUZZ)
  add_subdirectory(fuzz)
endif()
