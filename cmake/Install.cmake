# The install tree (GNUInstallDirs):
#   bin/variplan, bin/variplan-cli
#   share/variplan/scenarios/    every built-in as an editable file (variplan-cli scenarios says where)
#   share/applications, share/metainfo, share/icons/hicolor, share/mime/packages   (with the window)
#   share/man/man1               variplan-cli.1.gz, variplan.1.gz (help2man, from --help, when installed)
#   include/variplan, lib/, lib/cmake/VariPlan, lib/pkgconfig/variplan.pc   the core for C++ programs
include(CMakePackageConfigHelpers)

set(VARIPLAN_APP_ID org.variplan.VariPlan)
# The release of PROJECT_VERSION, for the AppStream metadata: a fixed date, so builds are reproducible.
set(VARIPLAN_RELEASE_DATE 2026-12-18)
set(VARIPLAN_HOMEPAGE_URL "https://variplan.org" CACHE STRING "Home page named in the AppStream metadata")
set(VARIPLAN_SCENARIO_DIR ${CMAKE_INSTALL_DATADIR}/variplan/scenarios)

# --- Scenarios: the three arm files as shipped, the planning cases exported by the CLI itself.
install(FILES ${PROJECT_SOURCE_DIR}/resources/scenarios/arm-square.json
              ${PROJECT_SOURCE_DIR}/resources/scenarios/arm-lozenge.json
              ${PROJECT_SOURCE_DIR}/resources/scenarios/arm-circle.json
        DESTINATION ${VARIPLAN_SCENARIO_DIR})
# The files made at build time by running the programs are packaging artefacts: left out of the
# instrumented builds (sanitizers, fuzzers), whose programs are for the tests.
set(VARIPLAN_RUN_PROGRAMS_AT_BUILD ON)
if(VARIPLAN_SANITIZE OR VARIPLAN_BUILD_FUZZERS)
  set(VARIPLAN_RUN_PROGRAMS_AT_BUILD OFF)
endif()
set(exported_cases)
foreach(name pkm-line pkm-passage hexapod-lift-and-turn five-bar-pick)
  set(file ${CMAKE_BINARY_DIR}/scenarios/${name}.json)
  add_custom_command(OUTPUT ${file}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/scenarios
    COMMAND $<TARGET_FILE:variplan-cli> export-scenario ${name} ${file}
    DEPENDS variplan-cli COMMENT "Exporting the built-in ${name}" VERBATIM)
  list(APPEND exported_cases ${file})
endforeach()
if(VARIPLAN_RUN_PROGRAMS_AT_BUILD)
  add_custom_target(variplan_exported_scenarios ALL DEPENDS ${exported_cases})
  install(FILES ${exported_cases} DESTINATION ${VARIPLAN_SCENARIO_DIR})
endif()

# --- Desktop integration, with the window.
if(VARIPLAN_BUILD_GUI)
  set(linux ${PROJECT_SOURCE_DIR}/resources/linux)
  configure_file(${linux}/${VARIPLAN_APP_ID}.metainfo.xml.in ${CMAKE_BINARY_DIR}/${VARIPLAN_APP_ID}.metainfo.xml @ONLY)
  install(FILES ${linux}/${VARIPLAN_APP_ID}.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
  install(FILES ${CMAKE_BINARY_DIR}/${VARIPLAN_APP_ID}.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
  install(FILES ${linux}/${VARIPLAN_APP_ID}.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
  install(FILES ${linux}/${VARIPLAN_APP_ID}.mime.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages
          RENAME ${VARIPLAN_APP_ID}.xml)
endif()

# --- Man pages from the programs' own --help and --version (help2man), so they never drift.
find_program(HELP2MAN help2man)
if(HELP2MAN AND VARIPLAN_RUN_PROGRAMS_AT_BUILD)
  set(pages)
  set(programs variplan-cli "headless robot trajectory planning: IK along paths, time-energy plans, studies")
  if(VARIPLAN_BUILD_GUI)
    list(APPEND programs variplan "robot trajectory planning workbench (the window)")
  endif()
  while(programs)
    list(POP_FRONT programs program summary)
    set(page ${CMAKE_BINARY_DIR}/man/${program}.1.gz)
    add_custom_command(OUTPUT ${page}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/man
      COMMAND ${CMAKE_COMMAND} -E env QT_QPA_PLATFORM=offscreen
              ${HELP2MAN} --no-info --no-discard-stderr --name=${summary} --section=1
              --version-string=${PROJECT_VERSION} --output=${CMAKE_BINARY_DIR}/man/${program}.1 $<TARGET_FILE:${program}>
      COMMAND gzip -n -9 -f ${CMAKE_BINARY_DIR}/man/${program}.1
      DEPENDS ${program} COMMENT "Writing the man page of ${program}" VERBATIM)
    list(APPEND pages ${page})
  endwhile()
  add_custom_target(variplan_man_pages ALL DEPENDS ${pages})
  install(FILES ${pages} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
elseif(NOT HELP2MAN)
  message(STATUS "help2man not found (apt-get install help2man): no man pages")
endif()

# --- The core as a C++ library: headers, the layer libraries, find_package(VariPlan) and pkg-config.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/core/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/variplan
        FILES_MATCHING PATTERN "*.h")
get_property(core_libraries GLOBAL PROPERTY VARIPLAN_CORE_LIBRARIES)
install(TARGETS ${core_libraries} variplan_core variplan_warnings EXPORT VariPlanTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
set(config_dir ${CMAKE_INSTALL_LIBDIR}/cmake/VariPlan)
install(EXPORT VariPlanTargets NAMESPACE VariPlan:: DESTINATION ${config_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/VariPlanConfig.cmake.in
  ${CMAKE_BINARY_DIR}/VariPlanConfig.cmake INSTALL_DESTINATION ${config_dir})
# 0.x: a new minor version may change the API.
write_basic_package_version_file(${CMAKE_BINARY_DIR}/VariPlanConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/VariPlanConfig.cmake ${CMAKE_BINARY_DIR}/VariPlanConfigVersion.cmake
        DESTINATION ${config_dir})
file(RELATIVE_PATH VARIPLAN_PC_TO_PREFIX /${CMAKE_INSTALL_LIBDIR}/pkgconfig /)
configure_file(${PROJECT_SOURCE_DIR}/cmake/variplan.pc.in ${CMAKE_BINARY_DIR}/variplan.pc @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/variplan.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
