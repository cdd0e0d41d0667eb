// variplan-bench: all figures of one run are measured on the same machine in the same process,
// and reported as ratios against a baseline or peer of that run.
//   1. ns per point of the seed and Newton solvers on the three seed paths, serial, warm start
//      from the previous point, with KDL's ChainIkSolverPos_LMA (position-only weights, same
//      tolerance, same warm starts) as peer.
//   2. parallel efficiency T1 / (p Tp), p = 1 .. 2 x cores, on 10^3 and 10^5 points.
//   3. time per point from 10^3 to 10^6 points, and memory per point.
//   4. planning on seed001-line: AL (DDP and L-BFGS inner loops) vs Ipopt vs NLopt AUGLAG on the same
//      problem, N = 10 .. 100 (--large: .. 1000), and the passage case at N = 30
//      (--large adds 300 and 1000; rows at N >= 300 also run with h_min = 0.5 ms, where N h_min stays
//      below the optimal T: large N that is not the fixed-time regime).
//   5. planning the serial arm along seed000-circle's IK path: AL vs Ipopt, N = 10, 30, 100 (`arm` runs it alone).
//   6. planning seed001-hexapod (the 6-DOF Gough-Stewart platform): AL vs Ipopt, N = 10, 30
//      (`variplan-bench hexapod [--sizes 10,30,100]`), and the cost of one stage's force derivatives.
//   7. an iota study on seed001-line (AL): warm-started chains vs every value cold, one thread
//      (`variplan-bench study`).
//   9. the arm timed along seed000-circle's path: TOPP-RA, barrier, Ipopt (`path` runs it alone).
//   8. robustness: each planning row over six nearly identical problems (U scaled by 1 + 1e-10 i),
//      Ipopt vs the AL plain vs continued (`variplan-bench ensemble`, ~8 min; not in the full run).
//   9. the stage kernels: microseconds per interval of one evaluation with derivatives, the Lagrangian
//      Hessian callback, the DDP's full stage expansion and one stage's force derivatives, on the PKM
//      (seed001-line) and the arm (`variplan-bench kernels`).
#include "io/ArmScenario.h"
#include "io/TextFormat.h"
#include "planning/ArmPathTiming.h"
#include "planning/ArmPlanningCase.h"
#include "planning/AugmentedLagrangian.h"
#include "planning/Continuation.h"
#include "dynamics/GoughStewartDynamicsT.h"
#include "planning/FiveBarPlanningCase.h"
#include "planning/GoughStewartPlanningCase.h"
#include "planning/GoughStewartPlanningRobot.h"
#include "planning/NestedAutoDiff.h"
#include "planning/InteriorPointSolver.h"
#include "planning/IpoptSolver.h"
#include "planning/LagrangianModel.h"
#include "planning/Seed001Scenarios.h"
#include "path/PathShapes.h"
#include "robots/RobotCase.h"
#include "robots/RobotRegistry.h"
#include "studies/PlanningStudies.h"
#include "studies/Seed000Tables.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QThread>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <limits>
#include <string>

#ifdef VARIPLAN_HAVE_NLOPT
#include "NloptPeer.h"
#endif
#ifdef VARIPLAN_HAVE_KDL
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#endif

using namespace variplan;
using Clock = std::chrono::steady_clock;

namespace {

template <class F>
double bestSeconds(int repeats, F&& f)
{
    double best = std::numeric_limits<double>::infinity();
    for (int r = 0; r < repeats; ++r) {
        const auto t0 = Clock::now();
        f();
        best = std::min(best, std::chrono::duration<double>(Clock::now() - t0).count());
    }
    return best;
}

/// Serial loop, each point warm-started from the previous solution: the common baseline.
double nsPerPoint(const SerialArm& arm, const Path& path, const IkSolver& solver, WarmStart warm, double* worst)
{
    IkWorkspace ws;
    double w = 0.0;
    const double s = bestSeconds(5, [&] {
        IkWarmStart start{arm.initialConfiguration, 0.0};
        w = 0.0;
        for (const Point2& p : path.points) {
            const IkResult r = solver.solve(arm, p, start, ws);
            w = std::max(w, r.error);
            if (warm == WarmStart::PreviousPoint) start = {r.q, r.gain};
        }
    });
    *worst = w;
    return s * 1e9 / static_cast<double>(path.size());
}

#ifdef VARIPLAN_HAVE_KDL
double kdlNsPerPoint(const SerialArm& arm, const Path& path, double tolerance, double* worst)
{
    KDL::Chain chain;
    for (const ArmLink& l : arm.links)
        chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ), KDL::Frame(KDL::Vector(l.length, 0, 0))));
    Eigen::Matrix<double, 6, 1> weights;
    weights << 1, 1, 1, 0, 0, 0;  // position only: the planar task has no orientation constraint
    KDL::ChainIkSolverPos_LMA ik(chain, weights, tolerance, 500, 1e-15);
    KDL::ChainFkSolverPos_recursive fk(chain);
    const unsigned n = static_cast<unsigned>(arm.dof());
    KDL::JntArray q(n), out(n);
    double w = 0.0;
    const double s = bestSeconds(5, [&] {
        for (unsigned i = 0; i < n; ++i) q(i) = arm.initialConfiguration[static_cast<Eigen::Index>(i)];
        w = 0.0;
        for (const Point2& p : path.points) {
            ik.CartToJnt(q, KDL::Frame(KDL::Vector(p.x(), p.y(), 0.0)), out);
            KDL::Frame f;
            fk.JntToCart(out, f);
            w = std::max(w, std::hypot(f.p.x() - p.x(), f.p.y() - p.y()));
            q = out;
        }
    });
    *worst = w;
    return s * 1e9 / static_cast<double>(path.size());
}
#endif

