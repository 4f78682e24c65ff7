# eggshade: the Debian package (`make package`: CPack's DEB generator over the install tree of
# cmake/Install.cmake, under /usr). Its dependencies are computed from the binary's shared
# libraries by dpkg-shlibdeps, plus what the binary loads at run time that dpkg-shlibdeps cannot
# see; its version is EGGSHADE_PACKAGE_VERSION (cmake/BuildInfo.cmake). docs/install.md.
set(EGGSHADE_PACKAGE_MAINTAINER "eggshade maintainers <maintainers@users.noreply.eggshade.example>"
    CACHE STRING "The Maintainer field of the Debian package (make package)")

set(CPACK_GENERATOR DEB)
set(CPACK_VERBATIM_VARIABLES ON)  # values written to CPackConfig.cmake as they are, quotes included
set(CPACK_PACKAGE_NAME eggshade)
set(CPACK_PACKAGE_VERSION "${EGGSHADE_PACKAGE_VERSION}")
set(CPACK_PACKAGE_VENDOR "the eggshade developers")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_PACKAGE_DIRECTORY "${CMAKE_BINARY_DIR}")
set(CPACK_STRIP_FILES ON)  # the build is RelWithDebInfo; the package carries no debug symbols
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "OpenGL viewer teaching Gouraud and Phong shading")
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION [=[
eggshade shows the difference between Gouraud (per-vertex) and Phong
(per-fragment) shading, and between material and light settings, on the
parametric "Bezier egg" of a classic OpenGL lab on lighting with glLight and
glMaterial. It renders with OpenGL 3.3 core shaders that implement the
OpenGL 2.1 fixed-function lighting equation exactly.

The viewer edits shading, material (with classic presets), up to eight
lights and the camera live, compares both shadings side by side, and
explains any pixel's lighting terms. The render, probe, bench and mesh
commands work headless (EGL, no display server) for scripts, documents and
tests; example scenes are included.]=])

set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # eggshade_VERSION_ARCH.deb
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${EGGSHADE_PACKAGE_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# What dpkg-shlibdeps cannot see: libEGL and libGL (GLVND) choose a vendor library and Mesa
# loads its driver with dlopen. The headless commands need Mesa's EGL (its surfaceless platform
# when there is no GPU driver) and its DRI drivers (llvmpipe among them); the viewer's GLX
# context needs a GLX vendor library (Mesa's, or a GPU vendor's).
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libegl-mesa0, libgl1-mesa-dri, libglx-mesa0 | libglx-vendor")

# At packaging time: SOURCE_DATE_EPOCH from the commit (reproducible timestamps), then the
# Debian-only files made in the staging tree (cmake/PackageDebianFiles.cmake).
set(EGGSHADE_PACKAGE_EPOCH "${EGGSHADE_GIT_COMMIT_EPOCH}")
configure_file(cmake/PackageProjectConfig.cmake.in "${CMAKE_BINARY_DIR}/CPackProjectConfig.cmake" @ONLY)
set(CPACK_PROJECT_CONFIG_FILE "${CMAKE_BINARY_DIR}/CPackProjectConfig.cmake")
set(CPACK_PRE_BUILD_SCRIPTS "${PROJECT_SOURCE_DIR}/cmake/PackageDebianFiles.cmake")

include(CPack)
