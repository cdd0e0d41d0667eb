# variplan-cli: the headless tool on the same core the GUI will use.
qt_add_executable(variplan-cli
  cli/main.cpp
  cli/CliError.h
  cli/SolveCommand.h cli/SolveCommand.cpp
  cli/ReproduceCommand.h cli/ReproduceCommand.cpp
  cli/PlanCommand.h cli/PlanCommand.cpp
  cli/StudyCommand.h cli/StudyCommand.cpp
  cli/TextTable.h cli/TextTable.cpp
  cli/OptionValues.h cli/OptionValues.cpp
)
set_target_properties(variplan-cli PROPERTIES MACOSX_BUNDLE OFF)
target_link_libraries(variplan-cli PRIVATE variplan_core variplan_warnings)
install(TARGETS variplan-cli RUNTIME DESTINATION bin)
target_compile_definitions(variplan-cli PRIVATE VARIPLAN_VERSION="${PROJECT_VERSION}")
target_compile_definitions(variplan-cli PRIVATE VARIPLAN_VERSION="${PROJECT_VERSION}")
target_include_directories(variplan-cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