void solverCostPerPoint(const std::vector<ArmScenario>& scenarios)
{
    std::printf("1. Cost per point, serial, warm start from the previous point (best of 5)\n");
    std::printf("%-16s %12s %10s %12s %10s %12s %10s %14s\n", "path", "seed ns", "worst m", "newton ns",
                "worst m", "KDL LMA ns", "worst m", "KDL/newton");
    for (const ArmScenario& s : scenarios) {
        const Path path = s.buildPath();
        double ws = 0, wn = 0;
        const double seed = nsPerPoint(s.arm, path, AdaptiveGainDescent(s.adaptiveGain), WarmStart::PreviousPoint, &ws);
        const double newton = nsPerPoint(s.arm, path, NewtonSolver(s.newton), WarmStart::PreviousPoint, &wn);
#ifdef VARIPLAN_HAVE_KDL
        double wk = 0;
        const double kdl = kdlNsPerPoint(s.arm, path, s.newton.tolerance, &wk);
        std::printf("%-16s %12.0f %10.1e %12.0f %10.1e %12.0f %10.1e %13.1fx\n", s.name.c_str(), seed, ws, newton, wn,
                    kdl, wk, kdl / newton);
#else
        std::printf("%-16s %12.0f %10.1e %12.0f %10.1e %12s %10s %14s\n", s.name.c_str(), seed, ws, newton, wn, "n/a",
                    "", "");
#endif
    }
    std::printf("\n");
}

void parallelEfficiency(const ArmScenario& base, int maxThreads)
{
    std::printf("2. Parallel efficiency T1/(p Tp), circle path, seed solver (defaults: every point from the\n"
                "   initial configuration) and Newton (previous-point warm start, chunked: its anchor pass runs\n"
                "   in the calling thread beside the p workers), best of 5 (3 for 10^5 points)\n");
    PathIkSolver solver;
    for (IkMethod method : {IkMethod::AdaptiveGain, IkMethod::Newton}) {
        for (std::size_t n : {std::size_t(1000), std::size_t(100000)}) {
            ArmScenario s = base;
            s.method = method;
            s.pathSpec.count = n;
            const Path path = s.buildPath();
            const auto ik = s.makeSolver();
            const int repeats = n > 10000 ? 3 : 9;
            double t1 = 0.0;
            PathIkOptions serial = s.resolvedTrajectory();
            serial.serial = true;
            const double ts = bestSeconds(repeats, [&] { solver.solve(s.arm, path, *ik, serial); });
            std::printf("   %-6s N=%-7zu", toString(method).c_str(), n);
            for (int p = 1; p <= maxThreads; ++p) {
                PathIkOptions t = s.resolvedTrajectory();
                t.threads = p;
                const double tp = bestSeconds(repeats, [&] { solver.solve(s.arm, path, *ik, t); });
                if (p == 1) t1 = tp;
                std::printf("  p=%d %.3f", p, t1 / (p * tp));
            }
            std::printf("   (T1 = %.3f ms, serial Ts = %.3f ms: Ts/(2 T2) = %.3f)\n", t1 * 1e3, ts * 1e3,
                        ts / (2.0 * bestSeconds(repeats, [&] {
                            PathIkOptions t = s.resolvedTrajectory();
                            t.threads = 2;
                            solver.solve(s.arm, path, *ik, t);
                        })));
        }
    }
    std::printf("\n");
}

void scaling(const ArmScenario& base)
{
    std::printf("3. Scaling, Newton solver on the circle, all cores, chunked scheme, result buffer reused\n");
    std::printf("%10s %14s %12s\n", "points", "ns per point", "vs 10^3");
    PathIkSolver solver;
    double first = 0.0;
    for (std::size_t n : {std::size_t(1000), std::size_t(10000), std::size_t(100000), std::size_t(1000000)}) {
        ArmScenario s = base;
        s.method = IkMethod::Newton;
        s.pathSpec.count = n;
        const Path path = s.buildPath();
        const auto ik = s.makeSolver();
        // Results go into one reused buffer, as an interactive session re-solving a path does; the
        // first solve into fresh memory also pays the kernel's first-touch page faults.
        PathIkResult result;
        const double t = bestSeconds(n >= 1000000 ? 3 : 5, [&] { solver.solveInto(s.arm, path, *ik, s.resolvedTrajectory(), result); });
        const double ns = t * 1e9 / static_cast<double>(n);
        if (first == 0.0) first = ns;
        std::printf("%10zu %14.1f %11.2fx\n", n, ns, ns / first);
    }
    const std::size_t perPoint = static_cast<std::size_t>(base.arm.dof()) * sizeof(double) + sizeof(PointRecord) +
                                 sizeof(Point2);
    std::printf("   memory per point: %zu bytes (%d joint angles x 8 + record %zu + reference point %zu);\n"
                "   the joints CSV adds ~%d bytes of text per point\n\n",
                perPoint, base.arm.dof(), sizeof(PointRecord), sizeof(Point2), 20 * (base.arm.dof() + 4) + 20);
}

