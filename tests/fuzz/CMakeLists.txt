# Fuzz targets (docs/reliability.md, fuzzing). The targets are a library: the regression suite
# test_fuzz_regressions (every build, CTest) runs them over their seeds and every crash found so
# far; with -DVARIPLAN_BUILD_FUZZERS=ON (clang, CMakePresets.json "fuzz") each gets a libFuzzer
# executable fuzz_<target>, run by tests/fuzz/run-fuzzers.sh.
add_library(variplan_fuzz_targets STATIC
  FuzzTargets.h FuzzTargets.cpp
  FuzzChecks.h FuzzChecks.cpp
  ScenarioJsonTarget.cpp
  PlanningScenarioJsonTarget.cpp
  HexapodScenarioJsonTarget.cpp
  ProjectJsonTarget.cpp
  PathCsvTarget.cpp
  JointCsvTarget.cpp
  CommandLineTarget.cpp
  LegalOptionsTarget.cpp
)
target_include_directories(variplan_fuzz_targets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(variplan_fuzz_targets PUBLIC variplan_core variplan_cli PRIVATE variplan_warnings)

# variplan-fuzz-seeds DIR: the seed inputs, written by the project's own writers.
add_executable(variplan-fuzz-seeds WriteSeeds.cpp)
target_link_libraries(variplan-fuzz-seeds PRIVATE variplan_fuzz_targets variplan_warnings)

if(VARIPLAN_BUILD_FUZZERS)
  # target name : function
  set(variplan_fuzzers
    scenario-json:fuzzScenarioJson
    planning-scenario-json:fuzzPlanningScenarioJson
    hexapod-scenario-json:fuzzHexapodScenarioJson
    project-json:fuzzProjectJson
    path-csv:fuzzPathCsv
    joint-csv:fuzzJointCsv
    command-line:fuzzCommandLine
    legal-options:fuzzLegalOptions)
  foreach(entry IN LISTS variplan_fuzzers)
    string(REPLACE ":" ";" parts "${entry}")
    list(GET parts 0 name)
    list(GET parts 1 function)
    add_executable(fuzz_${name} FuzzerEntry.cpp)
    target_compile_definitions(fuzz_${name} PRIVATE VARIPLAN_FUZZ_TARGET=${function})
    target_link_libraries(fuzz_${name} PRIVATE variplan_fuzz_targets)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
