# eggshade: what `cmake --install build --prefix P` puts where (README "Install"), and the Debian
# package that `make package` makes of the same tree (cmake/Package.cmake). The paths are
# GNUInstallDirs' (bin, share, share/man, share/doc/eggshade under P); nothing is installed that
# the program does not use or a desktop does not look for.
include(GNUInstallDirs)

# The program: self-contained, the shaders are embedded (cmake/EmbedShaders.cmake).
install(TARGETS eggshade RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")

# The example scenes, where src/app/state/data_paths.cpp looks for them beside the binary.
install(DIRECTORY assets/scenes/ DESTINATION "${CMAKE_INSTALL_DATADIR}/eggshade/scenes"
        FILES_MATCHING PATTERN "*.json")

# The desktop entry and its icon in the hicolor theme (docs/make-icons.sh makes them).
install(FILES assets/eggshade.desktop DESTINATION "${CMAKE_INSTALL_DATADIR}/applications")
foreach(size 16 22 24 32 48 64 128 256 512)
  install(FILES assets/icons/eggshade-${size}.png RENAME eggshade.png
          DESTINATION "${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps")
endforeach()
install(FILES assets/icons/eggshade.svg DESTINATION "${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps")

# The manual page, with the project's version filled in, and bash completion.
configure_file(docs/eggshade.1.in "${CMAKE_BINARY_DIR}/eggshade.1" @ONLY)
install(FILES "${CMAKE_BINARY_DIR}/eggshade.1" DESTINATION "${CMAKE_INSTALL_MANDIR}/man1")
install(FILES assets/bash-completion/eggshade
        DESTINATION "${CMAKE_INSTALL_DATADIR}/bash-completion/completions")

# The documentation: the README with the figures it shows (so that it reads whole offline), the
# licence, and the copyright file naming the licences of what the binary contains.
install(FILES README.md LICENSE docs/copyright DESTINATION "${CMAKE_INSTALL_DOCDIR}")
file(READ README.md _readme)
# Markdown images, ![text](path.png); the brackets become <> first, as CMake's lists treat
# square brackets specially.
string(REPLACE "[" "<" _readme "${_readme}")
string(REPLACE "]" ">" _readme "${_readme}")
string(REGEX MATCHALL "!<[^>]*>\\([^)]+\\.png\\)" _figures "${_readme}")
foreach(_figure IN LISTS _figures)
  string(REGEX REPLACE "^.*\\((.*)\\)$" "\\1" _figure "${_figure}")
  if(NOT _figure MATCHES "^[a-z]+:" AND EXISTS "${PROJECT_SOURCE_DIR}/${_figure}")
    get_filename_component(_dir "${_figure}" DIRECTORY)
    install(FILES "${_figure}" DESTINATION "${CMAKE_INSTALL_DOCDIR}/${_dir}")
  endif()
endforeach()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/README.md")

include(cmake/Package.cmake)