/// One planning row: wall time, ratio to the reference (Ipopt), gap, violation, iterations and,
/// for the AL, inner iterations, merit evaluations per inner iteration and us per inner iteration
/// per interval.
void planningRow(int n, const char* name, const PlanResult& r, const PlanResult& ref)
{
    int evaluations = 0;
    for (const OuterIterationRecord& h : r.history) evaluations += h.evaluations;
    const bool al = r.innerIterations > 0;
    std::printf("%6d  %-9s %-14s %9.3f %7.2fx %+9.3f %9.1e %6d %7s %6s %9s\n", n, name, toString(r.status).c_str(), r.seconds,
                r.seconds / std::max(1e-12, ref.seconds), 100.0 * (r.objective - ref.objective) / std::abs(ref.objective),
                std::max(r.equalityViolation, r.inequalityViolation), r.iterations,
                al ? std::to_string(r.innerIterations).c_str() : "",
                al ? format("%.2f", static_cast<double>(evaluations) / r.innerIterations).c_str() : "",
                al ? format("%.1f", r.seconds * 1e6 / r.innerIterations / n).c_str() : "");
}

void planningHeader()
{
    std::printf("%6s  %-9s %-14s %9s %8s %9s %9s %6s %7s %6s %9s\n", "N", "solver", "status", "seconds", "/ipopt", "gap %",
                "viol", "iters", "inner", "ev/it", "us/it/N");
}

AugmentedLagrangianOptions withInner(AugmentedLagrangianOptions::InnerSolver inner)
{
    AugmentedLagrangianOptions o;
    o.innerSolver = inner;
    return o;
}

/// The DDP AL with continuation in N down to ~10 intervals (`plan --continuation 10`).
PlanResult solveContinued(const TimeEnergyProblem& problem)
{
    AugmentedLagrangianOptions o;
    o.continuationIntervals = 10;
    return solveTimeEnergy(problem, o);
}

void planning(const std::vector<int>& sizes, bool large)
{
    using Inner = AugmentedLagrangianOptions::InnerSolver;
    std::printf("4. Planning, seed001-line (and -passage): AL with the stagewise Newton (DDP) inner loop and with the\n"
                "   paper's L-BFGS vs Ipopt (exact Hessian) vs NLopt AUGLAG + LD_LBFGS (same problem, same exact\n"
                "   gradients; /ipopt = wall time over Ipopt's; gap = objective relative to Ipopt's; viol = max violation;\n"
                "   iters = outer (AL) or Ipopt iterations; ev/it = merit evaluations per inner iteration)\n");
    planningHeader();
    for (const char* scenario : {"pkm-line", "pkm-passage"}) {
        for (int n : sizes) {
            if (std::string(scenario) == "pkm-passage" && n != 30) continue;  // one passage row
            PlanarPkmPlanningCase c = seed001Case(scenario);
            c.settings.intervals = n;
            const PlanarPkmTimeEnergyProblem problem(c.pkm, c.settings);
            const PlanResult ref = solveWithIpopt(problem);
            const char* tag = std::string(scenario) == "pkm-line" ? "" : " (passage)";
            std::printf("%s", tag);
            if (*tag) std::printf("\n");
            planningRow(n, "ipopt", ref, ref);
            planningRow(n, "ipm", solveWithInteriorPoint(problem), ref);
            planningRow(n, "al-ddp", solveWithAugmentedLagrangian(problem, withInner(Inner::Stagewise)), ref);
            if (n >= 30 && n <= 100) planningRow(n, "al-ddp-c", solveContinued(problem), ref);
            if (n <= 100 || large) planningRow(n, "al-lbfgs", solveWithAugmentedLagrangian(problem, withInner(Inner::Lbfgs)), ref);
#ifdef VARIPLAN_HAVE_NLOPT
            if (n <= 100) planningRow(n, "nlopt", bench::solveWithNloptAuglag(problem, 1e-6, 200000), ref);  // N = 100: ~80 s
#endif
        }
    }
    // Large N that is not the fixed-time regime: h_min = 0.5 ms keeps N h_min below the optimal
    // T (~1.12 s) up to N = 1000, so the h_k are free again (Ipopt: ~8 s at N = 300, 77-145 s at 1000).
    bool header = false;
    for (int n : sizes) {
        if (n < 300) continue;
        if (!header) std::printf(" (seed001-line, h_min = 0.5 ms: not the fixed-time regime)\n");
        header = true;
        PlanarPkmPlanningCase c = seed001Case("pkm-line");
        c.settings.intervals = n;
        c.settings.hMin = 0.0005;
        const PlanarPkmTimeEnergyProblem problem(c.pkm, c.settings);
        const PlanResult ref = solveWithIpopt(problem);
        planningRow(n, "ipopt", ref, ref);
        planningRow(n, "ipm", solveWithInteriorPoint(problem), ref);
        planningRow(n, "al-ddp", solveWithAugmentedLagrangian(problem, withInner(Inner::Stagewise)), ref);
        planningRow(n, "al-ddp-c", solveContinued(problem), ref);
    }
    std::printf("\n");
}

