// Path-exact timing of the arm along its IK path: the joint spline, the grid's coefficients
// against the arm's inverse dynamics, reachability (TOPP-RA) against Ipopt on the convex problem,
// the convex problem's derivatives, its global optimum from any start, grid refinement, and
// limits that cannot be met.
#include "dynamics/SerialArmDynamics.h"
#include "ik/NewtonSolver.h"
#include "model/Kinematics.h"
#include "parallel/PathIkSolver.h"
#include "path/JointPathSpline.h"
#include "path/PathShapes.h"
#include "planning/ArmPathTiming.h"
#include "planning/PathTimingProblem.h"
#include "planning/SmoothJointPath.h"
#include "run/ProjectRuns.h"

#include "PlanningTestSupport.h"
#include "robots/SerialArmCase.h"

#include <QtTest>
#include <cmath>

using namespace variplan;

namespace {
struct SolvedPath {
    Path path;
    PathIkResult ik;
};

/// seed000-circle as shipped (1000 points): its IK (the seed's method with its criterion) is a smooth
/// joint path; Newton's minimum-norm steps along the same circle are not (a near-kink where the
/// spline's q'' rings).
SolvedPath shippedCircle(SerialArm& arm)
{
    const Project project = loadProject("seed000-circle");
    IkRun ik = runIk(project);
    arm = project.robotCase<SerialArmCase>().scenario.arm;
    return {ik.path, ik.result};
}

SolvedPath circle(const SerialArm& arm, std::size_t points)
{
    SolvedPath s{seedCircle(points), {}};
    PathIkSolver solver;
    PathIkOptions o;
    o.warmStart = WarmStart::PreviousPoint;
    s.ik = solver.solve(arm, s.path, NewtonSolver(), o);
    return s;
}

PathTimingSettings settingsFor(const SerialArm& arm, PathObjective objective, double torqueLimit = 60.0)
{
    PathTimingSettings s;
    s.objective = objective;
    s.limits.torqueLower = Eigen::VectorXd::Constant(arm.dof(), -torqueLimit);
    s.limits.torqueUpper = Eigen::VectorXd::Constant(arm.dof(), torqueLimit);
    s.U = 1e-3 * Eigen::MatrixXd::Identity(arm.dof(), arm.dof());
    s.iota = 1.0;
    return s;
}

/// The smallest fraction of its range by which a row of interval j is inside its bounds (0: on a bound).
std::vector<double> intervalSlack(const PathTimingGrid& grid, const Eigen::VectorXd& b)
{
    std::vector<double> slack(static_cast<std::size_t>(grid.knots() - 1), std::numeric_limits<double>::infinity());
    forEachIntervalRow(grid, b, [&](int j, const PathRow& row, double a, double bk) {
        const double v = row.aCoefficient * a + row.bCoefficient * bk;
        const double range = std::isfinite(row.lower) ? row.upper - row.lower : std::abs(row.upper);
        slack[static_cast<std::size_t>(j)] = std::min(slack[static_cast<std::size_t>(j)], std::min(row.upper - v, v - row.lower) / range);
    });
    return slack;
}
}  // namespace

