# The commands of variplan-cli as a library: the executable and the command-line fuzz target
# (tests/fuzz) run the same code.
add_library(variplan_cli STATIC
  cli/CliError.h
  cli/CommandLine.h cli/CommandLine.cpp
  cli/ExitStatus.h cli/ExitStatus.cpp
  cli/ResultFile.h cli/ResultFile.cpp
  cli/SolveCommand.h cli/SolveCommand.cpp
  cli/ReproduceCommand.h cli/ReproduceCommand.cpp
  cli/PlanCommand.h cli/PlanCommand.cpp
  cli/StudyCommand.h cli/StudyCommand.cpp
  cli/KinematicsCommand.h cli/KinematicsCommand.cpp
  cli/TextTable.h cli/TextTable.cpp
  cli/OptionValues.h cli/OptionValues.cpp
  cli/RobotFlags.h cli/RobotFlags.cpp
  cli/ProjectLoading.h cli/ProjectLoading.cpp
)
target_include_directories(variplan_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(variplan_cli PUBLIC variplan_core PRIVATE variplan_warnings)
target_compile_definitions(variplan_cli PRIVATE VARIPLAN_VERSION="${PROJECT_VERSION}")

# variplan-cli: the headless tool on the same core the GUI uses.
qt_add_executable(variplan-cli cli/main.cpp)
set_target_properties(variplan-cli PROPERTIES MACOSX_BUNDLE OFF)
target_link_libraries(variplan-cli PRIVATE variplan_cli variplan_warnings)
install(TARGETS variplan-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
target_compile_definitions(variplan-cli PRIVATE VARIPLAN_VERSION="${PROJECT_VERSION}")

# The window's run controller and run thread (Qt Core only): a library of their own so that
# test_run_controller drives them under ThreadSanitizer without building the widgets.
add_library(variplan_runs STATIC
  gui/RunController.h gui/RunController.cpp
  gui/RunThread.h gui/RunThread.cpp
)
target_include_directories(variplan_runs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/gui)
target_link_libraries(variplan_runs PUBLIC variplan_core PRIVATE variplan_warnings)

if(NOT VARIPLAN_BUILD_GUI)
  return()
endif()

# The window's code as a library, so the GUI tests drive the same classes the executable uses.
add_library(variplan_gui STATIC
  gui/ProjectDocument.h gui/ProjectDocument.cpp
  gui/ProjectFields.h gui/ProjectFields.cpp
  gui/EditorKit.h gui/EditorKit.cpp
  gui/NarrowDocks.h gui/NarrowDocks.cpp
  gui/StatusSummary.h gui/StatusSummary.cpp
  gui/InputGuard.h gui/InputGuard.cpp
  gui/ComparisonTable.h gui/ComparisonTable.cpp
  gui/HelpTexts.h gui/HelpTexts.cpp
  gui/ProjectEditors.h gui/ProjectEditors.cpp
  gui/PassageEditor.h gui/PassageEditor.cpp
  # Each robot's part of the window (robots/RobotWorkbench.h), and the list of them.
  gui/robots/RobotWorkbench.h gui/robots/RobotWorkbenches.cpp
  gui/robots/SerialArmFields.h gui/robots/SerialArmFields.cpp
  gui/robots/SerialArmWorkbench.h gui/robots/SerialArmWorkbench.cpp
  gui/robots/PlanarPkmFields.h gui/robots/PlanarPkmFields.cpp
  gui/robots/PlanarPkmWorkbench.h gui/robots/PlanarPkmWorkbench.cpp
  gui/robots/GoughStewartFields.h gui/robots/GoughStewartFields.cpp
  gui/robots/GoughStewartWorkbench.h gui/robots/GoughStewartWorkbench.cpp
  gui/robots/FiveBarFields.h gui/robots/FiveBarFields.cpp
  gui/robots/FiveBarWorkbench.h gui/robots/FiveBarWorkbench.cpp
  gui/PlotBoard.h gui/PlotBoard.cpp gui/PlotBoardStudies.cpp
  gui/Dialogs.h gui/Dialogs.cpp
  gui/Autosave.h gui/Autosave.cpp
  gui/MainWindow.h gui/MainWindow.cpp gui/MainWindowMenus.cpp
  gui/WindowExports.h gui/WindowExports.cpp
  gui/RunStatusBar.h gui/RunStatusBar.cpp
  gui/MotionPlayer.h gui/MotionPlayer.cpp
  gui/AnimationExport.h gui/AnimationExport.cpp gui/AnimationDialog.h gui/AnimationDialog.cpp
  gui/PlanResults.h gui/PlanResults.cpp
  gui/StudyDialog.h gui/StudyDialog.cpp gui/StudyResults.h gui/StudyResults.cpp gui/StudyController.h
  gui/StudyController.cpp
  gui/UserGuide.h gui/UserGuide.cpp
  gui/BatchReplay.h gui/BatchReplay.cpp
  gui/WorkerColours.h gui/IkPointColours.h gui/IkPointColours.cpp gui/QtPoints.h
  gui/IkFollower.h gui/IkFollower.cpp
  gui/ProjectFiles.h gui/ProjectFiles.cpp
  gui/WindowDriver.h gui/WindowDriver.cpp
  gui/ScreenshotCommand.h gui/ScreenshotCommand.cpp
  gui/BatchJob.h gui/BatchJob.cpp
)
target_include_directories(variplan_gui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/gui)
# Help > User guide (UserGuide.h): the README, the docs it links to and the screenshots it shows,
# compiled in as qrc:/guide/<path in the repository>.
file(GLOB guide_docs RELATIVE ${PROJECT_SOURCE_DIR} CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/docs/*.md)
file(STRINGS ${PROJECT_SOURCE_DIR}/README.md readme_images REGEX "screenshots/[a-z0-9-]+\\.png")
set(guide_images)
foreach(line IN LISTS readme_images)
  string(REGEX MATCHALL "screenshots/[a-z0-9-]+\\.png" found "${line}")
  list(APPEND guide_images ${found})
endforeach()
list(REMOVE_DUPLICATES guide_images)
list(TRANSFORM guide_docs PREPEND ${PROJECT_SOURCE_DIR}/)
list(TRANSFORM guide_images PREPEND ${PROJECT_SOURCE_DIR}/)
qt_add_resources(variplan_gui "user_guide" PREFIX /guide BASE ${PROJECT_SOURCE_DIR}
                 FILES ${PROJECT_SOURCE_DIR}/README.md ${guide_docs} ${guide_images})
target_link_libraries(variplan_gui PUBLIC variplan_widgets variplan_runs PRIVATE variplan_warnings)

# variplan: the workbench window.
qt_add_executable(variplan gui/main.cpp)
set_target_properties(variplan PROPERTIES MACOSX_BUNDLE OFF WIN32_EXECUTABLE OFF)
target_link_libraries(variplan PRIVATE variplan_gui variplan_warnings)
target_compile_definitions(variplan PRIVATE VARIPLAN_VERSION="${PROJECT_VERSION}")
install(TARGETS variplan RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