/// The IK solution along a seed 000 scenario's path: the joint path the arm's planning rows follow.
PathIkResult ikAlong(const ArmScenario& s)
{
    PathIkSolver trajectory;
    return trajectory.solve(s.arm, s.buildPath(), *s.makeSolver(), s.resolvedTrajectory());
}

/// The same problem class on the serial arm: joint space along seed000-circle's IK path.
void armPlanning(const std::vector<int>& sizes)
{
    using Inner = AugmentedLagrangianOptions::InnerSolver;
    std::printf("5. Planning, serial arm in joint space along seed000-circle's IK path (4 passage configurations):\n"
                "   AL (DDP and L-BFGS inner loops) vs Ipopt on the same TimeEnergyProblem\n");
    planningHeader();
    const ArmScenario s = loadArmScenario("arm-circle");
    const PathIkResult ik = ikAlong(s);
    for (int n : sizes) {
        ArmPlanningOptions o;
        o.intervals = n;
        const ArmPlanningCase c = armPlanningAlongIkPath(s.arm, ik, o);
        const TimeEnergyProblem problem(c.robot, c.settings);
        const PlanResult ref = solveWithIpopt(problem);
        planningRow(n, "ipopt", ref, ref);
        planningRow(n, "ipm", solveWithInteriorPoint(problem), ref);
        planningRow(n, "al-ddp", solveWithAugmentedLagrangian(problem, withInner(Inner::Stagewise)), ref);
        if (n >= 30) planningRow(n, "al-ddp-c", solveContinued(problem), ref);
        if (n <= 30) planningRow(n, "al-lbfgs", solveWithAugmentedLagrangian(problem, withInner(Inner::Lbfgs)), ref);  // N = 100: minutes
    }
    std::printf("\n");
}

/// The arm timed along seed000-circle's whole IK path (1000 points): TOPP-RA, the barrier method and
/// Ipopt on the same convex problem, time-optimal and time-energy; and the time-optimal T against the
/// joint-space plan through 4 passages (N = 30, AL) on the same circle.
void pathTiming()
{
    std::printf("9. Timing the arm along seed000-circle's IK path (1000 points), |tau| <= 100 N m:\n"
                "   best of 5 wall times (the grid and TOPP-RA included in every solver's); ratio = Ipopt / this\n");
    const ArmScenario s = loadArmScenario("arm-circle");
    const Path path = s.buildPath();
    const PathIkResult ik = ikAlong(s);
    std::printf("   %-13s %-13s %10s %8s %12s %10s %8s\n", "objective", "solver", "ms", "ratio", "T [s]", "objective", "iter.");
    for (const PathObjective objective : {PathObjective::TimeOptimal, PathObjective::TimeEnergy}) {
        PathTimingSettings settings;
        settings.objective = objective;
        settings.limits.torqueLower = Eigen::VectorXd::Constant(s.arm.dof(), -100.0);
        settings.limits.torqueUpper = Eigen::VectorXd::Constant(s.arm.dof(), 100.0);
        settings.U = 1e-4 * Eigen::MatrixXd::Identity(s.arm.dof(), s.arm.dof());
        double ipoptSeconds = 0.0;
        for (const PathSolver solver : {PathSolver::Ipopt, PathSolver::Barrier, PathSolver::Reachability}) {
            if (solver == PathSolver::Reachability && objective != PathObjective::TimeOptimal) continue;
            settings.solver = solver;
            PathTiming t;
            const double seconds = bestSeconds(5, [&] { t = timeArmAlongPath(s.arm, path, ik, settings); });
            if (solver == PathSolver::Ipopt) ipoptSeconds = seconds;
            const char* name = solver == PathSolver::Ipopt ? "ipopt" : solver == PathSolver::Barrier ? "barrier" : "topp-ra";
            std::printf("   %-13s %-13s %10.2f %7.1fx %12.6f %10.7f %8d%s\n", toString(objective).c_str(), name, seconds * 1e3,
                        ipoptSeconds / seconds, t.travelTime, t.result.objective, t.result.iterations,
                        t.result.usable() ? "" : (" " + toString(t.result.status)).c_str());
        }
    }
    ArmPlanningOptions o;
    o.intervals = 30;
    const ArmPlanningCase c = armPlanningAlongIkPath(s.arm, ik, o);
    const TimeEnergyProblem problem(c.robot, c.settings);
    const PlanResult joint = solveContinued(problem);
    std::printf("   joint-space plan through 4 passages (N = 30, AL): T = %.6f s, %s; its end effector leaves the path\n\n",
                problem.travelTime(joint.z), toString(joint.status).c_str());
}

