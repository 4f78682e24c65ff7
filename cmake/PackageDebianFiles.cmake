# Run by cpack (CPACK_PRE_BUILD_SCRIPTS) in the Debian package's staging tree: what Debian's
# policy asks of a package beyond the install tree of cmake/Install.cmake. The manual page is
# compressed, and the package gets the changelog.gz that a native package carries; both with
# gzip -9n (no name, no time stamp), dated by SOURCE_DATE_EPOCH (cmake/Package.cmake), so
# that packaging one commit twice gives the same files. The licence is in the copyright file,
# so LICENSE is not carried twice; the stripped binary loses the sections dh_strip removes.
set(_root "${CPACK_TEMPORARY_DIRECTORY}${CPACK_PACKAGING_INSTALL_PREFIX}")
set(_doc "${_root}/share/doc/eggshade")
if(NOT EXISTS "${_doc}/copyright")
  message(FATAL_ERROR "eggshade: no ${_doc}/copyright in the staging tree")
endif()

function(eggshade_gzip file)
  execute_process(COMMAND gzip -9nf "${file}" RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "eggshade: gzip ${file} failed")
  endif()
  file(CHMOD "${file}.gz" PERMISSIONS OWNER_READ OWNER_WRITE GROUP_READ WORLD_READ)
endfunction()

eggshade_gzip("${_root}/share/man/man1/eggshade.1")
file(REMOVE "${_doc}/LICENSE")
find_program(_strip strip REQUIRED)
execute_process(COMMAND "${_strip}" --remove-section=.comment --remove-section=.note
                        "${_root}/bin/eggshade" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "eggshade: strip ${_root}/bin/eggshade failed")
endif()

string(TIMESTAMP _date "%a, %d %b %Y %H:%M:%S +0000" UTC)  # SOURCE_DATE_EPOCH when set
if(EGGSHADE_GIT_COMMIT)
  set(_entry "Built from commit ${EGGSHADE_GIT_COMMIT}.")
else()
  set(_entry "Release ${CPACK_PACKAGE_VERSION}.")
endif()
file(WRITE "${_doc}/changelog"
  "eggshade (${CPACK_PACKAGE_VERSION}) unstable; urgency=medium\n\n"
  "  * ${_entry}\n"
  "    The changes are in the project's git history; see README.md.\n\n"
  " -- ${CPACK_DEBIAN_PACKAGE_MAINTAINER}  ${_date}\n")
eggshade_gzip("${_doc}/changelog")
