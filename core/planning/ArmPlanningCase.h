#pragma once
// Khoukhi et al.'s (2005) time-energy planner posed for the parallel variational-IK paper's serial arm in joint space, along the arm's
// IK path: the IK solution's first and last configurations are the start and target (at rest),
// and `passages` configurations evenly spaced along the path are passage points (tolerance in
// rad) that the planner meets at samples of its choice. Between them the joint motion is free,
// so the end effector may leave the Cartesian path: pathDeviation() measures by how much.

#include "model/SerialArm.h"
#include "parallel/PathIkResult.h"
#include "path/Path.h"
#include "planning/ArmPathTiming.h"
#include "planning/SerialArmPlanningRobot.h"
#include "planning/TimeEnergyProblem.h"
#include "common/ValidationReport.h"

#include <memory>
#include <vector>

namespace variplan {

/// How the arm is planned: a joint-space motion through passage configurations of its IK path
/// (the end effector may leave the path between them), or the timing of the IK path itself
/// (ArmPathTiming.h: the end effector stays on the path).
enum class ArmTiming { ThroughPassages, AlongPath };
std::string toString(ArmTiming t);                   ///< "passages", "path"
ArmTiming armTimingFromString(const std::string& name);  ///< throws std::invalid_argument naming the choices

struct ArmPlanningOptions {
    ArmTiming timing = ArmTiming::ThroughPassages;
    PathObjective pathObjective = PathObjective::TimeEnergy;  ///< along the path: time-energy or time-optimal
    /// Along the path, time-optimal: TOPP-RA's profile alone (two passes, no iteration), the fast
    /// mode; 0.007 % slower than the optimum on seed000-circle, 2.3 % on seed000-square (its greedy
    /// pass: ArmPathTiming.h).
    bool reachabilityOnly = false;
    double maxJointSpeed = 0.0;         ///< rad/s for every joint, 0 = none (both timings)
    double maxJointAcceleration = 0.0;  ///< rad/s^2 for every joint, 0 = none (both timings)
    int intervals = 30;               ///< N
    int passages = 4;                 ///< intermediate IK configurations enforced (0 .. path points - 2)
    /// Path indices of the passage configurations, placed by the user (strictly inside the path,
    /// increasing); when not empty they replace the `passages` evenly spaced ones.
    std::vector<std::size_t> passageIndices;
    double passageTolerance = 1e-3;   ///< rad, |q_k - q_ik| <= tolerance
    double torqueLimit = 100.0;       ///< N m, |tau_i| <= limit for every joint
    double u = 1e-4;                  ///< U = u I on the joint torques, 1/(N^2 m^2 s)
    double q = 1.0;                   ///< Q = q I on the joint rates
    double iota = 1.0;                ///< time weight
    double hMin = 0.005, hMax = 0.7;  ///< s
    double maxTime = 10.0;            ///< s
    double initialSpeed = 0.5;        ///< rad/s, trapezoidal initial profile in joint space
    double initialAcceleration = 2.0; ///< rad/s^2

    /// Every problem of the options themselves at once, keyed by field ("torque_limit"); the
    /// checks against a path (passages inside it) are armPlanningAlongIkPath's.
    void collectIssues(ValidationReport& report) const;
    void validate() const;  ///< throws std::invalid_argument with the first issue
};

struct ArmPlanningCase {
    std::shared_ptr<const SerialArmPlanningRobot> robot;
    TimeEnergySettings settings;
    std::vector<std::size_t> passagePathIndices;  ///< path point of each passage configuration
};

/// Throws std::invalid_argument (naming the option) when the IK trajectory has unsolved points,
/// fewer than two points, or the options are out of range.
ArmPlanningCase armPlanningAlongIkPath(const SerialArm& arm, const PathIkResult& ik, const ArmPlanningOptions& options);

/// Largest distance (m) from the end effector at the planned samples to the Cartesian path
/// (its polyline, closing segment included when closed).
double pathDeviation(const SerialArm& arm, const Path& path, const std::vector<PlannedSample>& samples);

}  // namespace variplan