/// Microseconds per call of f, each call timed over enough repeats to last ~0.2 s, best of three.
template <class F>
double microsecondsPerCall(F&& f)
{
    int calls = 1;
    for (;;) {
        const auto t0 = Clock::now();
        for (int i = 0; i < calls; ++i) f();
        if (std::chrono::duration<double>(Clock::now() - t0).count() > 0.05) break;
        calls *= 2;
    }
    calls *= 4;
    return bestSeconds(3, [&] { for (int i = 0; i < calls; ++i) f(); }) * 1e6 / calls;
}

/// Seed 001's Gough-Stewart platform (seed001-hexapod): AL (DDP) vs Ipopt, and the stage kernels' cost.
void fiveBarPlanning(const std::vector<int>& sizes)
{
    std::printf("6b. Planning, five-bar-pick (planar five-bar, one passage): Ipopt vs the interior point vs the AL\n"
                "    (al-ddp-c: continuation, what `plan` runs by default)\n");
    planningHeader();
    for (int n : sizes) {
        std::unique_ptr<RobotCase> c = loadRobotCase("five-bar-pick");
        c->setIntervals(n);
        const auto problem = c->planningProblem(nullptr, nullptr);
        const PlanResult ref = solveWithIpopt(*problem);
        planningRow(n, "ipopt", ref, ref);
        planningRow(n, "ipm", solveWithInteriorPoint(*problem), ref);
        planningRow(n, "al-ddp-c", solveContinued(*problem), ref);
    }
    std::printf("\n");
}

void hexapodPlanning(const std::vector<int>& sizes)
{
    using Inner = AugmentedLagrangianOptions::InnerSolver;
    std::printf("6. Planning, seed001-hexapod (6-DOF Gough-Stewart platform, one pose passage): AL (DDP inner loop) vs Ipopt\n");
    const GoughStewartPlanningCase base = goughStewartCase("hexapod-lift-and-turn");
    {
        // What one stage costs: forces, their exact Jacobian (AD) and the weighted Hessian (nested AD).
        const auto robot = base.robot();
        const Eigen::VectorXd q = base.settings.start, w = Eigen::VectorXd::Constant(6, 0.1), v = Eigen::VectorXd::Constant(6, 0.5);
        const Eigen::VectorXd c = Eigen::VectorXd::Ones(6);
        Eigen::VectorXd tau;
        Eigen::MatrixXd jac, hess;
        const double fu = microsecondsPerCall([&] { tau = robot->forces(q, w, v); });
        const double ju = microsecondsPerCall([&] { robot->forceDerivatives(q, w, v, nullptr, tau, jac, nullptr); });
        const double hu = microsecondsPerCall([&] { robot->forceDerivatives(q, w, v, &c, tau, jac, &hess); });
        const Eigen::MatrixXd closedHess = hess, closedJac = jac;
        // The nested AD these sweeps replaced (forward AD over 18 for the Jacobian, nested over
        // (q, qd) with the affine shortcut for the Hessian), in the same run: the baseline.
        const GoughStewart& h = robot->hexapod();
        using Ad18 = Eigen::AutoDiffScalar<Eigen::Matrix<double, 18, 1>>;
        Eigen::Matrix<double, 6, 18> adJac;
        const double jAd = microsecondsPerCall([&] {
            gough_stewart_detail::Vec6<Ad18> pa, wa, va;
            for (int i = 0; i < 6; ++i) pa(i) = Ad18(q[i], 18, i), wa(i) = Ad18(w[i], 18, 6 + i), va(i) = Ad18(v[i], 18, 12 + i);
            const gough_stewart_detail::Vec6<Ad18> t = gough_stewart_detail::legForces<Ad18>(h, pa, wa, va);
            for (int i = 0; i < 6; ++i) adJac.row(i) = t(i).derivatives().transpose();
        });
        Eigen::Matrix<double, 18, 18> adHess;
        const double hAd = microsecondsPerCall([&] {
            adHess = accelerationAffineHessian<6>(Vector6d(q), Vector6d(w), Vector6d(v), [&](const auto& pose, const auto& rate, const auto& acc) {
                using S = typename std::decay_t<decltype(pose)>::Scalar;
                const gough_stewart_detail::Vec6<S> f = gough_stewart_detail::legForces<S>(h, pose, rate, acc);
                S sum(0.0);
                for (int i = 0; i < 6; ++i) sum += c[i] * f(i);
                return sum;
            });
        });
        Eigen::VectorXd m;
        Eigen::MatrixXd mj;
        const Eigen::VectorXd lambda = Eigen::VectorXd::Constant(robot->marginCount(), 0.1);
        const double mu = microsecondsPerCall([&] { robot->margins(q, m, mj); });
        const double pu = microsecondsPerCall([&] { hess = robot->positionHessian(q, 1.0, lambda); });
        std::printf("   per stage: leg forces %.2f us; + Jacobian %.2f us (nested AD %.1f us: %.1fx); + weighted Hessian %.1f us\n"
                    "   (nested AD %.0f us: %.0fx; the two agree to %.1e absolute); margins + Jacobian %.1f us, their Hessian with the singularity cost %.1f us\n",
                    fu, ju, jAd, jAd / ju, hu, hAd, hAd / hu, std::max((adHess - closedHess).cwiseAbs().maxCoeff(), (adJac - closedJac).cwiseAbs().maxCoeff()), mu, pu);
    }
    planningHeader();
    for (int n : sizes) {
        GoughStewartPlanningCase c = base;
        c.settings.intervals = n;
        const TimeEnergyProblem problem(c.robot(), c.settings);
        const PlanResult ref = solveWithIpopt(problem);
        planningRow(n, "ipopt", ref, ref);
        planningRow(n, "ipm", solveWithInteriorPoint(problem), ref);
        planningRow(n, "al-ddp", solveWithAugmentedLagrangian(problem, withInner(Inner::Stagewise)), ref);
    }
    std::printf("\n");
}

