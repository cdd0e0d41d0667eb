#include "ProjectFields.h"
#include "robots/GoughStewartCase.h"
#include "robots/PlanarPkmCase.h"
#include "robots/SerialArmCase.h"

#include <numbers>

namespace variplan::gui {

namespace {
constexpr double kMm = 1000.0;
constexpr double kDeg = 180.0 / std::numbers::pi;

/// A field read and written through a member path on the project.
template <class Get>
ProjectField field(const char* key, const char* label, const char* unit, double scale, const char* help, Get access,
                   const char* siUnit = "", bool integer = false)
{
    return {{key, QObject::tr(label), unit, scale, QObject::tr(help), integer, siUnit},
            [access](const Project& p) { return static_cast<double>(access(const_cast<Project&>(p))); },
            [access](Project& p, double v) {
                auto& target = access(p);
                target = static_cast<std::remove_reference_t<decltype(target)>>(v);
            }};
}
/// A field that sets several numbers at once (all six leg limits, a weight times the identity).
ProjectField uniform(const char* key, const char* label, const char* unit, const char* help,
                     std::function<double(const Project&)> get, std::function<void(Project&, double)> set)
{
    return {{key, QObject::tr(label), unit, 1.0, QObject::tr(help), false, ""}, std::move(get), std::move(set)};
}
}  // namespace

const std::vector<ProjectField>& armRobotFields()
{
    static const std::vector<ProjectField> f{
        field("arm.robot.payload_mass", "Payload", "kg", 1, "Point mass at the end effector", [](Project& p) -> double& { return p.robotCase<SerialArmCase>().scenario.arm.payloadMass; }),
        field("arm.robot.gravity", "Gravity", "m/s²", 1, "Along -y (the arm's plane is vertical)", [](Project& p) -> double& { return p.robotCase<SerialArmCase>().scenario.arm.gravity; }),
    };
    return f;
}

const std::vector<ProjectField>& pkmRobotFields()
{
    static const std::vector<ProjectField> f{
        field("pkm.robot.R", "Rail half-distance R", "mm", kMm, "Rails at x = ±R", [](Project& p) -> double& { return p.robotCase<PlanarPkmCase>().pkm.baseHalfWidth; }, "m"),
        field("pkm.robot.r", "Platform half-width r", "mm", kMm, "Platform joints at x ± r", [](Project& p) -> double& { return p.robotCase<PlanarPkmCase>().pkm.platformHalfWidth; }, "m"),
        field("pkm.robot.L", "Leg length L", "mm", kMm, "Parallelogram leg length", [](Project& p) -> double& { return p.robotCase<PlanarPkmCase>().pkm.legLength; }, "m"),
        field("pkm.robot.end_effector_mass", "End-effector mass", "kg", 1, "m_p", [](Project& p) -> double& { return p.robotCase<PlanarPkmCase>().pkm.endEffectorMass; }),
        field("pkm.robot.leg_mass", "Leg mass", "kg", 1, "m_l, per leg", [](Project& p) -> double& { return p.robotCase<PlanarPkmCase>().pkm.legMass; }),
        field("pkm.robot.slider_mass", "Slider mass", "kg", 1, "m_s, per slider", [](Project& p) -> double& { return p.robotCase<PlanarPkmCase>().pkm.sliderMass; }),
        field("pkm.robot.gravity", "Gravity", "m/s²", 1, "Along -y", [](Project& p) -> double& { return p.robotCase<PlanarPkmCase>().pkm.gravity; }),
        field("pkm.robot.force_min[0]", "Force min slider 1", "N", 1, "tau_1 >= min", [](Project& p) -> double& { return p.robotCase<PlanarPkmCase>().pkm.forceMin[0]; }),
        field("pkm.robot.force_max[0]", "Force max slider 1", "N", 1, "tau_1 <= max", [](Project& p) -> double& { return p.robotCase<PlanarPkmCase>().pkm.forceMax[0]; }),
        field("pkm.robot.force_min[1]", "Force min slider 2", "N", 1, "tau_2 >= min", [](Project& p) -> double& { return p.robotCase<PlanarPkmCase>().pkm.forceMin[1]; }),
        field("pkm.robot.force_max[1]", "Force max slider 2", "N", 1, "tau_2 <= max", [](Project& p) -> double& { return p.robotCase<PlanarPkmCase>().pkm.forceMax[1]; }),
        field("pkm.robot.workspace.x_min", "Workspace x min", "mm", kMm, "The box the end effector stays in", [](Project& p) -> double& { return p.robotCase<PlanarPkmCase>().pkm.workspace.xMin; }, "m"),
        field("pkm.robot.workspace.x_max", "Workspace x max", "mm", kMm, "The box the end effector stays in", [](Project& p) -> double& { return p.robotCase<PlanarPkmCase>().pkm.workspace.xMax; }, "m"),
        field("pkm.robot.workspace.y_min", "Workspace y min", "mm", kMm, "The box the end effector stays in", [](Project& p) -> double& { return p.robotCase<PlanarPkmCase>().pkm.workspace.yMin; }, "m"),
        field("pkm.robot.workspace.y_max", "Workspace y max", "mm", kMm, "The box the end effector stays in", [](Project& p) -> double& { return p.robotCase<PlanarPkmCase>().pkm.workspace.yMax; }, "m"),
    };
    return f;
}

const std::vector<ProjectField>& pkmActuatorFields()
{
    static const std::vector<ProjectField> f{
        field("pkm.robot.actuator.pitch", "Ballscrew pitch", "mm", kMm, "Slider travel per screw revolution", [](Project& p) -> double& { return p.robotCase<PlanarPkmCase>().pkm.actuator.pitch; }, "m"),
        field("pkm.robot.actuator.gear_ratio", "Gear ratio", "", 1, "Motor revolutions per screw revolution", [](Project& p) -> double& { return p.robotCase<PlanarPkmCase>().pkm.actuator.gearRatio; }),
        field("pkm.robot.actuator.screw_inertia", "Screw inertia", "kg m²", 1, "J_s", [](Project& p) -> double& { return p.robotCase<PlanarPkmCase>().pkm.actuator.screwInertia; }),
        field("pkm.robot.actuator.motor_inertia", "Motor inertia", "kg m²", 1, "J_m", [](Project& p) -> double& { return p.robotCase<PlanarPkmCase>().pkm.actuator.motorInertia; }),
        field("pkm.robot.actuator.screw_damping", "Screw damping", "N m s/rad", 1, "b_s", [](Project& p) -> double& { return p.robotCase<PlanarPkmCase>().pkm.actuator.screwDamping; }),
        field("pkm.robot.actuator.motor_damping", "Motor damping", "N m s/rad", 1, "b_m", [](Project& p) -> double& { return p.robotCase<PlanarPkmCase>().pkm.actuator.motorDamping; }),
    };
    return f;
}

const std::vector<ProjectField>& pkmFrictionFields()
{
    static const std::vector<ProjectField> f{
        field("pkm.robot.friction.viscous", "Viscous friction", "N s/m", 1, "F_v, per slider", [](Project& p) -> double& { return p.robotCase<PlanarPkmCase>().pkm.friction.viscous; }),
        field("pkm.robot.friction.coulomb", "Coulomb friction", "N", 1, "F_c, per slider", [](Project& p) -> double& { return p.robotCase<PlanarPkmCase>().pkm.friction.coulomb; }),
        field("pkm.robot.friction.smoothing", "Sign smoothing", "mm/s", kMm, "sgn(v) ~ tanh(v / smoothing)", [](Project& p) -> double& { return p.robotCase<PlanarPkmCase>().pkm.friction.smoothing; }, "m/s"),
    };
    return f;
}

const std::vector<ProjectField>& ikFields()
{
    static const std::vector<ProjectField> f{
        field("arm.solver.seed.initial_gain", "Seed: initial gain K0", "mm units", 1e-3,
              "The paper's K0 in its millimetre units: K_SI = K_mm x 1e3 (distance objective) or x 1e6 (squared error)", [](Project& p) -> double& { return p.robotCase<SerialArmCase>().scenario.seed.initialGain; }, "SI"),
        field("arm.solver.seed.decrement_factor", "Seed: decrement factor", "", 1, "K <- K / factor when the distance grows (> 1)", [](Project& p) -> double& { return p.robotCase<SerialArmCase>().scenario.seed.decrementFactor; }),
        field("arm.solver.seed.max_error", "Seed: max error", "mm", kMm, "Iterate while the distance exceeds it", [](Project& p) -> double& { return p.robotCase<SerialArmCase>().scenario.seed.maxError; }, "m"),
        field("arm.solver.seed.max_iterations", "Seed: iteration cap", "", 1, "Per point", [](Project& p) -> int& { return p.robotCase<SerialArmCase>().scenario.seed.maxIterations; }, "", true),
        field("arm.solver.newton.tolerance", "Newton: tolerance", "mm", kMm, "Positional error to reach", [](Project& p) -> double& { return p.robotCase<SerialArmCase>().scenario.newton.tolerance; }, "m"),
        field("arm.solver.seed.criterion_weight", "Seed: criterion weight λ", "", 1, "Weight of g in the seed's functional E + λg (E in m for the distance objective)", [](Project& p) -> double& { return p.robotCase<SerialArmCase>().scenario.seed.criterionWeight; }),
        field("arm.solver.newton.criterion_weight", "Newton: criterion weight λ", "", 1, "Weight of the secondary criterion in the null space", [](Project& p) -> double& { return p.robotCase<SerialArmCase>().scenario.newton.criterionWeight; }),
        field("arm.trajectory.threads", "Threads", "", 1, "Workers (0 = one per core)", [](Project& p) -> int& { return p.robotCase<SerialArmCase>().scenario.trajectory.threads; }, "", true),
        field("arm.trajectory.chunk_size", "Chunk size", "points", 1, "Points per chunk of the chunked scheme", [](Project& p) -> int& { return p.robotCase<SerialArmCase>().scenario.trajectory.chunkSize; }, "", true),
        field("arm.trajectory.report_interval", "Report interval", "points", 1, "Points per progress batch, at least (the chunked scheme reports whole chunks)", [](Project& p) -> int& { return p.robotCase<SerialArmCase>().scenario.trajectory.reportInterval; }, "", true),
        field("arm.trajectory.iteration_budget_per_point", "Iteration budget", "per point", 1, "The solve stops once its points used this many iterations on average (the rest stay unsolved)", [](Project& p) -> int& { return p.robotCase<SerialArmCase>().scenario.trajectory.iterationBudgetPerPoint; }, "", true),
        field("arm.path.points", "Path points", "", 1, "Points after resampling by arc length", [](Project& p) -> std::size_t& { return p.robotCase<SerialArmCase>().scenario.pathSpec.count; }, "", true),
    };
    return f;
}

const std::vector<ProjectField>& armPlanningFields()
{
    static const std::vector<ProjectField> f{
        field("arm_planning.intervals", "Intervals N", "", 1, "Sampling intervals", [](Project& p) -> int& { return p.robotCase<SerialArmCase>().planning.intervals; }, "", true),
        field("arm_planning.h_min", "h min", "ms", 1e3, "Shortest sampling period", [](Project& p) -> double& { return p.robotCase<SerialArmCase>().planning.hMin; }, "s"),
        field("arm_planning.h_max", "h max", "ms", 1e3, "Longest sampling period", [](Project& p) -> double& { return p.robotCase<SerialArmCase>().planning.hMax; }, "s"),
        field("arm_planning.max_time", "T max", "s", 1, "Upper bound on the travel time (0: none)", [](Project& p) -> double& { return p.robotCase<SerialArmCase>().planning.maxTime; }),
        field("arm_planning.torque_limit", "Torque limit", "N m", 1, "|tau_i| <= limit for every joint", [](Project& p) -> double& { return p.robotCase<SerialArmCase>().planning.torqueLimit; }),
        field("arm_planning.max_joint_speed", "Joint speed limit", "deg/s", kDeg, "|qd_i| <= limit for every joint (0: none)", [](Project& p) -> double& { return p.robotCase<SerialArmCase>().planning.maxJointSpeed; }, "rad/s"),
        field("arm_planning.max_joint_acceleration", "Joint acceleration limit", "deg/s²", kDeg, "|qdd_i| <= limit for every joint (0: none)", [](Project& p) -> double& { return p.robotCase<SerialArmCase>().planning.maxJointAcceleration; }, "rad/s²"),
        field("arm_planning.passages", "Passages (evenly spaced)", "", 1, "Used when none are placed on the canvas", [](Project& p) -> int& { return p.robotCase<SerialArmCase>().planning.passages; }, "", true),
        field("arm_planning.passage_tolerance", "Passage tolerance", "deg", kDeg, "|q_k - q_ik| <= tolerance", [](Project& p) -> double& { return p.robotCase<SerialArmCase>().planning.passageTolerance; }, "rad"),
        field("arm_planning.u", "Weight U (x I)", "1/(N² m² s)", 1, "On the joint torques", [](Project& p) -> double& { return p.robotCase<SerialArmCase>().planning.u; }),
        field("arm_planning.q", "Weight Q (x I)", "", 1, "On the joint rates", [](Project& p) -> double& { return p.robotCase<SerialArmCase>().planning.q; }),
        field("arm_planning.iota", "Weight ι (time)", "1/s", 1, "Cost per second of travel", [](Project& p) -> double& { return p.robotCase<SerialArmCase>().planning.iota; }),
        field("arm_planning.initial_speed", "Initial profile speed", "deg/s", kDeg, "Cruise speed of the trapezoidal initial profile", [](Project& p) -> double& { return p.robotCase<SerialArmCase>().planning.initialSpeed; }, "rad/s"),
        field("arm_planning.initial_acceleration", "Initial profile acceleration", "deg/s²", kDeg, "Of the trapezoidal initial profile", [](Project& p) -> double& { return p.robotCase<SerialArmCase>().planning.initialAcceleration; }, "rad/s²"),
    };
    return f;
}

const std::vector<ProjectField>& pkmPlanningFields()
{
    static const std::vector<ProjectField> f{
        field("pkm.planning.start[0]", "Start x", "mm", kMm, "At rest", [](Project& p) -> double& { return p.robotCase<PlanarPkmCase>().settings.start[0]; }, "m"),
        field("pkm.planning.start[1]", "Start y", "mm", kMm, "At rest", [](Project& p) -> double& { return p.robotCase<PlanarPkmCase>().settings.start[1]; }, "m"),
        field("pkm.planning.target[0]", "Target x", "mm", kMm, "At rest", [](Project& p) -> double& { return p.robotCase<PlanarPkmCase>().settings.target[0]; }, "m"),
        field("pkm.planning.target[1]", "Target y", "mm", kMm, "At rest", [](Project& p) -> double& { return p.robotCase<PlanarPkmCase>().settings.target[1]; }, "m"),
        field("pkm.planning.intervals", "Intervals N", "", 1, "Sampling intervals", [](Project& p) -> int& { return p.robotCase<PlanarPkmCase>().settings.intervals; }, "", true),
        field("pkm.planning.h_min", "h min", "ms", 1e3, "Shortest sampling period", [](Project& p) -> double& { return p.robotCase<PlanarPkmCase>().settings.hMin; }, "s"),
        field("pkm.planning.h_max", "h max", "ms", 1e3, "Longest sampling period", [](Project& p) -> double& { return p.robotCase<PlanarPkmCase>().settings.hMax; }, "s"),
        field("pkm.planning.max_time", "T max", "s", 1, "Upper bound on the travel time (0: none)", [](Project& p) -> double& { return p.robotCase<PlanarPkmCase>().settings.maxTime; }),
        field("pkm.planning.type1_margin", "Type-1 margin", "", 1, "Minimum leg elevation sine (0: off)", [](Project& p) -> double& { return p.robotCase<PlanarPkmCase>().settings.type1Margin; }),
        field("pkm.planning.type2_margin", "Type-2 margin", "", 1, "Minimum sine between the legs (0: off)", [](Project& p) -> double& { return p.robotCase<PlanarPkmCase>().settings.type2Margin; }),
        field("pkm.planning.max_speed", "Max speed", "m/s", 1, "Per coordinate (0: unbounded)", [](Project& p) -> double& { return p.robotCase<PlanarPkmCase>().settings.maxSpeed; }),
        field("pkm.planning.max_acceleration", "Max acceleration", "m/s²", 1, "Per coordinate (0: unbounded)", [](Project& p) -> double& { return p.robotCase<PlanarPkmCase>().settings.maxAcceleration; }),
        field("pkm.planning.weights.U[0]", "U₁₁", "1/(N² s)", 1, "Weight on slider force 1", [](Project& p) -> double& { return p.robotCase<PlanarPkmCase>().settings.weights.U(0, 0); }),
        field("pkm.planning.weights.U[1]", "U₂₂", "1/(N² s)", 1, "Weight on slider force 2", [](Project& p) -> double& { return p.robotCase<PlanarPkmCase>().settings.weights.U(1, 1); }),
        field("pkm.planning.weights.Q[0]", "Q₁₁", "", 1, "Weight on the EE speed in x", [](Project& p) -> double& { return p.robotCase<PlanarPkmCase>().settings.weights.Q(0, 0); }),
        field("pkm.planning.weights.Q[1]", "Q₂₂", "", 1, "Weight on the EE speed in y", [](Project& p) -> double& { return p.robotCase<PlanarPkmCase>().settings.weights.Q(1, 1); }),
        field("pkm.planning.weights.iota", "ι (time)", "1/s", 1, "Cost per second of travel", [](Project& p) -> double& { return p.robotCase<PlanarPkmCase>().settings.weights.iota; }),
        field("pkm.planning.weights.delta", "δ (singularity)", "", 1, "Weight of the singularity cost (0: none)", [](Project& p) -> double& { return p.robotCase<PlanarPkmCase>().settings.weights.delta; }),
        field("pkm.planning.initial_speed", "Initial profile speed", "mm/s", kMm, "Cruise speed of the trapezoidal initial profile (Fig. 7)", [](Project& p) -> double& { return p.robotCase<PlanarPkmCase>().settings.initialSpeed; }, "m/s"),
        field("pkm.planning.initial_acceleration", "Initial profile acceleration", "mm/s²", kMm, "Of the trapezoidal initial profile", [](Project& p) -> double& { return p.robotCase<PlanarPkmCase>().settings.initialAcceleration; }, "m/s²"),
    };
    return f;
}

const std::vector<ProjectField>& hexapodRobotFields()
{
    static const std::vector<ProjectField> f{
        field("hexapod.robot.platform_mass", "Platform mass", "kg", 1, "m_E (eq. 15)", [](Project& p) -> double& { return p.robotCase<GoughStewartCase>().hexapod.platformMass; }),
        field("hexapod.robot.cylinder_mass", "Cylinder mass", "kg", 1, "m1 per leg, at l1 from the base joint (eq. 17)", [](Project& p) -> double& { return p.robotCase<GoughStewartCase>().hexapod.cylinderMass; }),
        field("hexapod.robot.cylinder_offset", "Cylinder centre l1", "mm", kMm, "From the base joint along the leg", [](Project& p) -> double& { return p.robotCase<GoughStewartCase>().hexapod.cylinderOffset; }, "m"),
        field("hexapod.robot.piston_mass", "Piston mass", "kg", 1, "m2 per leg, at l2 from the platform joint", [](Project& p) -> double& { return p.robotCase<GoughStewartCase>().hexapod.pistonMass; }),
        field("hexapod.robot.piston_offset", "Piston centre l2", "mm", kMm, "From the platform joint along the leg", [](Project& p) -> double& { return p.robotCase<GoughStewartCase>().hexapod.pistonOffset; }, "m"),
        field("hexapod.robot.leg_min", "Leg stroke min", "mm", kMm, "Shortest leg (eq. 60)", [](Project& p) -> double& { return p.robotCase<GoughStewartCase>().hexapod.legMin; }, "m"),
        field("hexapod.robot.leg_max", "Leg stroke max", "mm", kMm, "Longest leg (eq. 60)", [](Project& p) -> double& { return p.robotCase<GoughStewartCase>().hexapod.legMax; }, "m"),
        uniform("hexapod.robot.force_max", "Leg force limit", "N", "|f_i| <= limit for every leg (min = -limit)",
                [](const Project& p) { return p.robotCase<GoughStewartCase>().hexapod.forceMax[0]; },
                [](Project& p, double v) { p.robotCase<GoughStewartCase>().hexapod.forceMax.setConstant(v); p.robotCase<GoughStewartCase>().hexapod.forceMin.setConstant(-v); }),
        field("hexapod.robot.gravity", "Gravity", "m/s²", 1, "Along -z", [](Project& p) -> double& { return p.robotCase<GoughStewartCase>().hexapod.gravity; }),
    };
    return f;
}

const std::vector<ProjectField>& hexapodPlanningFields()
{
    static const std::vector<ProjectField> f{
        field("hexapod.planning.intervals", "Intervals N", "", 1, "Sampling intervals", [](Project& p) -> int& { return p.robotCase<GoughStewartCase>().settings.intervals; }, "", true),
        field("hexapod.planning.h_min", "h min", "ms", 1e3, "Shortest sampling period", [](Project& p) -> double& { return p.robotCase<GoughStewartCase>().settings.hMin; }, "s"),
        field("hexapod.planning.h_max", "h max", "ms", 1e3, "Longest sampling period", [](Project& p) -> double& { return p.robotCase<GoughStewartCase>().settings.hMax; }, "s"),
        field("hexapod.planning.max_time", "T max", "s", 1, "Upper bound on the travel time (0: none)", [](Project& p) -> double& { return p.robotCase<GoughStewartCase>().settings.maxTime; }),
        field("hexapod.planning.singularity_margin", "Singularity margin", "", 1, "det J⁻¹ / det J⁻¹(home) >= this (0: off)", [](Project& p) -> double& { return p.robotCase<GoughStewartCase>().singularityMargin; }),
        uniform("hexapod.planning.weights.U", "U (times I)", "1/(N² s)", "Weight on the leg forces, the same for all six",
                [](const Project& p) { return p.robotCase<GoughStewartCase>().settings.weights.U(0, 0); },
                [](Project& p, double v) { p.robotCase<GoughStewartCase>().settings.weights.U = v * Eigen::MatrixXd::Identity(6, 6); }),
        uniform("hexapod.planning.weights.Q", "Q (times I)", "", "Weight on the pose rates, the same for all six",
                [](const Project& p) { return p.robotCase<GoughStewartCase>().settings.weights.Q(0, 0); },
                [](Project& p, double v) { p.robotCase<GoughStewartCase>().settings.weights.Q = v * Eigen::MatrixXd::Identity(6, 6); }),
        field("hexapod.planning.weights.iota", "ι (time)", "1/s", 1, "Cost per second of travel", [](Project& p) -> double& { return p.robotCase<GoughStewartCase>().settings.weights.iota; }),
        field("hexapod.planning.weights.delta", "δ (singularity)", "", 1, "Weight of the singularity cost (0: none)", [](Project& p) -> double& { return p.robotCase<GoughStewartCase>().settings.weights.delta; }),
    };
    return f;
}

const std::vector<ProjectField>& solverFields()
{
    static const std::vector<ProjectField> f{
        field("planner.al.initial_penalty", "AL: initial penalty ρ₀", "", 1, "rho_0", [](Project& p) -> double& { return p.planner.al.initialPenalty; }),
        field("planner.al.penalty_increase", "AL: penalty increase", "", 1, "rho <- factor rho (> 1)", [](Project& p) -> double& { return p.planner.al.penaltyIncrease; }),
        field("planner.al.max_penalty", "AL: max penalty", "", 1, "rho stops growing here", [](Project& p) -> double& { return p.planner.al.maxPenalty; }),
        field("planner.al.feasibility_tolerance", "AL: feasibility tolerance", "", 1, "eta*", [](Project& p) -> double& { return p.planner.al.feasibilityTolerance; }),
        field("planner.al.optimality_tolerance", "AL: optimality tolerance", "", 1, "omega*", [](Project& p) -> double& { return p.planner.al.optimalityTolerance; }),
        field("planner.al.max_outer_iterations", "AL: outer iterations", "", 1, "Limit", [](Project& p) -> int& { return p.planner.al.maxOuterIterations; }, "", true),
        field("planner.al.continuation_intervals", "AL: continuation from N", "", 1, "Coarsest level of the continuation in N (0 = off)", [](Project& p) -> int& { return p.planner.al.continuationIntervals; }, "", true),
        field("planner.al.max_stagewise_iterations", "AL: DDP iterations", "", 1, "Per outer iteration (ddp inner loop)", [](Project& p) -> int& { return p.planner.al.stagewiseMaxIterations; }, "", true),
        field("planner.al.max_total_inner_iterations", "AL: inner iteration budget", "", 1, "Inner iterations over the whole solve (0 = 20 x the per-outer cap)", [](Project& p) -> int& { return p.planner.al.maxTotalInnerIterations; }, "", true),
        field("planner.al.max_inner_iterations", "AL: L-BFGS iterations", "", 1, "Per outer iteration", [](Project& p) -> int& { return p.planner.al.inner.maxIterations; }, "", true),
        field("planner.al.lbfgs_memory", "AL: L-BFGS memory", "pairs", 1, "Stored (s, y) pairs", [](Project& p) -> int& { return p.planner.al.inner.memory; }, "", true),
        field("planner.ipopt.tolerance", "Ipopt: tol", "", 1, "Ipopt's tol", [](Project& p) -> double& { return p.planner.ipopt.tolerance; }),
        field("planner.ipopt.constraint_tolerance", "Ipopt: constr_viol_tol", "", 1, "Ipopt's constr_viol_tol", [](Project& p) -> double& { return p.planner.ipopt.constraintTolerance; }),
        field("planner.ipopt.max_iterations", "Ipopt: max_iter", "", 1, "Ipopt's max_iter", [](Project& p) -> int& { return p.planner.ipopt.maxIterations; }, "", true),
    };
    return f;
}

}  // namespace variplan::gui
