#include "planning/ArmPlanningCase.h"

#include "model/Kinematics.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace variplan {

namespace {
double distanceToSegment(const Point2& p, const Point2& a, const Point2& b)
{
    const Eigen::Vector2d ab = b - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    return (p - (a + t * ab)).norm();
}
}  // namespace

std::string toString(ArmTiming t)
{
    return t == ArmTiming::AlongPath ? "path" : "passages";
}

ArmTiming armTimingFromString(const std::string& name)
{
    if (name == "passages") return ArmTiming::ThroughPassages;
    if (name == "path") return ArmTiming::AlongPath;
    throw std::invalid_argument("expected passages or path, got '" + name + "'");
}

void ArmPlanningOptions::collectIssues(ValidationReport& r) const
{
    auto need = [&](bool ok, const char* key, const char* what) {
        if (!ok) r.add(key, std::string(key) + " " + what);
    };
    need(intervals >= 2 && intervals <= 100000, "intervals", "must be in 2 .. 100000");
    need(passages >= 0, "passages", "must be >= 0");
    if (passageIndices.empty()) need(passages < intervals, "passages", "must be fewer than intervals");
    else need(static_cast<int>(passageIndices.size()) < intervals, "passage_indices", "must be fewer than intervals");
    need(passageTolerance > 0, "passage_tolerance", "must be > 0 rad");
    need(torqueLimit > 0, "torque_limit", "must be > 0 N m");
    // (At most kLargestWeight, as the parallel machines' weights: beyond, the cost overflows.)
    const std::string weightRange = "must be in 0 .. " + issueNumber(kLargestWeight) + " (the cost's products overflow beyond)";
    need(u >= 0 && u <= kLargestWeight, "u", weightRange.c_str());
    need(q >= 0 && q <= kLargestWeight, "q", weightRange.c_str());
    need(iota >= 0 && iota <= kLargestWeight, "iota", weightRange.c_str());
    need(hMin > 0, "h_min", "must be > 0 s");
    need(hMax >= hMin, "h_max", "must be >= h_min");
    need(maxTime >= 0, "max_time", "must be >= 0 s (0: no bound)");
    need(initialSpeed > 0, "initial_speed", "must be > 0 rad/s");
    need(initialAcceleration > 0, "initial_acceleration", "must be > 0 rad/s^2");
    need(maxJointSpeed >= 0, "max_joint_speed", "must be >= 0 rad/s (0: no bound)");
    need(maxJointAcceleration >= 0, "max_joint_acceleration", "must be >= 0 rad/s^2 (0: no bound)");
    need(!reachabilityOnly || pathObjective == PathObjective::TimeOptimal, "reachability_only",
         "gives the time-optimal timing only: set path_objective to time-optimal");
}

void ArmPlanningOptions::validate() const
{
    ValidationReport r;
    collectIssues(r);
    r.throwIfAny();
}

ArmPlanningCase armPlanningAlongIkPath(const SerialArm& arm, const PathIkResult& ik, const ArmPlanningOptions& o)
{
    const std::size_t n = ik.size();
    if (n < 2) throw std::invalid_argument("the IK path needs at least two points");
    // Start, target and passages are IK configurations: one of a point out of reach or off the path
    // is not on the path (measured: a drawn path ending out of reach planned "optimal" to a point
    // 5 cm short of its end).
    if (const std::string why = ik.whyNotOnThePath("the plan would leave the path there"); !why.empty()) throw std::invalid_argument(why);
    ArmPlanningCase c;
    // The robot checks its own torque limits first (its message names "torque_limits").
    c.robot = std::make_shared<SerialArmPlanningRobot>(arm, Eigen::VectorXd::Constant(arm.dof(), o.torqueLimit));
    o.validate();
    const bool placed = !o.passageIndices.empty();
    if (!placed && static_cast<std::size_t>(o.passages) + 2 > n)
        throw std::invalid_argument("passages must be in 0 .. " + std::to_string(n - 2));
    for (std::size_t j = 0; j < o.passageIndices.size(); ++j) {
        const std::size_t i = o.passageIndices[j];
        if (i == 0 || i + 1 >= n || (j > 0 && i <= o.passageIndices[j - 1]))
            throw std::invalid_argument("passage_indices[" + std::to_string(j) + "] must lie strictly inside the path (1 .. " +
                                        std::to_string(n - 2) + ") and increase");
    }

    TimeEnergySettings& s = c.settings;
    s.intervals = o.intervals;
    s.start = ik.joints.col(0);
    s.target = ik.joints.col(static_cast<Eigen::Index>(n - 1));
    s.hMin = o.hMin;
    s.hMax = o.hMax;
    s.maxTime = o.maxTime;
    s.type1Margin = s.type2Margin = 0.0;  // PKM terms
    s.weights = TimeEnergyWeights::scaledIdentity(arm.dof(), o.u, o.q, o.iota);
    s.initialSpeed = o.initialSpeed;
    s.initialAcceleration = o.initialAcceleration;
    s.maxSpeed = o.maxJointSpeed;
    s.maxAcceleration = o.maxJointAcceleration;
    std::vector<std::size_t> indices = o.passageIndices;
    if (!placed)
        for (int j = 1; j <= o.passages; ++j)
            indices.push_back(static_cast<std::size_t>(std::llround(static_cast<double>(j) * static_cast<double>(n - 1) /
                                                                    static_cast<double>(o.passages + 1))));
    for (const std::size_t index : indices) {
        c.passagePathIndices.push_back(index);
        s.passages.push_back({ik.joints.col(static_cast<Eigen::Index>(index)), o.passageTolerance, -1});
    }
    s.validate(*c.robot);
    return c;
}

double pathDeviation(const SerialArm& arm, const Path& path, const std::vector<PlannedSample>& samples)
{
    double worst = 0.0;
    const std::size_t m = path.size();
    for (const PlannedSample& s : samples) {
        const Point2 x = forwardKinematics(arm, s.p);
        double best = m == 1 ? (x - path.points[0]).norm() : std::numeric_limits<double>::infinity();
        for (std::size_t i = 1; i < m; ++i) best = std::min(best, distanceToSegment(x, path.points[i - 1], path.points[i]));
        if (path.closed && m > 2) best = std::min(best, distanceToSegment(x, path.points[m - 1], path.points[0]));
        worst = std::max(worst, best);
    }
    return worst;
}

}  // namespace variplan
