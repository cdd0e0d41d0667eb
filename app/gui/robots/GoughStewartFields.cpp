#include "robots/GoughStewartFields.h"

namespace variplan::gui {

const std::vector<ProjectField>& hexapodRobotFields()
{
    static const std::vector<ProjectField> f{
        memberField("gough-stewart.robot.platform_mass", "Platform mass", "kg", 1, "m_E (eq. 15)", [](Project& p) -> double& { return goughStewartOf(p).hexapod.platformMass; }),
        memberField("gough-stewart.robot.cylinder_mass", "Cylinder mass", "kg", 1, "m1 per leg, at l1 from the base joint (eq. 17)", [](Project& p) -> double& { return goughStewartOf(p).hexapod.cylinderMass; }),
        memberField("gough-stewart.robot.cylinder_offset", "Cylinder centre l1", "mm", kShownMm, "From the base joint along the leg", [](Project& p) -> double& { return goughStewartOf(p).hexapod.cylinderOffset; }, "m"),
        memberField("gough-stewart.robot.piston_mass", "Piston mass", "kg", 1, "m2 per leg, at l2 from the platform joint", [](Project& p) -> double& { return goughStewartOf(p).hexapod.pistonMass; }),
        memberField("gough-stewart.robot.piston_offset", "Piston centre l2", "mm", kShownMm, "From the platform joint along the leg", [](Project& p) -> double& { return goughStewartOf(p).hexapod.pistonOffset; }, "m"),
        memberField("gough-stewart.robot.leg_min", "Leg stroke min", "mm", kShownMm, "Shortest leg (eq. 60)", [](Project& p) -> double& { return goughStewartOf(p).hexapod.legMin; }, "m"),
        memberField("gough-stewart.robot.leg_max", "Leg stroke max", "mm", kShownMm, "Longest leg (eq. 60)", [](Project& p) -> double& { return goughStewartOf(p).hexapod.legMax; }, "m"),
        compoundField("gough-stewart.robot.force_max", "Leg force limit", "N", "|f_i| <= limit for every leg (min = -limit)",
                [](const Project& p) { return goughStewartOf(p).hexapod.forceMax[0]; },
                [](Project& p, double v) { goughStewartOf(p).hexapod.forceMax.setConstant(v); goughStewartOf(p).hexapod.forceMin.setConstant(-v); }),
        memberField("gough-stewart.robot.gravity", "Gravity", "m/s²", 1, "Along -z", [](Project& p) -> double& { return goughStewartOf(p).hexapod.gravity; }),
    };
    return f;
}

const std::vector<ProjectField>& hexapodPlanningFields()
{
    static const std::vector<ProjectField> f{
        memberField("gough-stewart.planning.intervals", "Intervals N", "", 1, "Sampling intervals", [](Project& p) -> int& { return goughStewartOf(p).settings.intervals; }, "", true),
        memberField("gough-stewart.planning.h_min", "h min", "ms", 1e3, "Shortest sampling period", [](Project& p) -> double& { return goughStewartOf(p).settings.hMin; }, "s"),
        memberField("gough-stewart.planning.h_max", "h max", "ms", 1e3, "Longest sampling period", [](Project& p) -> double& { return goughStewartOf(p).settings.hMax; }, "s"),
        memberField("gough-stewart.planning.max_time", "T max", "s", 1, "Upper bound on the travel time (0: none)", [](Project& p) -> double& { return goughStewartOf(p).settings.maxTime; }),
        memberField("gough-stewart.planning.singularity_margin", "Singularity margin", "", 1, "det J⁻¹ / det J⁻¹(home) >= this (0: off)", [](Project& p) -> double& { return goughStewartOf(p).singularityMargin; }),
        compoundField("gough-stewart.planning.weights.U", "U (times I)", "1/(N² s)", "Weight on the leg forces, the same for all six",
                [](const Project& p) { return goughStewartOf(p).settings.weights.U(0, 0); },
                [](Project& p, double v) { goughStewartOf(p).settings.weights.U = v * Eigen::MatrixXd::Identity(6, 6); }),
        compoundField("gough-stewart.planning.weights.Q", "Q (times I)", "s/m², s/rad²", "Weight on the pose rates, the same for all six (s/m² on the position's, s/rad² on the angles')",
                [](const Project& p) { return goughStewartOf(p).settings.weights.Q(0, 0); },
                [](Project& p, double v) { goughStewartOf(p).settings.weights.Q = v * Eigen::MatrixXd::Identity(6, 6); }),
        memberField("gough-stewart.planning.weights.iota", "ι (time)", "1/s", 1, "Cost per second of travel", [](Project& p) -> double& { return goughStewartOf(p).settings.weights.iota; }),
        memberField("gough-stewart.planning.weights.delta", "δ (singularity)", "", 1, "Weight of the singularity cost (0: none)", [](Project& p) -> double& { return goughStewartOf(p).settings.weights.delta; }),
    };
    return f;
}

}  // namespace variplan::gui
