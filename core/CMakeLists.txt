# Headless core: the standard library, Eigen, Ipopt and Qt Core (thread pool, JSON, resources) only;
# never Qt Gui or Widgets.
#
# One library per folder, each linking only the layers below it:
#   common <- model <- dynamics, path <- ik <- parallel <- planning <- io <- robots <- project <- run <- studies
# Each layer sees its own headers and its dependencies' through a folder of links made here
# (layers/<layer>/<folder> -> core/<folder>), never core/ itself, so an include of a layer above
# ("io/ArmScenario.h" from planning/) fails to compile instead of creating a cycle.
set(VARIPLAN_LAYER_INCLUDES ${CMAKE_CURRENT_BINARY_DIR}/layers)
# Position-independent, so the layer libraries link into shared objects: the Python module
# (python/) and the installed archives in a user's own shared library.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

# variplan_layer(<folder> DEPENDS <folders below> SOURCES <files>): the library variplan_<folder>.
function(variplan_layer layer)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "" "DEPENDS;SOURCES")
  set(root ${VARIPLAN_LAYER_INCLUDES}/${layer})
  file(MAKE_DIRECTORY ${root})
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/${layer} ${root}/${layer} SYMBOLIC)
  list(TRANSFORM ARG_DEPENDS PREPEND variplan_)
  if(ARG_SOURCES)
    add_library(variplan_${layer} STATIC ${ARG_SOURCES})
    target_include_directories(variplan_${layer} PUBLIC $<BUILD_INTERFACE:${root}>
                               $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/variplan>)
    target_link_libraries(variplan_${layer} PUBLIC ${ARG_DEPENDS} PRIVATE variplan_warnings)
  else()
    add_library(variplan_${layer} INTERFACE)
    target_include_directories(variplan_${layer} INTERFACE $<BUILD_INTERFACE:${root}>
                               $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/variplan>)
    target_link_libraries(variplan_${layer} INTERFACE ${ARG_DEPENDS})
  endif()
  # Installed as VariPlan::<folder> (cmake/Install.cmake).
  set_target_properties(variplan_${layer} PROPERTIES EXPORT_NAME ${layer})
  set_property(GLOBAL APPEND PROPERTY VARIPLAN_CORE_LIBRARIES variplan_${layer})
endfunction()

# Header-only ground floor: cancellation and the field-keyed validation report.
variplan_layer(common SOURCES)
target_link_libraries(variplan_common INTERFACE Eigen3::Eigen)

variplan_layer(model DEPENDS common SOURCES
    model/SerialArm.h model/SerialArm.cpp model/Kinematics.h model/Kinematics.cpp model/PlanarPkm.h
    model/PlanarPkm.cpp model/GenericLinearSolve.h model/TangentScalar.h model/GoughStewart.h
    model/GoughStewartKinematicsT.h model/GoughStewart.cpp model/FiveBar.h model/FiveBar.cpp
)

variplan_layer(dynamics DEPENDS model SOURCES
    dynamics/PlanarPkmDynamics.h dynamics/PlanarPkmDynamics.cpp dynamics/PlanarPkmForceDerivatives.h
    dynamics/PlanarPkmForceDerivatives.cpp dynamics/GoughStewartDynamics.h
    dynamics/GoughStewartDynamicsT.h dynamics/GoughStewartDynamics.cpp dynamics/GoughStewartForceDerivatives.h
    dynamics/GoughStewartForceDerivatives.cpp dynamics/SerialArmDynamics.h
    dynamics/SerialArmDynamicsT.h dynamics/SerialArmDynamics.cpp
    dynamics/SerialArmForceDerivatives.h dynamics/SerialArmForceDerivatives.cpp
    dynamics/TimedJointTrajectory.h dynamics/TimedJointTrajectory.cpp dynamics/FiveBarDynamicsT.h
    dynamics/FiveBarForceDerivatives.h dynamics/FiveBarForceDerivatives.cpp dynamics/AffineAccelerationHessian.h
)

variplan_layer(path DEPENDS model SOURCES
    path/Path.h path/Path.cpp path/PathShapes.h path/PathShapes.cpp path/JointPathSpline.h
    path/JointPathSpline.cpp
)

