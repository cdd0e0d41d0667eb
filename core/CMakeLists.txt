# Headless core: the standard library, Eigen and Qt Core (thread pool, JSON, resources) only;
# never Qt Gui or Widgets.
add_library(variplan_core STATIC
  model/SerialArm.h model/SerialArm.cpp
  model/Kinematics.h model/Kinematics.cpp
  model/PlanarPkm.h model/PlanarPkm.cpp
  model/GenericLinearSolve.h model/GoughStewart.h model/GoughStewartKinematicsT.h model/GoughStewart.cpp
  dynamics/PkmDynamics.h dynamics/PkmDynamics.cpp
  dynamics/PkmForceDerivatives.h dynamics/PkmForceDerivatives.cpp
  dynamics/GoughStewartDynamics.h dynamics/GoughStewartDynamicsT.h dynamics/GoughStewartDynamics.cpp
  dynamics/SerialArmDynamics.h dynamics/SerialArmDynamicsT.h dynamics/SerialArmDynamics.cpp
  dynamics/SerialArmForceDerivatives.h dynamics/SerialArmForceDerivatives.cpp
  dynamics/TimedJointTrajectory.h dynamics/TimedJointTrajectory.cpp
  path/Path.h path/Path.cpp
  path/PathShapes.h path/PathShapes.cpp
  path/JointPathSpline.h path/JointPathSpline.cpp
  ik/IkResult.h ik/IkSolver.h ik/IkSolver.cpp
  ik/SeedSteepestDescent.h ik/SeedSteepestDescent.cpp
  ik/SecondaryCriterion.h ik/SecondaryCriterion.cpp
  ik/NewtonSolver.h ik/NewtonSolver.cpp
  validation/ValidationReport.h
  parallel/CancelToken.h parallel/ProgressBatch.h parallel/ThreadSanitizer.h
  parallel/TrajectoryResult.h parallel/TrajectoryResult.cpp
  parallel/TrajectorySolver.h parallel/TrajectorySolver.cpp
  parallel/JobRunner.h parallel/JobRunner.cpp
  io/CsvNumber.h io/CsvNumber.cpp
  io/TextFormat.h io/TextFormat.cpp
  io/ActuatorJson.h io/ActuatorJson.cpp
  io/FileIo.h io/FileIo.cpp
  io/PathCsv.h io/PathCsv.cpp
  io/JointCsv.h io/JointCsv.cpp
  io/JsonReader.h io/JsonReader.cpp
  io/Scenario.h io/Scenario.cpp
  studies/Seed000Tables.h studies/Seed000Tables.cpp
  studies/Seed001Table2.h studies/Seed001Table2.cpp
  studies/PlanningStudies.h studies/PlanningStudies.cpp
  studies/SpeedUpMeasurement.h studies/SpeedUpMeasurement.cpp
  planning/NlpProblem.h planning/NlpProblem.cpp
  planning/NonFiniteEvaluation.h planning/InjectedFault.h planning/InjectedFault.cpp
  planning/PlanningRobot.h planning/NestedAutoDiff.h
  planning/PkmPlanningRobot.h planning/PkmPlanningRobot.cpp
  planning/GoughStewartPlanningRobot.h planning/GoughStewartPlanningRobot.cpp
  planning/SerialArmPlanningRobot.h planning/SerialArmPlanningRobot.cpp
  planning/TimeEnergyProblem.h planning/TimeEnergyProblem.cpp
  planning/ArmPlanningCase.h planning/ArmPlanningCase.cpp
  planning/SmoothJointPath.h planning/SmoothJointPath.cpp
  planning/PathTimingGrid.h planning/PathTimingGrid.cpp
  planning/Reachability.h planning/Reachability.cpp
  planning/PathTimingProblem.h planning/PathTimingProblem.cpp
  planning/BarrierSolver.h planning/BarrierSolver.cpp
  planning/ArmPathTiming.h planning/ArmPathTiming.cpp
  planning/PlanResult.h planning/PlanProgress.h
  planning/IpoptSolver.h planning/IpoptSolver.cpp
  planning/Lbfgs.h planning/Lbfgs.cpp
  planning/StagewiseNewton.h planning/StagewiseNewton.cpp
  planning/Continuation.h planning/Continuation.cpp
  planning/NewtonPreconditioner.h planning/NewtonPreconditioner.cpp
  planning/AugmentedLagrangian.h planning/AugmentedLagrangian.cpp
  planning/LagrangianModel.h
  planning/Seed001Scenarios.h planning/Seed001Scenarios.cpp
  planning/HexapodPlanningCase.h planning/HexapodPlanningCase.cpp
  io/PlanCsv.h io/PlanCsv.cpp
  io/PlanningScenario.h io/PlanningScenario.cpp
  io/HexapodScenario.h io/HexapodScenario.cpp
  io/Project.h io/Project.cpp
  io/ProjectOptions.h io/ProjectOptions.cpp
  run/ProjectRuns.h run/ProjectRuns.cpp
)
target_include_directories(variplan_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(variplan_core PUBLIC Qt6::Core Eigen3::Eigen PRIVATE PkgConfig::IPOPT variplan_warnings)
# The shipped scenarios, compiled in so built-in names work from any folder.
qt_add_resources(variplan_core variplan_scenarios
  PREFIX "/scenarios"
  BASE "${PROJECT_SOURCE_DIR}/resources/scenarios"
  FILES
    "${PROJECT_SOURCE_DIR}/resources/scenarios/seed000-square.json"
    "${PROJECT_SOURCE_DIR}/resources/scenarios/seed000-lozenge.json"
    "${PROJECT_SOURCE_DIR}/resources/scenarios/seed000-circle.json"
)

# Under address,undefined every translation unit gets both (the NaN that made the hexapod with
# friction unplannable came from this very arithmetic).
set(VARIPLAN_HEAVY_NUMERIC_SOURCES
    planning/GoughStewartPlanningRobot.cpp planning/SerialArmPlanningRobot.cpp planning/PkmPlanningRobot.cpp
    planning/TimeEnergyProblem.cpp planning/NewtonPreconditioner.cpp model/GoughStewart.cpp
    dynamics/GoughStewartDynamics.cpp)
# Under thread the same units are not instrumented either: they hold no shared state and take no
# locks (each job plans its own problem); the threaded code -- parallel/, run/, studies/, the IK --
# keeps ThreadSanitizer. They were 40 % of the TSan build.
if(VARIPLAN_SANITIZE MATCHES "thread")
  set_source_files_properties(${VARIPLAN_HEAVY_NUMERIC_SOURCES} PROPERTIES COMPILE_OPTIONS -fno-sanitize=thread)
endif()
