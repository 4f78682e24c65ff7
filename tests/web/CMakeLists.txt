# The browser tests (make test builds the page first: `make web`): headless Chromium on
# SwiftShader driven through the DevTools protocol by browser_test.py, the page's images
# compared with `eggshade render` by web_image_check. Chromium and python3-websocket come from
# `make deps`; a missing one fails these tests rather than skipping them.
set(EGGSHADE_WEB_DIR ${PROJECT_SOURCE_DIR}/build-web CACHE PATH "The browser build (make web writes it)")

add_executable(web_image_check web_image_check.cpp)
target_link_libraries(web_image_check PRIVATE eggshade_core eggshade_warnings)

# make serve-web's server (tools/web_server.py), which the browser tests serve with: its choice of
# the precompressed copies and its headers, without a browser (CPU only).
add_test(NAME web_server COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/web_server_test.py)
set_tests_properties(web_server PROPERTIES LABELS unit)

find_program(EGGSHADE_CHROMIUM chromium)
set(_browser_test /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/browser_test.py)
foreach(case ready matches_render keys compare panel files examples link address phone turned scene_hash bad_values glsl330 shaders
             analytic_side lobe slice presentation progressive equation export
             page_shortcuts page_menus page_language context_loss weight)
  if(NOT EGGSHADE_CHROMIUM)
    add_test(NAME web_${case} COMMAND sh -c "echo 'chromium is missing (run make deps)'; exit 1")
  else()
    add_test(NAME web_${case}
             COMMAND ${_browser_test} ${case} --site ${EGGSHADE_WEB_DIR} --test-pages ${EGGSHADE_WEB_DIR}/cmake/test-pages
                     --eggshade $<TARGET_FILE:eggshade> --image-check $<TARGET_FILE:web_image_check>
                     --chromium ${EGGSHADE_CHROMIUM} --work ${CMAKE_CURRENT_BINARY_DIR}/work/${case})
  endif()
  # One browser at a time: SwiftShader rasterises on the CPU, which the machine has two of.
  set_tests_properties(web_${case} PROPERTIES RESOURCE_LOCK chromium TIMEOUT 180 LABELS web)
endforeach()