/// What one interval of a problem costs in the kernels every solver shares (issue 8's target: a full
/// stage expansion <= 3 us per interval), at the problem's initial point and a mid-solve multiplier.
void kernelRow(const char* name, const TimeEnergyProblem& problem)
{
    const int n = problem.stageCount(), d = problem.stageDof();
    const Eigen::VectorXd z = problem.initialPoint();
    double f = 0.0;
    Eigen::VectorXd grad, rows, jac, hess;
    const Eigen::VectorXd lambda = Eigen::VectorXd::Constant(problem.constraintCount(), 0.1);
    const double evalUs = microsecondsPerCall([&] { problem.evaluateWithDerivatives(z, f, grad, rows, jac); }) / n;
    const double hessUs = microsecondsPerCall([&] { problem.hessianValues(z, 1.0, lambda, hess); }) / n;
    LagrangianModel model(problem, &problem);
    const Eigen::VectorXd u = model.initialPoint();
    const double meritUs = microsecondsPerCall([&] { f += model.meritOnly(u, 10.0); }) / n;
    StageExpansion e;
    const double expandUs = microsecondsPerCall([&] {
        model.invalidate();  // a new point each time: the merit evaluation is part of the expansion
        model.stageExpansion(u, 10.0, e);
    }) / n;
    const PlanningRobot& robot = problem.robot();
    const Eigen::VectorXd q = z.segment(problem.stageOffset(n / 2), d), w = z.segment(problem.stageOffset(n / 2) + d, d);
    const Eigen::VectorXd v = z.segment(problem.stageOffset(n / 2) + 2 * d, d), c = Eigen::VectorXd::Constant(d, 0.1);
    Eigen::VectorXd tau;
    Eigen::MatrixXd fj, fh;
    const double jacUs = microsecondsPerCall([&] { robot.forceDerivatives(q, w, v, nullptr, tau, fj, nullptr); });
    const double forceHessUs = microsecondsPerCall([&] { robot.forceDerivatives(q, w, v, &c, tau, fj, &fh); });
    std::printf("%-34s %5d %9.2f %9.2f %9.2f %11.2f %12.2f %13.2f\n", name, n, meritUs, evalUs, hessUs, expandUs, jacUs, forceHessUs);
}

void kernels()
{
    std::printf("9. Stage kernels, us per interval: the AL merit alone (a DDP line-search trial), one evaluation with\n"
                "   derivatives (f, gradient, rows, Jacobian), the Lagrangian Hessian callback (what Ipopt calls), the\n"
                "   DDP's full stage expansion (merit, gradient and dense stage blocks); and per stage: the robot's\n"
                "   forces + Jacobian, + weighted Hessian (closed forms)\n");
    std::printf("%-34s %5s %9s %9s %9s %11s %12s %13s\n", "problem", "N", "merit", "eval", "hessian", "expansion", "tau+jac", "tau+jac+hess");
    for (int n : {30, 100}) {
        PlanarPkmPlanningCase c = seed001Case("pkm-line");
        c.settings.intervals = n;
        kernelRow("seed001-line (PKM, 2 dof)", PlanarPkmTimeEnergyProblem(c.pkm, c.settings));
    }
    const ArmScenario s = loadArmScenario("arm-circle");
    const PathIkResult ik = ikAlong(s);
    ArmPlanningOptions o;
    o.intervals = 100;
    const ArmPlanningCase arm = armPlanningAlongIkPath(s.arm, ik, o);
    kernelRow("seed000-circle arm (joint space)", TimeEnergyProblem(arm.robot, arm.settings));
    GoughStewartPlanningCase hexapod = goughStewartCase("hexapod-lift-and-turn");
    hexapod.settings.intervals = 30;
    kernelRow("seed001-hexapod (6 dof)", TimeEnergyProblem(hexapod.robot(), hexapod.settings));
    FiveBarPlanningCase fiveBar = fiveBarCase("five-bar-pick");
    fiveBar.settings.intervals = 30;
    kernelRow("five-bar-pick (2 dof)", TimeEnergyProblem(fiveBar.robot(), fiveBar.settings));
    std::printf("\n");
}

