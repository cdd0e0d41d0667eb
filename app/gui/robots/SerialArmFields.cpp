#include "robots/SerialArmFields.h"

namespace variplan::gui {

const std::vector<ProjectField>& armRobotFields()
{
    static const std::vector<ProjectField> f{
        memberField("serial-arm.robot.payload_mass", "Payload", "kg", 1, "Point mass at the end effector", [](Project& p) -> double& { return armCase(p).scenario.arm.payloadMass; }),
        memberField("serial-arm.robot.gravity", "Gravity", "m/s²", 1, "Along -y (the arm's plane is vertical)", [](Project& p) -> double& { return armCase(p).scenario.arm.gravity; }),
    };
    return f;
}

const std::vector<ProjectField>& ikFields()
{
    static const std::vector<ProjectField> f{
        memberField("serial-arm.solver.adaptive_gain.initial_gain", "Adaptive gain: initial gain K0", "mm units", 1e-3,
              "The paper's K0 in its millimetre units: K_SI = K_mm x 1e3 (distance objective) or x 1e6 (squared error)", [](Project& p) -> double& { return armCase(p).scenario.adaptiveGain.initialGain; }, "SI"),
        memberField("serial-arm.solver.adaptive_gain.decrement_factor", "Adaptive gain: decrement factor", "", 1, "K <- K / factor when the distance grows (> 1)", [](Project& p) -> double& { return armCase(p).scenario.adaptiveGain.decrementFactor; }),
        memberField("serial-arm.solver.adaptive_gain.max_error", "Adaptive gain: max error", "mm", kShownMm, "Iterate while the distance exceeds it", [](Project& p) -> double& { return armCase(p).scenario.adaptiveGain.maxError; }, "m"),
        memberField("serial-arm.solver.adaptive_gain.max_iterations", "Adaptive gain: iteration cap", "", 1, "Per point", [](Project& p) -> int& { return armCase(p).scenario.adaptiveGain.maxIterations; }, "", true),
        memberField("serial-arm.solver.newton.tolerance", "Newton: tolerance", "mm", kShownMm, "Positional error to reach", [](Project& p) -> double& { return armCase(p).scenario.newton.tolerance; }, "m"),
        memberField("serial-arm.solver.adaptive_gain.criterion_weight", "Adaptive gain: criterion weight λ", "", 1, "Weight of g in the seed's functional E + λg (E in m for the distance objective)", [](Project& p) -> double& { return armCase(p).scenario.adaptiveGain.criterionWeight; }),
        memberField("serial-arm.solver.newton.criterion_weight", "Newton: criterion weight λ", "", 1, "Weight of the secondary criterion in the null space", [](Project& p) -> double& { return armCase(p).scenario.newton.criterionWeight; }),
        memberField("serial-arm.trajectory.threads", "Threads", "", 1, "Workers (0 = one per core)", [](Project& p) -> int& { return armCase(p).scenario.trajectory.threads; }, "", true),
        memberField("serial-arm.trajectory.chunk_size", "Chunk size", "points", 1, "Points per chunk of the chunked scheme", [](Project& p) -> int& { return armCase(p).scenario.trajectory.chunkSize; }, "", true),
        memberField("serial-arm.trajectory.report_interval", "Report interval", "points", 1, "Points per progress batch, at least (the chunked scheme reports whole chunks)", [](Project& p) -> int& { return armCase(p).scenario.trajectory.reportInterval; }, "", true),
        memberField("serial-arm.trajectory.iteration_budget_per_point", "Iteration budget", "per point", 1, "The solve stops once its points used this many iterations on average (the rest stay unsolved)", [](Project& p) -> int& { return armCase(p).scenario.trajectory.iterationBudgetPerPoint; }, "", true),
        memberField("serial-arm.path.points", "Path points", "", 1, "Points after resampling by arc length", [](Project& p) -> std::size_t& { return armCase(p).scenario.pathSpec.count; }, "", true),
    };
    return f;
}

const std::vector<ProjectField>& armPlanningFields()
{
    static const std::vector<ProjectField> f{
        memberField("serial-arm-planning.intervals", "Intervals N", "", 1, "Sampling intervals", [](Project& p) -> int& { return armCase(p).planning.intervals; }, "", true),
        memberField("serial-arm-planning.h_min", "h min", "ms", 1e3, "Shortest sampling period", [](Project& p) -> double& { return armCase(p).planning.hMin; }, "s"),
        memberField("serial-arm-planning.h_max", "h max", "ms", 1e3, "Longest sampling period", [](Project& p) -> double& { return armCase(p).planning.hMax; }, "s"),
        memberField("serial-arm-planning.max_time", "T max", "s", 1, "Upper bound on the travel time (0: none)", [](Project& p) -> double& { return armCase(p).planning.maxTime; }),
        memberField("serial-arm-planning.torque_limit", "Torque limit", "N m", 1, "|tau_i| <= limit for every joint", [](Project& p) -> double& { return armCase(p).planning.torqueLimit; }),
        memberField("serial-arm-planning.max_joint_speed", "Joint speed limit", "deg/s", kShownDeg, "|qd_i| <= limit for every joint (0: none)", [](Project& p) -> double& { return armCase(p).planning.maxJointSpeed; }, "rad/s"),
        memberField("serial-arm-planning.max_joint_acceleration", "Joint acceleration limit", "deg/s²", kShownDeg, "|qdd_i| <= limit for every joint (0: none)", [](Project& p) -> double& { return armCase(p).planning.maxJointAcceleration; }, "rad/s²"),
        memberField("serial-arm-planning.passages", "Passages (evenly spaced)", "", 1, "Used when none are placed on the canvas", [](Project& p) -> int& { return armCase(p).planning.passages; }, "", true),
        memberField("serial-arm-planning.passage_tolerance", "Passage tolerance", "deg", kShownDeg, "|q_k - q_ik| <= tolerance", [](Project& p) -> double& { return armCase(p).planning.passageTolerance; }, "rad"),
        memberField("serial-arm-planning.u", "Weight U (x I)", "1/(N² m² s)", 1, "On the joint torques", [](Project& p) -> double& { return armCase(p).planning.u; }),
        memberField("serial-arm-planning.q", "Weight Q (x I)", "s/rad²", 1, "On the joint rates", [](Project& p) -> double& { return armCase(p).planning.q; }),
        memberField("serial-arm-planning.iota", "Weight ι (time)", "1/s", 1, "Cost per second of travel", [](Project& p) -> double& { return armCase(p).planning.iota; }),
        memberField("serial-arm-planning.initial_speed", "Initial profile speed", "deg/s", kShownDeg, "Cruise speed of the trapezoidal initial profile", [](Project& p) -> double& { return armCase(p).planning.initialSpeed; }, "rad/s"),
        memberField("serial-arm-planning.initial_acceleration", "Initial profile acceleration", "deg/s²", kShownDeg, "Of the trapezoidal initial profile", [](Project& p) -> double& { return armCase(p).planning.initialAcceleration; }, "rad/s²"),
    };
    return f;
}

}  // namespace variplan::gui
