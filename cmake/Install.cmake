# eggshade: what `cmake --install build --prefix P` puts where (docs/install.md), and the Debian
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

# The documentation: the front page (README.md) and the manual's pages (docs/*.md) with the figures
# they show, so that they read whole offline and their links between them hold (tests/docs checks
# that a page links nothing else), the licence, and the copyright file naming the licences of what
# the binary contains.
install(FILES README.md LICENSE docs/copyright DESTINATION "${CMAKE_INSTALL_DOCDIR}")
file(GLOB _doc_pages CONFIGURE_DEPENDS RELATIVE "${PROJECT_SOURCE_DIR}" "${PROJECT_SOURCE_DIR}/docs/*.md")
install(FILES ${_doc_pages} DESTINATION "${CMAKE_INSTALL_DOCDIR}/docs")
foreach(_page IN ITEMS README.md ${_doc_pages})
  file(READ "${_page}" _text)
  get_filename_component(_page_dir "${PROJECT_SOURCE_DIR}/${_page}" DIRECTORY)
  # Markdown images, ![text](path.png) (or .gif); the brackets become <> first, as CMake's lists treat
  # square brackets specially.
  string(REPLACE "[" "<" _text "${_text}")
  string(REPLACE "]" ">" _text "${_text}")
  string(REGEX MATCHALL "!<[^>]*>\\([^)]+\\.(png|gif)\\)" _figures "${_text}")
  foreach(_figure IN LISTS _figures)
    string(REGEX REPLACE "^.*\\((.*)\\)$" "\\1" _figure "${_figure}")
    if(_figure MATCHES "^[a-z]+:")
      continue()
    endif()
    get_filename_component(_file "${_figure}" ABSOLUTE BASE_DIR "${_page_dir}")
    file(RELATIVE_PATH _figure "${PROJECT_SOURCE_DIR}" "${_file}")
    if(EXISTS "${_file}" AND NOT _figure MATCHES "^\\.\\.")
      get_filename_component(_dir "${_figure}" DIRECTORY)
      install(FILES "${_figure}" DESTINATION "${CMAKE_INSTALL_DOCDIR}/${_dir}")
    endif()
  endforeach()
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/${_page}")
endforeach()

include(cmake/Package.cmake)