/// An iota sweep with the AL, each value from its neighbour's plan (the default) vs every value cold.
void studyWarmStart()
{
    std::printf("7. Study: iota = 1.1^i, i = 0 .. 7, on seed001-line N = 30, AL, one thread: warm-started chains of %d vs cold\n",
                kWarmStartChain);
    const Project base = loadProject("pkm-line");  // N = 30
    std::vector<double> values;
    for (int i = 0; i < 8; ++i) values.push_back(std::pow(1.1, i));
    std::printf("   %-6s %9s %12s %10s %s\n", "start", "seconds", "inner it.", "budget hit", "objective (first, last)");
    for (bool warm : {true, false}) {
        QElapsedTimer t;
        t.start();
        StudyOptions options;
        options.solver = PlannerKind::AugmentedLagrangian;
        options.threads = 1;
        options.warmStart = warm;
        const std::vector<StudyPoint> points = runProjectStudy(base, StudyParameter::Iota, values, options);
        const double seconds = t.nsecsElapsed() * 1e-9;
        long long inner = 0;
        int spent = 0;
        for (const StudyPoint& pt : points) {
            inner += pt.innerIterations;
            if (pt.innerIterations >= AugmentedLagrangianOptions().resolvedTotalInnerIterations()) ++spent;
        }
        std::printf("   %-6s %9.3f %12lld %7d/%zu  %.8g, %.8g\n", warm ? "warm" : "cold", seconds, inner, spent, points.size(),
                    points.front().objective, points.back().objective);
    }
    std::printf("\n");
}

/// What a solver did over one ensemble of nearly identical problems.
struct EnsembleStats {
    std::vector<double> seconds, gaps;  ///< per member; gap in % of the reference objective
    int usable = 0;                     ///< optimal or acceptable, violation <= 1e-6
    int atOptimum = 0;                  ///< usable and within 0.1 % of the reference objective
    int budgetSpent = 0;                ///< AL: the inner iteration budget ran out
    long long inner = 0;
};

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : (v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]));
}

/// Robustness, not one draw: the DDP's path far from the optimum is sensitive to the last bits of its
/// input (last sessions measured 10 to 10000 inner iterations on problems differing by 1e-10), so one
/// run per row is a lottery ticket. Each row here solves `members` problems whose weight U differs by a
/// relative 1e-10 * i and reports the spread: median and worst wall time, how many ended usable, how
/// many spent the AL's inner budget, and the objective's spread against the first member's Ipopt optimum.
void ensembles(int members)
{
    std::printf("8. Ensembles: each row solves %d problems with U scaled by 1 + 1e-10 i (i = 0 .. %d): median and worst\n"
                "   wall time, usable ends (optimal/acceptable at violation <= 1e-6), usable within +0.1 %% of member 0's\n"
                "   Ipopt optimum, AL inner budget spent, objective gap range against that optimum, total inner iterations;\n"
                "   al-ddp-c (continuation down to 10 intervals) is what `plan` runs by default; ipm: VariPlan's interior\n"
                "   point, its column the total of its iterations\n",
                members, members - 1);
    std::printf("%-22s %-9s %9s %9s %7s %7s %7s %19s %9s\n", "case", "solver", "median s", "worst s", "usable", "<=0.1%",
                "budget", "gap % (min..max)", "inner");
    const ArmScenario circle = loadArmScenario("arm-circle");
    const PathIkResult ik = ikAlong(circle);
    struct Row {
        const char* name;
        int n;
        bool al = true;  ///< the hexapod's AL takes ~35 s a member at N = 30 (and the five-bar's is no default):
                         ///< Ipopt and the interior point only
    };
    const int budget = AugmentedLagrangianOptions().resolvedTotalInnerIterations();
    for (const Row row : {Row{"pkm-line", 30}, Row{"pkm-line", 100}, Row{"pkm-passage", 30}, Row{"pkm-passage", 100},
                          Row{"arm-circle", 10}, Row{"arm-circle", 30}, Row{"arm-circle", 100}, Row{"hexapod", 10, false},
                          Row{"hexapod", 30, false}, Row{"five-bar-pick", 30, false}, Row{"five-bar-pick", 100, false}}) {
        auto problemFor = [&](int i) -> std::unique_ptr<TimeEnergyProblem> {
            const double scale = 1.0 + 1e-10 * i;
            if (std::string(row.name) == "hexapod") {
                GoughStewartPlanningCase c = goughStewartCase("hexapod-lift-and-turn");
                c.settings.intervals = row.n;
                c.settings.weights.U *= scale;
                return std::make_unique<TimeEnergyProblem>(c.robot(), c.settings);
            }
            if (std::string(row.name) == "five-bar-pick") {
                FiveBarPlanningCase c = fiveBarCase("five-bar-pick");
                c.settings.intervals = row.n;
                c.settings.weights.U *= scale;
                return std::make_unique<TimeEnergyProblem>(c.robot(), c.settings);
            }
            if (std::string(row.name) == "arm-circle") {
                ArmPlanningOptions o;
                o.intervals = row.n;
                ArmPlanningCase c = armPlanningAlongIkPath(circle.arm, ik, o);
                c.settings.weights.U *= scale;
                return std::make_unique<TimeEnergyProblem>(c.robot, c.settings);
            }
            PlanarPkmPlanningCase c = seed001Case(row.name);
            c.settings.intervals = row.n;
            c.settings.weights.U *= scale;
            return std::make_unique<PlanarPkmTimeEnergyProblem>(c.pkm, c.settings);
        };
        double reference = 0.0;
        for (const char* solver : {"ipopt", "ipm", "al-ddp", "al-ddp-c"}) {
            if (!row.al && std::string(solver).starts_with("al")) continue;
            EnsembleStats st;
            for (int i = 0; i < members; ++i) {
                const auto problem = problemFor(i);
                const std::string which = solver;
                const PlanResult r = which == "ipopt"    ? solveWithIpopt(*problem)
                                     : which == "ipm"    ? solveWithInteriorPoint(*problem)
                                     : which == "al-ddp" ? solveWithAugmentedLagrangian(*problem, AugmentedLagrangianOptions())
                                                         : solveContinued(*problem);
                if (which == "ipopt" && i == 0) reference = r.objective;
                st.seconds.push_back(r.seconds);
                st.gaps.push_back(100.0 * (r.objective - reference) / std::abs(reference));
                const bool ok = r.usable() && std::max(r.equalityViolation, r.inequalityViolation) <= 1e-6;
                st.usable += ok ? 1 : 0;
                st.atOptimum += ok && st.gaps.back() <= 0.1 ? 1 : 0;
                st.budgetSpent += r.innerIterations >= budget ? 1 : 0;
                st.inner += which == "ipm" ? r.iterations : r.innerIterations;  // the interior point's own iterations
            }
            const std::string label = std::string(row.name) + " N=" + std::to_string(row.n);
            const auto [lo, hi] = std::minmax_element(st.gaps.begin(), st.gaps.end());
            std::printf("%-22s %-9s %9.3f %9.3f %4d/%-2d %4d/%-2d %4d/%-2d %+9.3f..%+8.3f %9s\n", label.c_str(), solver,
                        median(st.seconds), *std::max_element(st.seconds.begin(), st.seconds.end()), st.usable, members, st.atOptimum,
                        members, st.budgetSpent, members, *lo, *hi,
                        std::string(solver) == "ipopt" ? "" : std::to_string(st.inner).c_str());
            std::fflush(stdout);
        }
    }
    std::printf("\n");
}

}  // namespace

