# The real viewer under Xvfb driven with xdotool (needs xvfb, xdotool, imagemagick, libx11-dev: `make deps`
# installs them).
add_executable(window_image_check window_image_check.cpp)
target_link_libraries(window_image_check PRIVATE eggshade_core eggshade_warnings nlohmann_json::nlohmann_json)
# The window manager's close button, which Xvfb has none of (libx11-dev).
find_package(X11)
if(X11_FOUND)
  add_executable(window_close window_close.cpp)
  target_link_libraries(window_close PRIVATE X11::X11 eggshade_warnings)
  # A file manager's drop (XDND), which xdotool cannot make.
  add_executable(xdnd_drop xdnd_drop.cpp)
  target_link_libraries(xdnd_drop PRIVATE X11::X11 eggshade_warnings)
endif()

set(_tools_missing "")
foreach(tool Xvfb xdotool import)
  find_program(EGGSHADE_TOOL_${tool} ${tool})
  if(NOT EGGSHADE_TOOL_${tool})
    list(APPEND _tools_missing ${tool})
  endif()
endforeach()
if(NOT X11_FOUND)
  list(APPEND _tools_missing libx11-dev)
endif()

add_test(NAME window_no_display
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_no_display.sh $<TARGET_FILE:eggshade>)
set_tests_properties(window_no_display PROPERTIES LABELS window)

# Every case_NAME() function in window_cases.sh and cases/*.sh is the test window_NAME (the
# names are written once, in the scripts).
file(GLOB _window_case_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cases/*.sh)
set(_window_cases "")
foreach(file ${CMAKE_CURRENT_SOURCE_DIR}/window_cases.sh ${_window_case_files})
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${file})
  file(STRINGS ${file} _lines REGEX "^case_[a-z0-9_]+\\(\\)")
  foreach(line ${_lines})
    string(REGEX REPLACE "^case_([a-z0-9_]+)\\(\\).*" "\\1" name "${line}")
    list(APPEND _window_cases ${name})
  endforeach()
endforeach()
list(LENGTH _window_cases _window_case_count)
if(_window_case_count LESS 20)
  message(FATAL_ERROR "eggshade: only ${_window_case_count} window cases found in tests/window")
endif()

foreach(case ${_window_cases})
  if(_tools_missing)
    add_test(NAME window_${case}
             COMMAND sh -c "echo 'missing ${_tools_missing} (run make deps)'; exit 1")
    message(WARNING "eggshade: window tests fail: missing ${_tools_missing} (run make deps)")
  else()
    add_test(NAME window_${case}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_window_test.sh ${case} $<TARGET_FILE:eggshade>
                     $<TARGET_FILE:window_image_check> ${CMAKE_CURRENT_BINARY_DIR}/work/${case})
  endif()
  # One window test at a time: each draws with llvmpipe on a 2-core machine, and they time input.
  set_tests_properties(window_${case} PROPERTIES RESOURCE_LOCK xvfb TIMEOUT 300 LABELS window)
endforeach()
