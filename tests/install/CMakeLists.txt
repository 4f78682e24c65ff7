# The installed program (docs/install.md): where it finds its data, and the tree that
# `cmake --install` makes, checked file by file against the program's own --help.
add_executable(data_paths_tests test_data_paths.cpp)
target_link_libraries(data_paths_tests PRIVATE eggshade_app_state eggshade_warnings GTest::gtest_main)
target_compile_definitions(data_paths_tests PRIVATE EGGSHADE_BUILD_DIR="${CMAKE_BINARY_DIR}")
gtest_discover_tests(data_paths_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# Installs into a temporary prefix and checks the tree: the files and their modes, the binary
# runs (moved elsewhere, from any directory) and finds its scenes, the desktop entry validates,
# the manual page names every subcommand and option the help lists, bash completion loads and
# completes what the help lists.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME install_tree
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_install.py
                 --build ${CMAKE_BINARY_DIR} --source ${PROJECT_SOURCE_DIR}
                 --work ${CMAKE_CURRENT_BINARY_DIR}/work
                 --project-version ${PROJECT_VERSION})
set_tests_properties(install_tree PROPERTIES TIMEOUT 300 LABELS gl)  # the installed binary renders
