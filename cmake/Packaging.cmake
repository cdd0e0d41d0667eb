# The Debian package: `cpack -G DEB` in the build folder gives variplan_<version>_amd64.deb, its
# Depends computed from the programs' shared libraries (dpkg-shlibdeps, from dpkg-dev). The core's
# headers, static libraries and CMake / pkg-config files go in the same package (a developer
# installs one thing); tests/packaging/check-deb.sh checks the result with lintian.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME variplan)
set(CPACK_PACKAGE_VENDOR "The VariPlan developers")
set(CPACK_PACKAGE_CONTACT "The VariPlan developers <variplan@variplan.org>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "planning workbench for robot manipulator trajectories")
set(CPACK_PACKAGE_DESCRIPTION "VariPlan plans robot manipulator trajectories: inverse kinematics of a
redundant planar arm along paths, shared out among parallel workers, and
minimum time-energy, singularity-free planning of parallel kinematic
machines by an augmented Lagrangian, with Ipopt as reference. It ships a Qt
window with live plots, a command-line tool and the core as a C++ library.")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE ${VARIPLAN_HOMEPAGE_URL})
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Beside the shared libraries: Qt's platform plugins (only Recommended by libqt6gui6), without which
# the window cannot start.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "qt6-qpa-plugins")
# The Python module (/usr/lib/python3/dist-packages) is built for this Python and needs NumPy;
# the programs do not need either.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "fonts-dejavu-core")
if(VARIPLAN_PYTHON_MODULE_BUILT)
  string(APPEND CPACK_DEBIAN_PACKAGE_RECOMMENDS ", python3 (>= ${VARIPLAN_PYTHON_VERSION}), "
         "python3 (<< ${VARIPLAN_PYTHON_NEXT_VERSION}), python3-numpy")
endif()
# The headers of the C++ library need Eigen's, Qt's and Ipopt's to be useful.
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "libeigen3-dev, qt6-base-dev, coinor-libipopt-dev, ffmpeg")
set(CPACK_STRIP_FILES ON)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
# Debian wants the copyright and a compressed changelog in /usr/share/doc/<package> (a native
# package, the version having no Debian revision: changelog.gz).
set(doc_dir ${CMAKE_INSTALL_DATADIR}/doc/variplan)
install(FILES ${PROJECT_SOURCE_DIR}/resources/debian/copyright DESTINATION ${doc_dir})
add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/changelog.gz
  COMMAND gzip -n -9 -c ${PROJECT_SOURCE_DIR}/resources/debian/changelog > ${CMAKE_BINARY_DIR}/changelog.gz
  DEPENDS ${PROJECT_SOURCE_DIR}/resources/debian/changelog)
add_custom_target(variplan_debian_changelog ALL DEPENDS ${CMAKE_BINARY_DIR}/changelog.gz)
install(FILES ${CMAKE_BINARY_DIR}/changelog.gz DESTINATION ${doc_dir})
include(CPack)
