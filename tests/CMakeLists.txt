# Qt Test suites, one per unit, run by CTest (every one, drivers included, under each sanitizer build).
function(variplan_add_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE variplan_core Qt6::Test variplan_warnings)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 300)
endfunction()

variplan_add_test(test_kinematics)
variplan_add_test(test_paths)
variplan_add_test(test_ik_solvers)
variplan_add_test(test_trajectory)
variplan_add_test(test_io)
variplan_add_test(test_reproduction)
variplan_add_test(test_pkm)
variplan_add_test(test_dynamics)
variplan_add_test(test_stable_math)
variplan_add_test(test_tangent_scalar)
target_compile_definitions(test_stable_math PRIVATE VARIPLAN_CORE_DIR="${PROJECT_SOURCE_DIR}/core")
variplan_add_test(test_gough_stewart)
variplan_add_test(test_five_bar)
variplan_add_test(test_hexapod_planning)
variplan_add_test(test_interior_point)
variplan_add_test(test_kkt_elimination_order)
variplan_add_test(test_fixed_pattern_ldlt)
variplan_add_test(test_planning)
variplan_add_test(test_augmented_lagrangian)
variplan_add_test(test_continuation)
variplan_add_test(test_arm_planning)
variplan_add_test(test_path_timing)
variplan_add_test(test_studies)
variplan_add_test(test_saved_plans)
variplan_add_test(test_option_matrix)
# The robot seam: every registered robot, and no kind named outside the robots' own files.
variplan_add_test(test_robots)
target_compile_definitions(test_robots PRIVATE VARIPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# One CTest entry per robot, so the matrix's three parts run side by side (ctest --parallel).
set_tests_properties(test_option_matrix PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen;VARIPLAN_OPTION_MATRIX_ROBOT=serial-arm")
foreach(robot planar-pkm gough-stewart five-bar)
  add_test(NAME test_option_matrix_${robot} COMMAND test_option_matrix)
  set_tests_properties(test_option_matrix_${robot} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen;VARIPLAN_OPTION_MATRIX_ROBOT=${robot}" TIMEOUT 600)
endforeach()
variplan_add_test(test_live_runs)
variplan_add_test(test_cli)
target_compile_definitions(test_cli PRIVATE VARIPLAN_CLI="$<TARGET_FILE:variplan-cli>"
                                           VARIPLAN_BAD_INPUT_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data/bad")
add_dependencies(test_cli variplan-cli)

# The window's run controller without the window (Qt Core): runs, supersession, cancel, the feed.
variplan_add_test(test_run_controller)
target_link_libraries(test_run_controller PRIVATE variplan_runs)

# The core's layers are enforced by the build: a planning file that includes io/ does not compile.
add_library(variplan_upward_include_probe OBJECT EXCLUDE_FROM_ALL layering/UpwardInclude.cpp)
target_link_libraries(variplan_upward_include_probe PRIVATE variplan_planning)
add_test(NAME layering_refuses_upward_include
         COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target variplan_upward_include_probe)
set_tests_properties(layering_refuses_upward_include PROPERTIES
                     PASS_REGULAR_EXPRESSION "io/ArmScenario.h: No such file or directory")

# The fuzz targets (tests/fuzz) over their seeds and every crash the fuzzers found.
add_subdirectory(fuzz)
variplan_add_test(test_fuzz_regressions)
target_link_libraries(test_fuzz_regressions PRIVATE variplan_fuzz_targets)
target_compile_definitions(test_fuzz_regressions PRIVATE VARIPLAN_FUZZ_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data/fuzz"
                                                         VARIPLAN_BAD_INPUT_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data/bad")

# The Python module (pytest, tests/python) against the CLI it must equal; the example script that
# reproduces seed 001's Table 2 from Python against variplan-cli reproduce.
if(VARIPLAN_PYTHON_MODULE_BUILT)
  set(python_environment PYTHONPATH=${CMAKE_BINARY_DIR}/python VARIPLAN_CLI=$<TARGET_FILE:variplan-cli>
                         PYTHONDONTWRITEBYTECODE=1)
  if(VARIPLAN_SANITIZE MATCHES "address")
    # The interpreter is not instrumented: the ASan runtime must be loaded before it, with the C++
    # runtime beside it (its __cxa_throw interceptor needs libstdc++ at start, which python3 does not
    # link), and the interpreter's own memory held at exit is not a leak of ours.
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so OUTPUT_VARIABLE asan_runtime
                    OUTPUT_STRIP_TRAILING_WHITESPACE)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libstdc++.so OUTPUT_VARIABLE cxx_runtime
                    OUTPUT_STRIP_TRAILING_WHITESPACE)
    list(APPEND python_environment LD_PRELOAD=${asan_runtime}:${cxx_runtime}
                "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1:suppressions=${CMAKE_CURRENT_SOURCE_DIR}/sanitizers/asan.supp")
  endif()
  add_test(NAME python_module COMMAND ${VARIPLAN_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider
           ${CMAKE_CURRENT_SOURCE_DIR}/python)
  add_test(NAME python_example_seed001_table2
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/python/check-example.sh ${VARIPLAN_PYTHON_EXECUTABLE}
                   ${PROJECT_SOURCE_DIR}/examples/python/seed001_table2.py $<TARGET_FILE:variplan-cli>)
  set_tests_properties(python_module python_example_seed001_table2 PROPERTIES ENVIRONMENT "${python_environment}" TIMEOUT 900)
endif()

# The install tree and the Debian package, as a user meets them (release builds: an instrumented
# core cannot be linked by the uninstrumented example consumer).
if(NOT VARIPLAN_SANITIZE)
  add_test(NAME packaging_install COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/packaging/check-install.sh
           ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  # VARIPLAN_PYTHON: the interpreter the module was built for (empty: no module to check).
  set(packaging_environment QT_SCALE_FACTOR=1 VARIPLAN_PYTHON=${VARIPLAN_PYTHON_EXECUTABLE})
  set_tests_properties(packaging_install PROPERTIES TIMEOUT 600 ENVIRONMENT "${packaging_environment}")
  if(VARIPLAN_BUILD_GUI)  # the package is the window's, with its desktop files
    add_test(NAME packaging_deb COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/packaging/check-deb.sh
             ${CMAKE_BINARY_DIR} ${PROJECT_VERSION})
    set_tests_properties(packaging_deb PROPERTIES TIMEOUT 600 ENVIRONMENT "${packaging_environment}")
  endif()
endif()

if(NOT VARIPLAN_BUILD_GUI)
  return()
endif()
# GUI suites (ctest -R gui): the real window, offscreen.
function(variplan_add_gui_test name)
  add_executable(${name} ${name}.cpp GuiTestSupport.h)
  target_link_libraries(${name} PRIVATE variplan_gui Qt6::Test variplan_warnings)
  target_compile_definitions(${name} PRIVATE VARIPLAN_CLI="$<TARGET_FILE:variplan-cli>" VARIPLAN_GUI="$<TARGET_FILE:variplan>")
  add_dependencies(${name} variplan-cli variplan)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen;QT_SCALE_FACTOR=1" TIMEOUT 600)
endfunction()
variplan_add_gui_test(test_gui_workbench)
variplan_add_gui_test(test_gui_planning)
variplan_add_gui_test(test_gui_screenshots)
variplan_add_gui_test(test_gui_truth)
variplan_add_gui_test(test_gui_session)
variplan_add_gui_test(test_gui_point_colours)
variplan_add_gui_test(test_gui_second_session)
variplan_add_gui_test(test_gui_third_session)
variplan_add_gui_test(test_gui_fourth_session)
variplan_add_gui_test(test_gui_fifth_session)
variplan_add_gui_test(test_gui_sixth_session)
variplan_add_gui_test(test_gui_seventh_session)
variplan_add_gui_test(test_gui_animation)
variplan_add_gui_test(test_gui_studies)
