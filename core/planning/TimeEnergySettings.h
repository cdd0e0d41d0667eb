#pragma once
// What a time-energy plan is asked for, before any problem is built: the intervals, start, target
// and passages, the h and time bounds, the singularity margins and the cost weights (Khoukhi et al.
// 2005, eq. 84), with the checks that name each field a value is refused at. TimeEnergyProblem poses
// the NLP from them; the editors, the project files and the CLI read and check them alone.

#include "common/ValidationReport.h"
#include "model/PlanarPkm.h"
#include "planning/PlanningRobot.h"

#include <Eigen/Core>
#include <string>
#include <vector>

namespace variplan {

/// The largest cost weight accepted (U's and Q's entries, iota, delta).
inline constexpr double kLargestWeight = 1e200;

struct TimeEnergyWeights {
    Eigen::MatrixXd U = 1e-4 * Eigen::Matrix2d::Identity();  ///< 1/(N^2 s) on actuator forces (dof x dof)
    Eigen::MatrixXd Q = Eigen::Matrix2d::Identity();         ///< weight on the coordinate rates^2 (dof x dof)
    double iota = 1.0;                                       ///< time weight (cost per second)
    double delta = 0.0;                                      ///< singularity-avoidance weight
    /// How delta enters the cost. Integrated (the paper's eq. 83-84, the default): delta varpi inside
    /// the time integral, delta sum_k h_k varpi(q_k) over the intervals, so it costs per second spent
    /// near a singularity. PerSample (VariPlan's first form): delta sum_k varpi(q_k) over the N + 1
    /// samples, a cost per sample that does not scale with time and grows with N.
    enum class SingularityForm { Integrated, PerSample };
    SingularityForm deltaForm = SingularityForm::Integrated;
    /// Negative weights rejected by name; U and Q must be dof x dof.
    /// Every problem at once, keyed "weights.U", "weights.iota", ...
    void collectIssues(int dof, ValidationReport& report) const;
    void validate(int dof) const;  ///< throws std::invalid_argument with the first issue
    /// u I and q I of the robot's size.
    static TimeEnergyWeights scaledIdentity(int dof, double u, double q, double iota = 1.0);
};

struct PassagePoint {
    PassagePoint() = default;
    PassagePoint(Eigen::VectorXd position_, double tolerance_ = 1e-3, int sample_ = -1)
        : position(std::move(position_)), tolerance(tolerance_), sample(sample_)
    {
    }
    Eigen::VectorXd position;  ///< in the robot's coordinates (m for the PKM, rad for the arm)
    double tolerance = 1e-3;   ///< |q_k - position| <= tolerance
    int sample = -1;           ///< stage index it must be met at; -1 = chosen from the initial path
    /// Per-coordinate tolerances (a pose passage: metres for position, radians for orientation):
    /// sum_c ((q_k - position)_c / tolerances_c)^2 <= 1. Empty: `tolerance` for every coordinate.
    Eigen::VectorXd tolerances;
    /// The tolerance of each of the `dof` coordinates.
    Eigen::VectorXd tolerancesFor(int dof) const
    {
        return tolerances.size() > 0 ? tolerances : Eigen::VectorXd::Constant(dof, tolerance);
    }
};

struct TimeEnergySettings {
    int intervals = 30;                                   ///< N
    Eigen::VectorXd start = Eigen::Vector2d(-0.7, -1.0);  ///< at rest
    Eigen::VectorXd target = Eigen::Vector2d(0.7, -1.6);  ///< at rest
    double hMin = 0.005, hMax = 0.7;    ///< s (Table 1)
    double maxTime = 10.0;              ///< s, upper bound on sum h_k (0: none; negative: an error)
    double maxSpeed = 0.0;              ///< per coordinate (m/s or rad/s), 0 = unbounded
    double maxAcceleration = 0.0;       ///< per coordinate, 0 = unbounded
    double type1Margin = 0.05;          ///< PKM: minimum leg elevation sine (0 = constraint off)
    double type2Margin = 0.05;          ///< PKM: minimum sine of the angle between legs (0 = off)
    /// PKM: what the type-2 row measures (the paper's leg-vertical condition: ||x| + r - R| / L >= margin).
    Type2Condition type2Condition = Type2Condition::LegsParallel;
    std::vector<PassagePoint> passages;
    TimeEnergyWeights weights;
    /// Trapezoidal initial profile (Fig. 7): cruise speed and acceleration along the polyline.
    double initialSpeed = 0.2, initialAcceleration = 2.0;
    /// Every problem at once, keyed by field ("h_min", "passages[1].tolerance", "weights.U").
    void collectIssues(const PlanningRobot& robot, ValidationReport& report) const;
    /// The problems no robot is needed to see (counts, steps, signs, weights of a robot of `dof`
    /// coordinates): what a case whose robot is broken still reports beside the robot's own, so that
    /// every problem is listed at once and not one section per attempt.
    void collectRobotFreeIssues(int dof, ValidationReport& report) const;
    /// Throws std::invalid_argument with the first issue, naming the field.
    void validate(const PlanningRobot& robot) const;
};

/// "integrated" / "per-sample".
std::string toString(TimeEnergyWeights::SingularityForm form);
/// Throws std::invalid_argument naming the choices.
TimeEnergyWeights::SingularityForm singularityFormFromString(const std::string& name);

}  // namespace variplan
