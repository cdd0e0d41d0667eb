#include "robots/FiveBarFields.h"

namespace variplan::gui {

const std::vector<ProjectField>& fiveBarRobotFields()
{
    static const std::vector<ProjectField> f{
        memberField("five-bar.robot.base_half_width", "Base half-width d", "mm", kShownMm, "The actuated joints at x = ±d", [](Project& p) -> double& { return fiveBarOf(p).bar.baseHalfWidth; }, "m"),
        memberField("five-bar.robot.proximal_length", "Proximal length l1", "mm", kShownMm, "Actuated joint to elbow", [](Project& p) -> double& { return fiveBarOf(p).bar.proximalLength; }, "m"),
        memberField("five-bar.robot.distal_length", "Distal length l2", "mm", kShownMm, "Elbow to end effector", [](Project& p) -> double& { return fiveBarOf(p).bar.distalLength; }, "m"),
        memberField("five-bar.robot.proximal_mass", "Proximal mass", "kg", 1, "m1 per proximal link (a uniform rod)", [](Project& p) -> double& { return fiveBarOf(p).bar.proximalMass; }),
        memberField("five-bar.robot.distal_mass", "Distal mass", "kg", 1, "m2 per distal link (a uniform rod)", [](Project& p) -> double& { return fiveBarOf(p).bar.distalMass; }),
        memberField("five-bar.robot.rotor_inertia", "Rotor inertia", "kg m²", 1, "J_r per actuator, about its axis", [](Project& p) -> double& { return fiveBarOf(p).bar.rotorInertia; }),
        memberField("five-bar.robot.end_effector_mass", "End-effector mass", "kg", 1, "m_p at the end effector (tool and payload)", [](Project& p) -> double& { return fiveBarOf(p).bar.endEffectorMass; }),
        memberField("five-bar.robot.gravity", "Gravity", "m/s²", 1, "Along -y (0: a horizontal mechanism)", [](Project& p) -> double& { return fiveBarOf(p).bar.gravity; }),
        memberField("five-bar.robot.torque_min[0]", "Torque min joint 1", "N m", 1, "tau_1 >= min", [](Project& p) -> double& { return fiveBarOf(p).bar.torqueMin[0]; }),
        memberField("five-bar.robot.torque_max[0]", "Torque max joint 1", "N m", 1, "tau_1 <= max", [](Project& p) -> double& { return fiveBarOf(p).bar.torqueMax[0]; }),
        memberField("five-bar.robot.torque_min[1]", "Torque min joint 2", "N m", 1, "tau_2 >= min", [](Project& p) -> double& { return fiveBarOf(p).bar.torqueMin[1]; }),
        memberField("five-bar.robot.torque_max[1]", "Torque max joint 2", "N m", 1, "tau_2 <= max", [](Project& p) -> double& { return fiveBarOf(p).bar.torqueMax[1]; }),
        memberField("five-bar.robot.workspace.x_min", "Workspace x min", "mm", kShownMm, "The box the end effector stays in", [](Project& p) -> double& { return fiveBarOf(p).bar.xMin; }, "m"),
        memberField("five-bar.robot.workspace.x_max", "Workspace x max", "mm", kShownMm, "The box the end effector stays in", [](Project& p) -> double& { return fiveBarOf(p).bar.xMax; }, "m"),
        memberField("five-bar.robot.workspace.y_min", "Workspace y min", "mm", kShownMm, "The box the end effector stays in", [](Project& p) -> double& { return fiveBarOf(p).bar.yMin; }, "m"),
        memberField("five-bar.robot.workspace.y_max", "Workspace y max", "mm", kShownMm, "The box the end effector stays in", [](Project& p) -> double& { return fiveBarOf(p).bar.yMax; }, "m"),
    };
    return f;
}

const std::vector<ProjectField>& fiveBarPlanningFields()
{
    static const std::vector<ProjectField> f{
        memberField("five-bar.planning.start[0]", "Start x", "mm", kShownMm, "At rest", [](Project& p) -> double& { return fiveBarOf(p).settings.start[0]; }, "m"),
        memberField("five-bar.planning.start[1]", "Start y", "mm", kShownMm, "At rest", [](Project& p) -> double& { return fiveBarOf(p).settings.start[1]; }, "m"),
        memberField("five-bar.planning.target[0]", "Target x", "mm", kShownMm, "At rest", [](Project& p) -> double& { return fiveBarOf(p).settings.target[0]; }, "m"),
        memberField("five-bar.planning.target[1]", "Target y", "mm", kShownMm, "At rest", [](Project& p) -> double& { return fiveBarOf(p).settings.target[1]; }, "m"),
        memberField("five-bar.planning.intervals", "Intervals N", "", 1, "Sampling intervals", [](Project& p) -> int& { return fiveBarOf(p).settings.intervals; }, "", true),
        memberField("five-bar.planning.h_min", "h min", "ms", 1e3, "Shortest sampling period", [](Project& p) -> double& { return fiveBarOf(p).settings.hMin; }, "s"),
        memberField("five-bar.planning.h_max", "h max", "ms", 1e3, "Longest sampling period", [](Project& p) -> double& { return fiveBarOf(p).settings.hMax; }, "s"),
        memberField("five-bar.planning.max_time", "T max", "s", 1, "Upper bound on the travel time (0: none)", [](Project& p) -> double& { return fiveBarOf(p).settings.maxTime; }),
        memberField("five-bar.planning.type1_margin", "Type-1 margin", "", 1, "Minimum sine between each leg's links (0: off)", [](Project& p) -> double& { return fiveBarOf(p).settings.type1Margin; }),
        memberField("five-bar.planning.type2_margin", "Type-2 margin", "", 1, "Minimum sine between the distal links (0: off)", [](Project& p) -> double& { return fiveBarOf(p).settings.type2Margin; }),
        memberField("five-bar.planning.max_speed", "Max speed", "m/s", 1, "Per coordinate (0: unbounded)", [](Project& p) -> double& { return fiveBarOf(p).settings.maxSpeed; }),
        memberField("five-bar.planning.max_acceleration", "Max acceleration", "m/s²", 1, "Per coordinate (0: unbounded)", [](Project& p) -> double& { return fiveBarOf(p).settings.maxAcceleration; }),
        compoundField("five-bar.planning.weights.U", "U (times I)", "1/(N² m² s)", "Weight on the joint torques, the same for both",
                      [](const Project& p) { return fiveBarOf(p).settings.weights.U(0, 0); },
                      [](Project& p, double v) { fiveBarOf(p).settings.weights.U = v * Eigen::MatrixXd::Identity(2, 2); }),
        compoundField("five-bar.planning.weights.Q", "Q (times I)", "s/m²", "Weight on the end effector's speed, the same in x and y",
                      [](const Project& p) { return fiveBarOf(p).settings.weights.Q(0, 0); },
                      [](Project& p, double v) { fiveBarOf(p).settings.weights.Q = v * Eigen::MatrixXd::Identity(2, 2); }),
        memberField("five-bar.planning.weights.iota", "ι (time)", "1/s", 1, "Cost per second of travel", [](Project& p) -> double& { return fiveBarOf(p).settings.weights.iota; }),
        memberField("five-bar.planning.weights.delta", "δ (singularity)", "", 1, "Weight of the singularity cost 1 / (type-2 sine)² (0: none)", [](Project& p) -> double& { return fiveBarOf(p).settings.weights.delta; }),
        memberField("five-bar.planning.initial_speed", "Initial profile speed", "mm/s", kShownMm, "Cruise speed of the trapezoidal initial profile", [](Project& p) -> double& { return fiveBarOf(p).settings.initialSpeed; }, "m/s"),
        memberField("five-bar.planning.initial_acceleration", "Initial profile acceleration", "mm/s²", kShownMm, "Of the trapezoidal initial profile", [](Project& p) -> double& { return fiveBarOf(p).settings.initialAcceleration; }, "m/s²"),
    };
    return f;
}

}  // namespace variplan::gui
