# variplan-bench: solver cost per point (Orocos KDL's LMA as peer when found), parallel
# efficiency and scaling. Build with -DVARIPLAN_BUILD_BENCHMARKS=ON; see README "Benchmarks".
qt_add_executable(variplan-bench variplan_bench.cpp)
set_target_properties(variplan-bench PROPERTIES MACOSX_BUNDLE OFF)
target_link_libraries(variplan-bench PRIVATE variplan_core variplan_warnings)
find_package(orocos_kdl QUIET)
if(orocos_kdl_FOUND)
  message(STATUS "variplan-bench: Orocos KDL ${orocos_kdl_VERSION} found, ChainIkSolverPos_LMA is the peer")
  target_include_directories(variplan-bench SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
  target_link_libraries(variplan-bench PRIVATE ${orocos_kdl_LIBRARIES})
  target_compile_definitions(variplan-bench PRIVATE VARIPLAN_HAVE_KDL=1)
else()
  message(STATUS "variplan-bench: Orocos KDL not found (apt-get install liborocos-kdl-dev), peer column skipped")
endif()