int main(int argc, char** argv)
{
    QCoreApplication app(argc, argv);
    const int cores = std::max(1, QThread::idealThreadCount());
    std::printf("variplan-bench on %d cores\n\n", cores);
    // variplan-bench [ik|planning|arm|path|hexapod|five-bar-pick|study|ensemble|all] [--large] [--sizes N,N,...]
    const QStringList args = app.arguments();
    const bool large = args.contains("--large");
    const bool hexapodOnly = args.contains("hexapod");
    if (args.contains("arm")) {
        armPlanning({10, 30, 100});
        return 0;
    }
    if (args.contains("study")) {
        studyWarmStart();
        return 0;
    }
    if (args.contains("path")) {
        pathTiming();
        return 0;
    }
    if (args.contains("five-bar-pick")) {
        fiveBarPlanning({10, 30, 100});
        return 0;
    }
    if (args.contains("kernels")) {
        kernels();
        return 0;
    }
    if (args.contains("ensemble")) {  // ~8 min on 2 cores
        ensembles(6);
        return 0;
    }
    const bool ik = !args.contains("planning") && !hexapodOnly, plan = !args.contains("ik");
    if (ik) {
        const std::vector<ArmScenario> scenarios = seed000Scenarios();
        solverCostPerPoint(scenarios);
        parallelEfficiency(scenarios[2], 2 * cores);
        scaling(scenarios[2]);
    }
    if (plan) {
        std::vector<int> sizes = large ? std::vector<int>{10, 30, 100, 300, 1000} : std::vector<int>{10, 30, 100};
        // --sizes 300,1000: only these N (the large sizes take many minutes)
        const qsizetype at = args.indexOf("--sizes");
        if (at >= 0 && at + 1 < args.size()) {
            sizes.clear();
            for (const QString& v : args[at + 1].split(',')) {
                bool ok = false;
                const int n = v.toInt(&ok);
                if (!ok || n < 2) {
                    std::fprintf(stderr, "--sizes: expected a comma-separated list of N >= 2, got '%s'\n", qPrintable(v));
                    return 2;
                }
                sizes.push_back(n);
            }
        }
        if (hexapodOnly) {
            // variplan-bench hexapod [--sizes ...]: N = 10, 30 by default; --sizes 100 adds the row the
            // issue asks for, but the AL spent its budget there (docs/benchmarks.md, "Planning the Gough-Stewart platform").
            hexapodPlanning(at < 0 ? std::vector<int>{10, 30} : sizes);
            return 0;
        }
        planning(sizes, large);
        if (at < 0) {
            armPlanning({10, 30, 100});
            hexapodPlanning({10, 30});
            fiveBarPlanning({10, 30, 100});
            studyWarmStart();
            pathTiming();
        }
    }
    return 0;
}