variplan_layer(ik DEPENDS dynamics common SOURCES
    ik/IkResult.h ik/IkSolver.h ik/IkSolver.cpp ik/AdaptiveGainDescent.h ik/AdaptiveGainDescent.cpp
    ik/SecondaryCriterion.h ik/SecondaryCriterion.cpp ik/NewtonSolver.h ik/NewtonSolver.cpp
)

variplan_layer(parallel DEPENDS ik path SOURCES
    parallel/ProgressBatch.h parallel/ThreadSanitizer.h parallel/PathIkResult.h
    parallel/PathIkResult.cpp parallel/PathIkSolver.h parallel/PathIkSolver.cpp
    parallel/JobRunner.h parallel/JobRunner.cpp
)

variplan_layer(planning DEPENDS parallel dynamics path SOURCES
    planning/NlpProblem.h planning/NlpProblem.cpp planning/NonFiniteEvaluation.h
    planning/InjectedFault.h planning/InjectedFault.cpp planning/PlanningRobot.h
    planning/NestedAutoDiff.h planning/PlanarPkmPlanningRobot.h planning/PlanarPkmPlanningRobot.cpp
    planning/GoughStewartPlanningRobot.h planning/GoughStewartPlanningRobot.cpp
    planning/SerialArmPlanningRobot.h planning/SerialArmPlanningRobot.cpp
    planning/TimeEnergyProblem.h planning/TimeEnergyProblem.cpp planning/TimeEnergySettings.h
    planning/TimeEnergySettings.cpp planning/ArmPlanningCase.h
    planning/ArmPlanningCase.cpp planning/SmoothJointPath.h planning/SmoothJointPath.cpp
    planning/PathTimingGrid.h planning/PathTimingGrid.cpp planning/Reachability.h
    planning/Reachability.cpp planning/PathTimingProblem.h planning/PathTimingProblem.cpp
    planning/BarrierSolver.h planning/BarrierSolver.cpp planning/ArmPathTiming.h
    planning/ArmPathTiming.cpp planning/PlanResult.h planning/PlanProgress.h planning/IpoptSolver.h
    planning/IpoptSolver.cpp planning/InteriorPointFilter.h planning/InteriorPointKkt.h planning/InteriorPointKkt.cpp
    planning/FixedPatternLdlt.h planning/FixedPatternLdlt.cpp
    planning/KktEliminationOrder.h planning/KktEliminationOrder.cpp
    planning/InteriorPointProblem.h planning/InteriorPointProblem.cpp
    planning/InteriorPointSolver.h planning/InteriorPointSolver.cpp planning/Lbfgs.h planning/Lbfgs.cpp planning/StagewiseNewton.h
    planning/StagewiseNewton.cpp planning/Continuation.h planning/Continuation.cpp
    planning/NewtonPreconditioner.h planning/NewtonPreconditioner.cpp planning/AugmentedLagrangian.h
    planning/AugmentedLagrangian.cpp planning/AugmentedLagrangianSubproblem.h planning/AugmentedLagrangianSubproblem.cpp planning/LagrangianModel.h planning/Seed001Scenarios.h
    planning/Seed001Scenarios.cpp planning/GoughStewartPlanningCase.h planning/GoughStewartPlanningCase.cpp
    planning/FiveBarPlanningRobot.h planning/FiveBarPlanningRobot.cpp planning/FiveBarPlanningCase.h
    planning/FiveBarPlanningCase.cpp planning/PlannedMotion.h planning/PlannedMotion.cpp
)

variplan_layer(io DEPENDS planning SOURCES
    io/CsvNumber.h io/CsvNumber.cpp io/TextFormat.h io/TextFormat.cpp io/ActuatorJson.h
    io/ActuatorJson.cpp io/FileIo.h io/FileIo.cpp io/PathCsv.h io/PathCsv.cpp io/JointCsv.h
    io/JointCsv.cpp io/JsonReader.h io/JsonReader.cpp io/ArmScenario.h io/ArmScenario.cpp io/ArmScenarioNaming.h io/ArmScenarioNaming.cpp io/PlanCsv.h
    io/PlanCsv.cpp io/PlanarPkmScenario.h io/PlanarPkmScenario.cpp io/GoughStewartScenario.h
    io/GoughStewartScenario.cpp io/PlannerSettings.h io/PlannerSettings.cpp io/FiveBarScenario.h
    io/FiveBarScenario.cpp io/ScenarioFiles.h io/ScenarioFiles.cpp io/PlanResultJson.h io/PlanResultJson.cpp
)

