cmake_minimum_required(VERSION 3.25)
project(VariPlan VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Planning workbench for robot manipulator trajectories")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(VARIPLAN_BUILD_TESTS "Build the Qt Test suite" ON)
option(VARIPLAN_BUILD_BENCHMARKS "Build bench/ (variplan-bench), with KDL as peer when found" OFF)
option(VARIPLAN_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(VARIPLAN_BUILD_GUI "Build the window (widgets/, app/gui)" ON)
# The Python module (python/, import variplan): built when pybind11 and NumPy are found.
option(VARIPLAN_BUILD_PYTHON "Build the Python module (needs pybind11-dev, python3-dev, python3-numpy)" ON)
# libFuzzer executables (tests/fuzz, docs/reliability.md); clang only: every target of the project
# gets the fuzzer's coverage instrumentation, the fuzz_* executables its driver.
option(VARIPLAN_BUILD_FUZZERS "Build the libFuzzer targets (needs clang)" OFF)

# Sanitizer builds (CMakePresets.json: asan-ubsan, tsan; .ci/run runs both): every target of the
# project is instrumented; errors are fatal so a report fails its test.
set(VARIPLAN_SANITIZE "" CACHE STRING "Sanitizers for every target: address,undefined or thread (empty: none)")
if(VARIPLAN_SANITIZE)
  add_compile_options(-fsanitize=${VARIPLAN_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${VARIPLAN_SANITIZE})
endif()

if(VARIPLAN_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "VARIPLAN_BUILD_FUZZERS needs clang (cmake --preset fuzz)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# The core and the CLI need Qt Core only; the tests Qt Test; the window Gui, Widgets, and the
# PrintSupport that the QCustomPlotQt6 config uses but does not pull in (shared/spec/toolchain.md).
set(VARIPLAN_QT_COMPONENTS Core)
if(VARIPLAN_BUILD_TESTS)
  list(APPEND VARIPLAN_QT_COMPONENTS Test)
endif()
if(VARIPLAN_BUILD_GUI)
  list(APPEND VARIPLAN_QT_COMPONENTS Gui Widgets PrintSupport)
endif()
find_package(Qt6 6.4 REQUIRED COMPONENTS ${VARIPLAN_QT_COMPONENTS})
if(VARIPLAN_BUILD_GUI)
  # The Qt6 build of QCustomPlot; the plain QCustomPlot config is the Qt5 build.
  find_package(QCustomPlotQt6 REQUIRED)
endif()
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
# Ipopt is the reference NLP solver of the planning layer (seed 001); found now so a missing package fails early.
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
qt_standard_project_setup()

# One place for the warning flags so every target of ours gets the same.
add_library(variplan_warnings INTERFACE)
target_compile_options(variplan_warnings INTERFACE -Wall -Wextra -Wpedantic
  $<$<BOOL:${VARIPLAN_WARNINGS_AS_ERRORS}>:-Werror>)

include(GNUInstallDirs)
add_subdirectory(core)
if(VARIPLAN_BUILD_GUI)
  add_subdirectory(widgets)
endif()
add_subdirectory(app)
if(VARIPLAN_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(VARIPLAN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
elseif(VARIPLAN_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
if(VARIPLAN_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
# What `cmake --install` writes (programs, scenarios, desktop integration, man pages, the core as a
# C++ library) and the Debian package (cpack -G DEB).
include(cmake/Install.cmake)
include(cmake/Packaging.cmake)
