#include "robots/PlanarPkmFields.h"

namespace variplan::gui {

const std::vector<ProjectField>& pkmRobotFields()
{
    static const std::vector<ProjectField> f{
        memberField("planar-pkm.robot.R", "Rail half-distance R", "mm", kShownMm, "Rails at x = ±R", [](Project& p) -> double& { return pkmCase(p).pkm.baseHalfWidth; }, "m"),
        memberField("planar-pkm.robot.r", "Platform half-width r", "mm", kShownMm, "Platform joints at x ± r", [](Project& p) -> double& { return pkmCase(p).pkm.platformHalfWidth; }, "m"),
        memberField("planar-pkm.robot.L", "Leg length L", "mm", kShownMm, "Parallelogram leg length", [](Project& p) -> double& { return pkmCase(p).pkm.legLength; }, "m"),
        memberField("planar-pkm.robot.end_effector_mass", "End-effector mass", "kg", 1, "m_p", [](Project& p) -> double& { return pkmCase(p).pkm.endEffectorMass; }),
        memberField("planar-pkm.robot.leg_mass", "Leg mass", "kg", 1, "m_l, per leg", [](Project& p) -> double& { return pkmCase(p).pkm.legMass; }),
        memberField("planar-pkm.robot.slider_mass", "Slider mass", "kg", 1, "m_s, per slider", [](Project& p) -> double& { return pkmCase(p).pkm.sliderMass; }),
        memberField("planar-pkm.robot.gravity", "Gravity", "m/s²", 1, "Along -y", [](Project& p) -> double& { return pkmCase(p).pkm.gravity; }),
        memberField("planar-pkm.robot.force_min[0]", "Force min slider 1", "N", 1, "tau_1 >= min", [](Project& p) -> double& { return pkmCase(p).pkm.forceMin[0]; }),
        memberField("planar-pkm.robot.force_max[0]", "Force max slider 1", "N", 1, "tau_1 <= max", [](Project& p) -> double& { return pkmCase(p).pkm.forceMax[0]; }),
        memberField("planar-pkm.robot.force_min[1]", "Force min slider 2", "N", 1, "tau_2 >= min", [](Project& p) -> double& { return pkmCase(p).pkm.forceMin[1]; }),
        memberField("planar-pkm.robot.force_max[1]", "Force max slider 2", "N", 1, "tau_2 <= max", [](Project& p) -> double& { return pkmCase(p).pkm.forceMax[1]; }),
        memberField("planar-pkm.robot.workspace.x_min", "Workspace x min", "mm", kShownMm, "The box the end effector stays in", [](Project& p) -> double& { return pkmCase(p).pkm.workspace.xMin; }, "m"),
        memberField("planar-pkm.robot.workspace.x_max", "Workspace x max", "mm", kShownMm, "The box the end effector stays in", [](Project& p) -> double& { return pkmCase(p).pkm.workspace.xMax; }, "m"),
        memberField("planar-pkm.robot.workspace.y_min", "Workspace y min", "mm", kShownMm, "The box the end effector stays in", [](Project& p) -> double& { return pkmCase(p).pkm.workspace.yMin; }, "m"),
        memberField("planar-pkm.robot.workspace.y_max", "Workspace y max", "mm", kShownMm, "The box the end effector stays in", [](Project& p) -> double& { return pkmCase(p).pkm.workspace.yMax; }, "m"),
    };
    return f;
}

const std::vector<ProjectField>& pkmActuatorFields()
{
    static const std::vector<ProjectField> f{
        memberField("planar-pkm.robot.actuator.pitch", "Ballscrew pitch", "mm", kShownMm, "Slider travel per screw revolution", [](Project& p) -> double& { return pkmCase(p).pkm.actuator.pitch; }, "m"),
        memberField("planar-pkm.robot.actuator.gear_ratio", "Gear ratio", "", 1, "Motor revolutions per screw revolution", [](Project& p) -> double& { return pkmCase(p).pkm.actuator.gearRatio; }),
        memberField("planar-pkm.robot.actuator.screw_inertia", "Screw inertia", "kg m²", 1, "J_s", [](Project& p) -> double& { return pkmCase(p).pkm.actuator.screwInertia; }),
        memberField("planar-pkm.robot.actuator.motor_inertia", "Motor inertia", "kg m²", 1, "J_m", [](Project& p) -> double& { return pkmCase(p).pkm.actuator.motorInertia; }),
        memberField("planar-pkm.robot.actuator.screw_damping", "Screw damping", "N m s/rad", 1, "b_s", [](Project& p) -> double& { return pkmCase(p).pkm.actuator.screwDamping; }),
        memberField("planar-pkm.robot.actuator.motor_damping", "Motor damping", "N m s/rad", 1, "b_m", [](Project& p) -> double& { return pkmCase(p).pkm.actuator.motorDamping; }),
    };
    return f;
}

const std::vector<ProjectField>& pkmFrictionFields()
{
    static const std::vector<ProjectField> f{
        memberField("planar-pkm.robot.friction.viscous", "Viscous friction", "N s/m", 1, "F_v, per slider", [](Project& p) -> double& { return pkmCase(p).pkm.friction.viscous; }),
        memberField("planar-pkm.robot.friction.coulomb", "Coulomb friction", "N", 1, "F_c, per slider", [](Project& p) -> double& { return pkmCase(p).pkm.friction.coulomb; }),
        memberField("planar-pkm.robot.friction.smoothing", "Sign smoothing", "mm/s", kShownMm, "sgn(v) ~ tanh(v / smoothing)", [](Project& p) -> double& { return pkmCase(p).pkm.friction.smoothing; }, "m/s"),
    };
    return f;
}

const std::vector<ProjectField>& pkmPlanningFields()
{
    static const std::vector<ProjectField> f{
        memberField("planar-pkm.planning.start[0]", "Start x", "mm", kShownMm, "At rest", [](Project& p) -> double& { return pkmCase(p).settings.start[0]; }, "m"),
        memberField("planar-pkm.planning.start[1]", "Start y", "mm", kShownMm, "At rest", [](Project& p) -> double& { return pkmCase(p).settings.start[1]; }, "m"),
        memberField("planar-pkm.planning.target[0]", "Target x", "mm", kShownMm, "At rest", [](Project& p) -> double& { return pkmCase(p).settings.target[0]; }, "m"),
        memberField("planar-pkm.planning.target[1]", "Target y", "mm", kShownMm, "At rest", [](Project& p) -> double& { return pkmCase(p).settings.target[1]; }, "m"),
        memberField("planar-pkm.planning.intervals", "Intervals N", "", 1, "Sampling intervals", [](Project& p) -> int& { return pkmCase(p).settings.intervals; }, "", true),
        memberField("planar-pkm.planning.h_min", "h min", "ms", 1e3, "Shortest sampling period", [](Project& p) -> double& { return pkmCase(p).settings.hMin; }, "s"),
        memberField("planar-pkm.planning.h_max", "h max", "ms", 1e3, "Longest sampling period", [](Project& p) -> double& { return pkmCase(p).settings.hMax; }, "s"),
        memberField("planar-pkm.planning.max_time", "T max", "s", 1, "Upper bound on the travel time (0: none)", [](Project& p) -> double& { return pkmCase(p).settings.maxTime; }),
        memberField("planar-pkm.planning.type1_margin", "Type-1 margin", "", 1, "Minimum leg elevation sine (0: off)", [](Project& p) -> double& { return pkmCase(p).settings.type1Margin; }),
        memberField("planar-pkm.planning.type2_margin", "Type-2 margin", "", 1, "Minimum sine between the legs (0: off)", [](Project& p) -> double& { return pkmCase(p).settings.type2Margin; }),
        memberField("planar-pkm.planning.max_speed", "Max speed", "m/s", 1, "Per coordinate (0: unbounded)", [](Project& p) -> double& { return pkmCase(p).settings.maxSpeed; }),
        memberField("planar-pkm.planning.max_acceleration", "Max acceleration", "m/s²", 1, "Per coordinate (0: unbounded)", [](Project& p) -> double& { return pkmCase(p).settings.maxAcceleration; }),
        memberField("planar-pkm.planning.weights.U[0]", "U₁₁", "1/(N² s)", 1, "Weight on slider force 1", [](Project& p) -> double& { return pkmCase(p).settings.weights.U(0, 0); }),
        memberField("planar-pkm.planning.weights.U[1]", "U₂₂", "1/(N² s)", 1, "Weight on slider force 2", [](Project& p) -> double& { return pkmCase(p).settings.weights.U(1, 1); }),
        memberField("planar-pkm.planning.weights.Q[0]", "Q₁₁", "s/m²", 1, "Weight on the EE speed in x", [](Project& p) -> double& { return pkmCase(p).settings.weights.Q(0, 0); }),
        memberField("planar-pkm.planning.weights.Q[1]", "Q₂₂", "s/m²", 1, "Weight on the EE speed in y", [](Project& p) -> double& { return pkmCase(p).settings.weights.Q(1, 1); }),
        memberField("planar-pkm.planning.weights.iota", "ι (time)", "1/s", 1, "Cost per second of travel", [](Project& p) -> double& { return pkmCase(p).settings.weights.iota; }),
        memberField("planar-pkm.planning.weights.delta", "δ (singularity)", "", 1, "Weight of the singularity cost (0: none)", [](Project& p) -> double& { return pkmCase(p).settings.weights.delta; }),
        memberField("planar-pkm.planning.initial_speed", "Initial profile speed", "mm/s", kShownMm, "Cruise speed of the trapezoidal initial profile (Fig. 7)", [](Project& p) -> double& { return pkmCase(p).settings.initialSpeed; }, "m/s"),
        memberField("planar-pkm.planning.initial_acceleration", "Initial profile acceleration", "mm/s²", kShownMm, "Of the trapezoidal initial profile", [](Project& p) -> double& { return pkmCase(p).settings.initialAcceleration; }, "m/s²"),
    };
    return f;
}

}  // namespace variplan::gui
