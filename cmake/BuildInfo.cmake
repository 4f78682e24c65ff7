# eggshade: what this build is and where its installed data lie, read once at configure time and
# written into one generated source (src/app/state/build_info.cpp.in), so that a new commit recompiles
# one file. docs/install.md describes the result (eggshade --version, the package's version).
#
# From a git clone: the commit (12 hex digits) and its date, and a package version
# VERSION+gitYYYYMMDD.HHMMSS.COMMIT (UTC commit time, so versions of later commits sort later), or
# plain VERSION when HEAD is tagged vVERSION. Elsewhere (a tarball, no git): VERSION alone.
# Nothing depends on the time of the build, so two builds of one commit are the same; CMake
# reconfigures only when HEAD moves (a commit, a checkout), never on every build.
include(GNUInstallDirs)

set(EGGSHADE_GIT_COMMIT "")
set(EGGSHADE_GIT_COMMIT_DATE "")
set(EGGSHADE_GIT_COMMIT_EPOCH "")
set(EGGSHADE_PACKAGE_VERSION "${PROJECT_VERSION}")
find_package(Git QUIET)
if(GIT_FOUND)
  # Only when the source directory is the top of a clone: a tarball unpacked inside some other
  # repository must not take that repository's commit.
  execute_process(COMMAND "${GIT_EXECUTABLE}" rev-parse --show-toplevel --absolute-git-dir
                  WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
                  RESULT_VARIABLE _rc OUTPUT_VARIABLE _git_dirs ERROR_QUIET
                  OUTPUT_STRIP_TRAILING_WHITESPACE)
  string(REPLACE "\n" ";" _git_dirs "${_git_dirs}")
  list(LENGTH _git_dirs _n)
  if(_rc EQUAL 0 AND _n EQUAL 2)
    list(GET _git_dirs 0 _toplevel)
    list(GET _git_dirs 1 _git_dir)
    file(REAL_PATH "${_toplevel}" _toplevel)
    file(REAL_PATH "${PROJECT_SOURCE_DIR}" _source)
    if(_toplevel STREQUAL _source)
      execute_process(COMMAND "${CMAKE_COMMAND}" -E env TZ=UTC
                              "${GIT_EXECUTABLE}" -c log.showSignature=false log -1
                              "--date=format-local:%Y-%m-%d %Y%m%d.%H%M%S" --format=%H%n%ct%n%cd
                      WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
                      RESULT_VARIABLE _rc OUTPUT_VARIABLE _head ERROR_QUIET
                      OUTPUT_STRIP_TRAILING_WHITESPACE)
      if(_rc EQUAL 0 AND _head MATCHES "^([0-9a-f]+)\n([0-9]+)\n([0-9-]+) ([0-9.]+)$")
        string(SUBSTRING "${CMAKE_MATCH_1}" 0 12 EGGSHADE_GIT_COMMIT)
        set(EGGSHADE_GIT_COMMIT_EPOCH "${CMAKE_MATCH_2}")
        set(EGGSHADE_GIT_COMMIT_DATE "${CMAKE_MATCH_3}")
        set(_stamp "${CMAKE_MATCH_4}")
        execute_process(COMMAND "${GIT_EXECUTABLE}" describe --tags --exact-match
                                --match "v${PROJECT_VERSION}" HEAD
                        WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
                        RESULT_VARIABLE _tagged OUTPUT_QUIET ERROR_QUIET)
        if(NOT _tagged EQUAL 0)
          set(EGGSHADE_PACKAGE_VERSION "${PROJECT_VERSION}+git${_stamp}.${EGGSHADE_GIT_COMMIT}")
        endif()
        # HEAD's reflog changes whenever HEAD moves, HEAD itself when a branch is checked out,
        # the branch's ref on a commit (the reflog may be switched off; refs may be packed).
        set(_watch "${_git_dir}/HEAD" "${_git_dir}/logs/HEAD")
        execute_process(COMMAND "${GIT_EXECUTABLE}" rev-parse --git-common-dir --symbolic-full-name HEAD
                        WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
                        OUTPUT_VARIABLE _refs ERROR_QUIET OUTPUT_STRIP_TRAILING_WHITESPACE)
        string(REPLACE "\n" ";" _refs "${_refs}")
        list(LENGTH _refs _n)
        if(_n EQUAL 2)
          list(GET _refs 0 _common)
          list(GET _refs 1 _ref)
          get_filename_component(_common "${_common}" ABSOLUTE BASE_DIR "${PROJECT_SOURCE_DIR}")
          list(APPEND _watch "${_common}/${_ref}" "${_common}/packed-refs")
        endif()
        foreach(_f IN LISTS _watch)
          if(EXISTS "${_f}")
            set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${_f}")
          endif()
        endforeach()
      endif()
    endif()
  endif()
endif()
if(EGGSHADE_GIT_COMMIT)
  message(STATUS "eggshade ${PROJECT_VERSION}, commit ${EGGSHADE_GIT_COMMIT} (${EGGSHADE_GIT_COMMIT_DATE})")
else()
  message(STATUS "eggshade ${PROJECT_VERSION} (not a git clone: no commit recorded)")
endif()

# Where the data lie relative to the installed binary (bin/ -> share/eggshade), so that an
# installed tree can be moved as a whole: src/app/state/data_paths.cpp looks there first.
file(RELATIVE_PATH EGGSHADE_DATA_DIR_FROM_BINARY "/prefix/${CMAKE_INSTALL_BINDIR}"
     "/prefix/${CMAKE_INSTALL_DATADIR}/eggshade")
if(IS_ABSOLUTE "${CMAKE_INSTALL_BINDIR}" OR IS_ABSOLUTE "${CMAKE_INSTALL_DATADIR}")
  file(RELATIVE_PATH EGGSHADE_DATA_DIR_FROM_BINARY "${CMAKE_INSTALL_FULL_BINDIR}"
       "${CMAKE_INSTALL_FULL_DATADIR}/eggshade")
endif()

# The build tree mirrors that layout beside build/eggshade: build/share/eggshade/scenes is a link
# to the source's assets/scenes, so the viewer run from build/ finds the examples being edited.
file(MAKE_DIRECTORY "${CMAKE_BINARY_DIR}/share/eggshade")
file(CREATE_LINK "${PROJECT_SOURCE_DIR}/assets/scenes" "${CMAKE_BINARY_DIR}/share/eggshade/scenes" SYMBOLIC)

# Compiled into eggshade_app_state (src/app/state/CMakeLists.txt), beside src/app/state/build_info.hpp.
set(EGGSHADE_BUILD_INFO_SOURCE "${CMAKE_BINARY_DIR}/generated/build_info.cpp")
configure_file("${PROJECT_SOURCE_DIR}/src/app/state/build_info.cpp.in" "${EGGSHADE_BUILD_INFO_SOURCE}" @ONLY)
