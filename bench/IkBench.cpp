#include "BenchSections.h"
#include "BenchCommon.h"

#include "path/PathShapes.h"
#include "studies/Seed000Tables.h"

#include <cmath>
#include <cstdio>

#ifdef VARIPLAN_HAVE_KDL
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#endif

namespace variplan::bench {

namespace {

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

}  // namespace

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

}  // namespace variplan::bench