# Each robot implemented once (RobotCase) and the registry that lists them.
variplan_layer(robots DEPENDS io SOURCES
    robots/RobotCase.h robots/RobotRuns.h robots/RobotRuns.cpp robots/ProjectOption.h robots/ProjectOption.cpp
    robots/CommandLineFlags.h robots/CommandLineFlags.cpp robots/TimeEnergyPlanning.h robots/TimeEnergyPlanning.cpp
    robots/SerialArmCase.h robots/SerialArmCase.cpp robots/PlanarPkmCase.h robots/PlanarPkmCase.cpp
    robots/GoughStewartCase.h robots/GoughStewartCase.cpp robots/FiveBarCase.h robots/FiveBarCase.cpp
    robots/RobotRegistry.h robots/RobotRegistry.cpp
)

# The project document: every robot's case, the active one, the planner; its JSON and options.
variplan_layer(project DEPENDS robots SOURCES
    project/Project.h project/Project.cpp project/ProjectOptions.h project/ProjectOptions.cpp
    project/SavedPlans.h project/SavedPlans.cpp
)

variplan_layer(run DEPENDS project SOURCES
    run/ProjectRuns.h run/ProjectRuns.cpp
)

variplan_layer(studies DEPENDS run SOURCES
    studies/Seed000Tables.h studies/Seed000Tables.cpp studies/Seed001Table2.h
    studies/Seed001Table2.cpp studies/PlanningStudies.h studies/PlanningStudies.cpp
    studies/SpeedUpMeasurement.h studies/SpeedUpMeasurement.cpp studies/SavedStudies.h
    studies/SavedStudies.cpp
)
# Qt Core: the IK's thread pool (parallel), JSON and resources (io) and what runs on them.
target_link_libraries(variplan_parallel PUBLIC Qt6::Core)
# Ipopt, the reference NLP solver, is the planning layer's own business.
target_link_libraries(variplan_planning PRIVATE PkgConfig::IPOPT)

# Everything at once, for the CLI, the window, the tests and the benchmarks.
add_library(variplan_core INTERFACE)
target_link_libraries(variplan_core INTERFACE variplan_studies)
set_target_properties(variplan_core PROPERTIES EXPORT_NAME core)
# The shipped scenarios, compiled into the io library itself (not an object library beside it), so a
# program linking the installed libraries, by CMake or pkg-config, finds the built-in names too;
# ArmScenario.cpp registers them (Q_INIT_RESOURCE) before the first look-up.
qt_add_resources(VARIPLAN_SCENARIO_RESOURCES ${PROJECT_SOURCE_DIR}/resources/scenarios.qrc)
target_sources(variplan_io PRIVATE ${VARIPLAN_SCENARIO_RESOURCES})

# Under address,undefined every translation unit gets both (the NaN that made the hexapod with
# friction unplannable came from this very arithmetic).
set(VARIPLAN_HEAVY_NUMERIC_SOURCES
    planning/GoughStewartPlanningRobot.cpp planning/SerialArmPlanningRobot.cpp planning/PlanarPkmPlanningRobot.cpp
    planning/TimeEnergyProblem.cpp planning/NewtonPreconditioner.cpp model/GoughStewart.cpp
    dynamics/GoughStewartDynamics.cpp dynamics/GoughStewartForceDerivatives.cpp)
# Under thread the same units are not instrumented either: they hold no shared state and take no
# locks (each job plans its own problem); the threaded code -- parallel/, run/, studies/, the IK --
# keeps ThreadSanitizer. They were 40 % of the TSan build.
if(VARIPLAN_SANITIZE MATCHES "thread")
  set_source_files_properties(${VARIPLAN_HEAVY_NUMERIC_SOURCES} PROPERTIES COMPILE_OPTIONS -fno-sanitize=thread)
endif()