class TestPathTiming : public QObject {
    Q_OBJECT
private slots:
    void splineIsExactOnParabolasAndConvergesOnSmoothPaths()
    {
        // Uneven knots; a cubic in every joint is reproduced exactly (the clamped end slopes are the cubic's own).
        Eigen::VectorXd s(7);
        s << 0.0, 0.1, 0.25, 0.3, 0.5, 0.8, 1.0;
        Eigen::MatrixXd q(2, 7);
        for (int i = 0; i < 7; ++i) q.col(i) << 1.0 + 2.0 * s[i] - 3.0 * s[i] * s[i] + s[i] * s[i] * s[i], -0.5 * s[i] * s[i];
        const JointPathSpline p = JointPathSpline::through(s, q);
        for (int i = 0; i < 7; ++i) {
            QVERIFY(std::abs(p.firstDerivative(0, i) - (2.0 - 6.0 * s[i] + 3.0 * s[i] * s[i])) < 1e-12);
            QVERIFY(std::abs(p.secondDerivative(0, i) - (-6.0 + 6.0 * s[i])) < 1e-10);
            QVERIFY(std::abs(p.secondDerivative(1, i) + 1.0) < 1e-10);
        }
        Eigen::VectorXd v, d1, d2;
        p.evaluate(0.4, v, &d1, &d2);
        QVERIFY(std::abs(v[0] - (1.0 + 0.8 - 0.48 + 0.064)) < 1e-12);
        QVERIFY(std::abs(d1[0] - (2.0 - 2.4 + 0.48)) < 1e-12 && std::abs(d2[0] - (-6.0 + 2.4)) < 1e-10);
        // sin on finer and finer grids: q'' error falls at least 3x per halving (second order), ends included.
        double previous = 0.0;
        for (int n : {20, 40, 80}) {
            Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(n, 0.0, 3.0);
            Eigen::MatrixXd y = x.array().sin().matrix().transpose();
            const JointPathSpline f = JointPathSpline::through(x, y);
            double e1 = 0.0, e2 = 0.0;
            for (int i = 0; i < n; ++i) {
                e1 = std::max(e1, std::abs(f.firstDerivative(0, i) - std::cos(x[i])));
                e2 = std::max(e2, std::abs(f.secondDerivative(0, i) + std::sin(x[i])));
            }
            QVERIFY2(e1 < 1e-2 && e2 < 0.2, qPrintable(QString("n %1: q' error %2, q'' error %3").arg(n).arg(e1).arg(e2)));
            if (previous > 0) QVERIFY2(e2 < previous / 3.0, qPrintable(QString("n %1: %2 after %3").arg(n).arg(e2).arg(previous)));
            previous = e2;
        }
        Eigen::VectorXd same(3);
        same << 0.0, 1.0, 1.0;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, JointPathSpline::through(same, Eigen::MatrixXd::Zero(1, 3)));
    }

    void planTorquesAreTheArmsDynamicsAtItsMotion()
    {
        const SerialArm arm = payloadArm();
        const SolvedPath c = circle(arm, 300);
        const PathTiming t = timeArmAlongPath(arm, c.path, c.ik, settingsFor(arm, PathObjective::TimeEnergy));
        QVERIFY2(t.result.status == PlanStatus::Optimal, (toString(t.result.status) + ": " + t.result.message).c_str());
        QCOMPARE(t.samples.size(), c.path.size());
        double worstTau = 0.0, worstPoint = 0.0;
        for (std::size_t i = 0; i < t.samples.size(); ++i) {
            const PlannedSample& s = t.samples[i];
            // Independent: the recursive Newton-Euler torques at the plan's own (q, q-dot, q-ddot).
            worstTau = std::max(worstTau, (inverseDynamics(arm, s.p, s.w, s.v) - s.tau).cwiseAbs().maxCoeff());
            worstPoint = std::max(worstPoint, (forwardKinematics(arm, s.p) - c.path.points[i]).norm());
            if (i > 0) QVERIFY(s.t > t.samples[i - 1].t);
        }
        QVERIFY2(worstTau < 1e-9, qPrintable(QString::number(worstTau)));
        QVERIFY2(worstPoint < 1e-9, qPrintable(QString("end effector %1 m off the path").arg(worstPoint)));
        // At rest at both ends, and within the torque limits everywhere.
        QCOMPARE(t.samples.front().w.norm(), 0.0);
        QCOMPARE(t.samples.back().w.norm(), 0.0);
        QVERIFY(t.result.inequalityViolation < 1e-6);
        // Joint rates follow from finite differences of the joint path over time.
        for (std::size_t i = 100; i < 110; ++i) {
            const Eigen::VectorXd fd = (t.samples[i + 1].p - t.samples[i - 1].p) / (t.samples[i + 1].t - t.samples[i - 1].t);
            QVERIFY2((fd - t.samples[i].w).norm() < 2e-2 * (1 + fd.norm()), qPrintable(QString::number((fd - t.samples[i].w).norm())));
        }
    }

    void timeOptimalProfileTouchesALimitAtEveryPointAndEqualsIpopts()
    {
        SerialArm arm;
        const SolvedPath ik = shippedCircle(arm);
        PathTimingSettings s = settingsFor(arm, PathObjective::TimeOptimal);
        s.solver = PathSolver::Reachability;
        const PathTiming reach = timeArmAlongPath(arm, ik.path, ik.ik, s);
        QVERIFY2(reach.result.status == PlanStatus::Optimal, reach.result.message.c_str());
        const PathTimingGrid& grid = *reach.grid;
        // Bang-bang: at every knot but the last (whose b is fixed at rest) a limit is active, or, at
        // the switching knots of the discrete profile, the next knot is on the edge of its
        // controllable set (the limits further on bind instead).
        int active = 0, switching = 0;
        const Eigen::VectorXd& b = reach.result.z;
        const std::vector<double> slack = intervalSlack(grid, b);
        for (int i = 0; i + 1 < grid.knots(); ++i) {
            if (slack[static_cast<std::size_t>(i)] < 1e-7) { ++active; continue; }
            QVERIFY2(b[i + 1] >= reach.timeOptimal.controllableUpper[i + 1] * (1 - 1e-12),
                     qPrintable(QString("knot %1: no active limit, and the next knot is inside its controllable set").arg(i)));
            ++switching;
        }
        QVERIFY2(switching <= active / 20, qPrintable(QString("%1 knots active, %2 switching").arg(active).arg(switching)));
        // The exact optimum of the same problem, by the barrier method and by Ipopt: the same T, and
        // TOPP-RA's greedy profile (feasible, so never faster) within 0.1 % of it.
        s.solver = PathSolver::Barrier;
        const PathTiming barrier = timeArmAlongPath(arm, ik.path, ik.ik, s);
        s.solver = PathSolver::Ipopt;
        s.ipopt.tolerance = 1e-10;
        const PathTiming ipopt = timeArmAlongPath(arm, ik.path, ik.ik, s);
        QVERIFY2(barrier.result.status == PlanStatus::Optimal, barrier.result.message.c_str());
        QVERIFY2(ipopt.result.status == PlanStatus::Optimal, ipopt.result.message.c_str());
        QVERIFY2(std::abs(ipopt.travelTime - barrier.travelTime) < 1e-6 * barrier.travelTime,
                 qPrintable(QString("Ipopt T %1 s, barrier %2 s").arg(ipopt.travelTime, 0, 'g', 12).arg(barrier.travelTime, 0, 'g', 12)));
        QVERIFY(reach.travelTime >= barrier.travelTime * (1 - 1e-9));
        QVERIFY2(reach.travelTime <= barrier.travelTime * 1.001,
                 qPrintable(QString("TOPP-RA T %1 s, optimum %2 s").arg(reach.travelTime, 0, 'g', 12).arg(barrier.travelTime, 0, 'g', 12)));
        QVERIFY(barrier.result.inequalityViolation < 1e-9);
        // The time-energy optimum is slower than the time-optimal one and spends less on torques.
        const PathTiming energy = timeArmAlongPath(arm, ik.path, ik.ik, settingsFor(arm, PathObjective::TimeEnergy));
        QVERIFY(energy.travelTime > barrier.travelTime);
        QVERIFY(energy.samples.back().cost < barrier.samples.back().cost);
    }

    void convexOptimumDoesNotDependOnTheStart()
    {
        SerialArm arm;
        const SolvedPath c = shippedCircle(arm);
        PathTimingSettings s = settingsFor(arm, PathObjective::TimeEnergy);
        std::vector<PathTiming> runs;
        for (double f : {0.05, 0.5, 0.95}) {
            s.startFraction = f;
            s.solver = PathSolver::Barrier;
            runs.push_back(timeArmAlongPath(arm, c.path, c.ik, s));
            QVERIFY2(runs.back().result.status == PlanStatus::Optimal, runs.back().result.message.c_str());
            s.solver = PathSolver::Ipopt;
            s.ipopt.tolerance = 1e-10;
            runs.push_back(timeArmAlongPath(arm, c.path, c.ik, s));
            QVERIFY2(runs.back().result.status == PlanStatus::Optimal, (toString(runs.back().result.status) + ": " + runs.back().result.message).c_str());
        }
        for (const PathTiming& r : runs) {
            QVERIFY2(std::abs(r.result.objective - runs[0].result.objective) < 1e-8 * runs[0].result.objective,
                     qPrintable(QString("%1 vs %2").arg(r.result.objective, 0, 'g', 15).arg(runs[0].result.objective, 0, 'g', 15)));
            QVERIFY((r.result.z - runs[0].result.z).cwiseAbs().maxCoeff() < 1e-5 * runs[0].result.z.maxCoeff());
        }
    }

    void problemDerivativesMatchFiniteDifferences()
    {
        const SerialArm arm = payloadArm();
        const SolvedPath c = circle(arm, 40);
        PathTimingSettings s = settingsFor(arm, PathObjective::TimeEnergy);
        s.limits.maxJointSpeed = 3.0;
        s.limits.maxJointAcceleration = 20.0;
        const auto grid = std::make_shared<PathTimingGrid>(pathTimingGrid(arm, c.path, c.ik, s.limits));
        const ReachabilityResult r = timeOptimalByReachability(*grid);
        QVERIFY(r.feasible);
        const PathTimingProblem p(grid, s.U, s.iota, r.b * 0.5);
        const QString failure = derivativeCheckFailure(p, p.initialPoint());
        QVERIFY2(failure.isEmpty(), qPrintable(failure));
    }

    void refiningTheGridConverges()
    {
        // The same joint path (the IK's at 1000 points, through its spline) on 1000 and 1999 knots:
        // the timing's discretisation converges. (A new IK at 2000 points would be another joint
        // path: the redundant arm's self-motion depends on the step between points.)
        SerialArm arm;
        const SolvedPath c = shippedCircle(arm);
        const PathTimingSettings s = settingsFor(arm, PathObjective::TimeOptimal);
        const PathTimingGrid coarse = pathTimingGrid(arm, c.path, c.ik, s.limits);
        const int n = coarse.knots();
        Eigen::VectorXd fine(2 * n - 1);
        Eigen::MatrixXd q(arm.dof(), 2 * n - 1);
        for (int i = 0; i < 2 * n - 1; ++i) {
            fine[i] = i % 2 == 0 ? coarse.joints.s[i / 2] : 0.5 * (coarse.joints.s[i / 2] + coarse.joints.s[i / 2 + 1]);
            Eigen::VectorXd v;
            coarse.joints.evaluate(fine[i], v);
            q.col(i) = v;
        }
        const PathTimingGrid refined = pathTimingGrid(arm, fine, q, s.limits);
        for (const PathObjective objective : {PathObjective::TimeOptimal, PathObjective::TimeEnergy}) {
            double T[2];
            for (int level = 0; level < 2; ++level) {
                const auto grid = std::make_shared<PathTimingGrid>(level == 0 ? coarse : refined);
                const ReachabilityResult r = timeOptimalByReachability(*grid);
                QVERIFY(r.feasible);
                const bool fast = objective == PathObjective::TimeOptimal;
                PathTimingProblem p(grid, fast ? Eigen::MatrixXd::Zero(3, 3) : s.U, s.iota, r.b * 0.5);
                const PlanResult solved = solveByBarrier(p);
                QVERIFY(solved.status == PlanStatus::Optimal);
                T[level] = pathTravelTime(*grid, p.profile(solved.z));
            }
            // The bound: less than 0.1 % from 1000 to 2000 points.
            const double bound = 1e-3;
            qInfo("%s: T %.9f s on %d knots, %.9f s on %d", toString(objective).c_str(), T[0], n, T[1], 2 * n - 1);
            QVERIFY2(std::abs(T[1] - T[0]) < bound * T[0], qPrintable(QString("%1: T %2 s on %3 knots, %4 s on %5")
                                                                         .arg(toString(objective).c_str()).arg(T[0], 0, 'g', 10)
                                                                         .arg(n).arg(T[1], 0, 'g', 10).arg(2 * n - 1)));
        }
    }

    void theIksSelfMotionNoiseIsSmoothedAwayOnThePath()
    {
        // The shipped circle's IK (the seed's descent, 1e-6 m tolerance) carries ~1e-5 rad of noise in
        // its self-motion: third differences of 3e-5 rad where a smooth one has ~1e-8. Timed
        // as solved, the torques jitter; smoothed and put back on the path, they do not, and the end
        // effector sits on its path points to round-off.
        SerialArm arm;
        const SolvedPath c = shippedCircle(arm);
        auto roughness = [](const Eigen::MatrixXd& q) {
            double worst = 0.0;
            for (Eigen::Index i = 3; i < q.cols(); ++i)
                worst = std::max(worst, (q.col(i) - 3 * q.col(i - 1) + 3 * q.col(i - 2) - q.col(i - 3)).cwiseAbs().maxCoeff());
            return worst;
        };
        const SmoothedJointPath smooth = smoothJointPathOnPath(arm, c.path, c.ik.joints, kJointPathSmoothing);
        QVERIFY2(roughness(smooth.joints) < roughness(c.ik.joints) / 20,  // measured: 30x (2.7e-5 -> 9.0e-7 rad)
                 qPrintable(QString("third differences %1 -> %2 rad").arg(roughness(c.ik.joints)).arg(roughness(smooth.joints))));
        QVERIFY2(smooth.largestChange < 1e-4, qPrintable(QString::number(smooth.largestChange)));
        QVERIFY2(smooth.largestError < 1e-12, qPrintable(QString::number(smooth.largestError)));
        for (std::size_t i = 0; i < c.path.size(); i += 97)
            QVERIFY((forwardKinematics(arm, smooth.joints.col(static_cast<Eigen::Index>(i))) - c.path.points[i]).norm() < 1e-12);
        // Weight 0: the joints as given, only put back on the path (Newton's IK is on it to 1e-9 m already).
        const SolvedPath newton = circle(arm, 1000);
        const SmoothedJointPath same = smoothJointPathOnPath(arm, newton.path, newton.ik.joints, 0.0);
        QVERIFY2(same.largestChange < 1e-8 && same.largestError < 1e-12, qPrintable(QString::number(same.largestChange)));
        // Torques along the timed path: their second differences over the points, raw against smoothed.
        PathTimingSettings s = settingsFor(arm, PathObjective::TimeEnergy, 100.0);
        auto jitter = [](const PathTiming& t) {
            double worst = 0.0;
            for (std::size_t i = 2; i < t.samples.size(); ++i)
                worst = std::max(worst, (t.samples[i].tau - 2 * t.samples[i - 1].tau + t.samples[i - 2].tau).cwiseAbs().maxCoeff());
            return worst;
        };
        s.smoothing = 0.0;
        const PathTiming raw = timeArmAlongPath(arm, c.path, c.ik, s);
        s.smoothing = kJointPathSmoothing;
        const PathTiming smoothed = timeArmAlongPath(arm, c.path, c.ik, s);
        QVERIFY(raw.result.usable() && smoothed.result.usable());
        QVERIFY2(jitter(smoothed) < jitter(raw) / 10,
                 qPrintable(QString("torque second differences %1 -> %2 N m").arg(jitter(raw)).arg(jitter(smoothed))));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, smoothJointPathOnPath(arm, c.path, c.ik.joints, -1.0));
    }

    void aDrawnSquareIsTimedThroughItsCorners()
    {
        // At a corner the path turns on the spot: the joint path kinks, the arm must nearly stop,
        // and the time-optimal profile is 0 at some corners. The barrier method still starts strictly
        // inside (a slow constant speed mixed in) and agrees with Ipopt.
        const Project project = loadProject("seed000-square");
        const IkRun ik = runIk(project);
        const SerialArm& arm = project.robotCase<SerialArmCase>().scenario.arm;
        PathTimingSettings s = settingsFor(arm, PathObjective::TimeEnergy, 100.0);
        s.U = 1e-4 * Eigen::MatrixXd::Identity(arm.dof(), arm.dof());
        const PathTiming barrier = timeArmAlongPath(arm, ik.path, ik.result, s);
        QVERIFY2(barrier.result.status == PlanStatus::Optimal && barrier.solver == PathSolver::Barrier, barrier.result.method.c_str());
        s.solver = PathSolver::Ipopt;
        s.ipopt.tolerance = 1e-10;
        const PathTiming ipopt = timeArmAlongPath(arm, ik.path, ik.result, s);
        QVERIFY(ipopt.result.status == PlanStatus::Optimal);
        QVERIFY2(std::abs(barrier.result.objective - ipopt.result.objective) < 1e-8 * ipopt.result.objective,
                 qPrintable(QString("%1 vs %2").arg(barrier.result.objective, 0, 'g', 15).arg(ipopt.result.objective, 0, 'g', 15)));
        // Slow at the corners (where the path turns by more than 0.5 rad between two points): the
        // path speed there is a small fraction of its largest. Not 0: the joint path is the spline
        // through the points, so the kink is rounded within one point spacing (measured at 1000
        // points: 0.6 % to 11 % of the largest speed).
        const Eigen::VectorXd& b = barrier.result.z;
        const double fastest = std::sqrt(b.maxCoeff());
        int corners = 0;
        for (int i = 1; i + 1 < b.size(); ++i) {
            const Eigen::Vector2d in = ik.path.points[static_cast<std::size_t>(i)] - ik.path.points[static_cast<std::size_t>(i - 1)];
            const Eigen::Vector2d out = ik.path.points[static_cast<std::size_t>(i + 1)] - ik.path.points[static_cast<std::size_t>(i)];
            if (std::acos(std::clamp(in.dot(out) / (in.norm() * out.norm()), -1.0, 1.0)) < 0.5) continue;
            ++corners;
            QVERIFY2(std::sqrt(b[i]) < 0.15 * fastest, qPrintable(QString("corner at point %1: %2 of %3 m/s").arg(i).arg(std::sqrt(b[i])).arg(fastest)));
        }
        QVERIFY(corners >= 3);  // the square's three inner corners (one may turn over two points)
    }

    void anIkOfAnotherPathOrArmIsRefused()
    {
        // An IK kept from before an undo (another path) or an edit of the arm is not planned along:
        // the plan would follow the old path, or put the new arm's end effector elsewhere.
        Project project = loadProject("seed000-circle");
        project.robotCase<SerialArmCase>().planning.timing = ArmTiming::AlongPath;
        const IkRun ik = runIk(project);
        QVERIFY(ikMatchesProject(ik, project));
        QVERIFY(runPlan(project, PlannerKind::AugmentedLagrangian, &ik).succeeded());
        Project square = project;
        square.robotCase<SerialArmCase>().scenario.pathSpec.type = "square";
        std::string why;
        QVERIFY(!ikMatchesProject(ik, square, &why) && why.find("another path") != std::string::npos);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, runPlan(square, PlannerKind::AugmentedLagrangian, &ik));
        Project longer = project;
        longer.robotCase<SerialArmCase>().scenario.arm.links[0].length += 0.01;
        QVERIFY(!ikMatchesProject(ik, longer, &why) && why.find("another arm") != std::string::npos);
        project.robotCase<SerialArmCase>().planning.timing = ArmTiming::ThroughPassages;  // the joint-space plan checks it too
        longer.robotCase<SerialArmCase>().planning.timing = ArmTiming::ThroughPassages;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, runPlan(longer, PlannerKind::Ipopt, &ik));
        // A heavier payload keeps the kinematics: the same IK serves (the studies' mass sweep).
        Project heavier = project;
        heavier.robotCase<SerialArmCase>().scenario.arm.payloadMass = 2.0;
        QVERIFY(ikMatchesProject(ik, heavier));
    }

    void limitsThatCannotBeMetNameThePathPoint()
    {
        const SerialArm arm = payloadArm();
        const SolvedPath c = circle(arm, 200);
        // The arm's static load at the shoulder is ~40 N m along the circle: 15 N m cannot hold it.
        const PathTiming t = timeArmAlongPath(arm, c.path, c.ik, settingsFor(arm, PathObjective::TimeEnergy, 15.0));
        QVERIFY2(t.result.status == PlanStatus::Infeasible, (toString(t.result.status) + ": " + t.result.message).c_str());
        QVERIFY2(t.result.message.find("path point") != std::string::npos, t.result.message.c_str());
        QVERIFY(t.timeOptimal.failedKnot >= 0);
        // A path with an unsolved point is refused before any timing.
        SolvedPath broken = c;
        broken.ik.points[50].status = IkStatus::NotSolved;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                                 timeArmAlongPath(arm, broken.path, broken.ik, settingsFor(arm, PathObjective::TimeEnergy)));
    }
};

QTEST_GUILESS_MAIN(TestPathTiming)
#include "test_path_timing.moc"
