// VariPlan's interior-point solver (planning/InteriorPointSolver.h): its Newton step against the full
// primal-dual system assembled densely, its optimum against Ipopt's on every robot, repeatability.

#include "BuiltInProblems.h"
#include "planning/InteriorPointFilter.h"
#include "planning/InteriorPointKkt.h"
#include "planning/InteriorPointProblem.h"
#include "planning/InteriorPointSolver.h"
#include "planning/IpoptSolver.h"
#include "planning/TimeEnergyProblem.h"

#include <Eigen/Dense>
#include <QtTest>
#include <cmath>

using namespace variplan;

namespace {

/// min 1e308 (x + 1) over 0 <= x <= 10 from x = 5: a cost that overflows at the start.
class OverflowingCost final : public NlpProblem {
public:
    int variableCount() const override { return 1; }
    int constraintCount() const override { return 0; }
    void variableBounds(Eigen::VectorXd& l, Eigen::VectorXd& u) const override
    {
        l = Eigen::VectorXd::Zero(1);
        u = Eigen::VectorXd::Constant(1, 10.0);
    }
    void constraintBounds(Eigen::VectorXd& l, Eigen::VectorXd& u) const override
    {
        l.resize(0);
        u.resize(0);
    }
    Eigen::VectorXd initialPoint() const override { return Eigen::VectorXd::Constant(1, 5.0); }
    double objective(const Eigen::VectorXd& z) const override { return 1e308 * (z[0] + 1.0); }
    void objectiveGradient(const Eigen::VectorXd&, Eigen::VectorXd& g) const override { g = Eigen::VectorXd::Constant(1, 1e308); }
    void constraints(const Eigen::VectorXd&, Eigen::VectorXd& c) const override { c.resize(0); }
    const std::vector<JacobianEntry>& jacobianStructure() const override { return structure_; }
    void jacobianValues(const Eigen::VectorXd&, Eigen::VectorXd& v) const override { v.resize(0); }

private:
    std::vector<JacobianEntry> structure_;
};

/// The full primal-dual Newton system of Wächter & Biegler (2006) eq. 11, dense, over
/// (dy, dlambda, dzL, dzU) with the bound multipliers of absent bounds left out, and its solution.
struct DenseSystem {
    Eigen::MatrixXd k;
    Eigen::VectorXd rhs;
    std::vector<int> lo, up;
    double reciprocalCondition = 1.0;  ///< an estimate, of K
    /// The unknowns (dy, dlambda, dzL, dzU) of a step, the absent bounds' multipliers left out.
    Eigen::VectorXd unknownsOf(const InteriorPointStep& s) const
    {
        const Eigen::Index ny = s.dy.size(), m = s.dLambda.size();
        Eigen::VectorXd x(rhs.size());
        x << s.dy, s.dLambda, Eigen::VectorXd::Zero(rhs.size() - ny - m);
        for (size_t j = 0; j < lo.size(); ++j) x[ny + m + static_cast<Eigen::Index>(j)] = s.dzL[lo[j]];
        for (size_t j = 0; j < up.size(); ++j) x[ny + m + static_cast<Eigen::Index>(lo.size() + j)] = s.dzU[up[j]];
        return x;
    }
    /// |K x - rhs| relative to |K| |x| + |rhs| (max norms): the step's backward error in the full system.
    double backwardError(const InteriorPointStep& s) const
    {
        const Eigen::VectorXd x = unknownsOf(s);
        const double kNorm = k.cwiseAbs().rowwise().sum().maxCoeff();
        return (k * x - rhs).lpNorm<Eigen::Infinity>() / (kNorm * x.lpNorm<Eigen::Infinity>() + rhs.lpNorm<Eigen::Infinity>());
    }
};

InteriorPointStep denseStep(const InteriorPointKkt& kkt, const InteriorPointIterate& it, double mu, const Eigen::MatrixXd& w,
                            const Eigen::MatrixXd& a, const Eigen::VectorXd& gradient, const Eigen::VectorXd& c,
                            DenseSystem& system)
{
    const int ny = kkt.primalCount(), m = kkt.rowCount();
    std::vector<int> lo, up;
    for (int i = 0; i < ny; ++i) {
        if (kkt.hasLower(i)) lo.push_back(i);
        if (kkt.hasUpper(i)) up.push_back(i);
    }
    const int nl = static_cast<int>(lo.size()), nu = static_cast<int>(up.size());
    const int size = ny + m + nl + nu;
    Eigen::MatrixXd k = Eigen::MatrixXd::Zero(size, size);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(size);
    k.topLeftCorner(ny, ny) = w;
    k.block(0, ny, ny, m) = a.transpose();
    k.block(ny, 0, m, ny) = a;
    rhs.head(ny) = -(gradient + a.transpose() * it.lambda - it.zL + it.zU);
    // The barrier's damping of a variable bounded on one side only (Wächter & Biegler, section 3.7).
    for (int i = 0; i < ny; ++i) {
        if (kkt.hasLower(i) && !kkt.hasUpper(i)) rhs[i] -= kBarrierDamping * mu;
        if (kkt.hasUpper(i) && !kkt.hasLower(i)) rhs[i] += kBarrierDamping * mu;
    }
    rhs.segment(ny, m) = -c;
    for (int j = 0; j < nl; ++j) {
        const int i = lo[static_cast<size_t>(j)], r = ny + m + j;
        const double slack = it.y[i] - kkt.lower()[i];
        k(i, r) = -1.0;
        k(r, i) = it.zL[i];
        k(r, r) = slack;
        rhs[r] = -(slack * it.zL[i] - mu);
    }
    for (int j = 0; j < nu; ++j) {
        const int i = up[static_cast<size_t>(j)], r = ny + m + nl + j;
        const double slack = kkt.upper()[i] - it.y[i];
        k(i, r) = 1.0;
        k(r, i) = -it.zU[i];
        k(r, r) = slack;
        rhs[r] = -(slack * it.zU[i] - mu);
    }
    // In long double, so the reference is more accurate than the step it checks.
    using MatrixL = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;
    const MatrixL kl = k.cast<long double>();
    const Eigen::FullPivLU<MatrixL> lu(kl);
    const Eigen::Matrix<long double, Eigen::Dynamic, 1> xl = lu.solve(rhs.cast<long double>());
    system.reciprocalCondition = static_cast<double>(lu.rcond());
    const Eigen::VectorXd x = xl.cast<double>();
    system.k = k;
    system.rhs = rhs;
    system.lo = lo;
    system.up = up;
    InteriorPointStep s;
    s.dy = x.head(ny);
    s.dLambda = x.segment(ny, m);
    s.dzL = Eigen::VectorXd::Zero(ny);
    s.dzU = Eigen::VectorXd::Zero(ny);
    for (int j = 0; j < nl; ++j) s.dzL[lo[static_cast<size_t>(j)]] = x[ny + m + j];
    for (int j = 0; j < nu; ++j) s.dzU[up[static_cast<size_t>(j)]] = x[ny + m + nl + j];
    return s;
}

double relativeError(const Eigen::VectorXd& a, const Eigen::VectorXd& b)
{
    return (a - b).lpNorm<Eigen::Infinity>() / std::max(1.0, b.lpNorm<Eigen::Infinity>());
}
}  // namespace

class TestInteriorPoint : public QObject {
    Q_OBJECT
private slots:
    void theNewtonStepSolvesTheFullPrimalDualSystem_data()
    {
        QTest::addColumn<QString>("name");
        QTest::addColumn<int>("intervals");
        QTest::addColumn<bool>("nearBounds");
        for (const char* name : {"pkm-line", "pkm-passage", "arm-circle", "hexapod-lift-and-turn", "five-bar-pick"})
            for (const bool near : {false, true})
                QTest::newRow(qPrintable(QString("%1 %2").arg(name, near ? "bounds active" : "interior"))) << QString(name) << 8 << near;
    }

    void theNewtonStepSolvesTheFullPrimalDualSystem()
    {
        QFETCH(QString, name);
        QFETCH(int, intervals);
        QFETCH(bool, nearBounds);
        const auto problem = builtInProblem(name.toStdString(), intervals);
        const Eigen::VectorXd x0 = problem->initialPoint();
        const InteriorPointProblem scaled(*problem, x0);
        const int n = scaled.variableCount(), ny = scaled.primalCount(), m = scaled.rowCount();
        InteriorPointKkt kkt(ny, m, scaled.jacobianStructure(), scaled.hessianStructure(), scaled.lower(), scaled.upper());
        // An iterate strictly inside every bound; "bounds active": every third bounded entry 1e-6 from
        // its bound with its multiplier 1 and mu = 1e-6, as near a solution where those bounds hold.
        InteriorPointIterate it;
        it.y.resize(ny);
        Eigen::VectorXd g;
        problem->constraints(x0, g);
        it.y << x0, scaled.slacksFor(g);
        it.zL = Eigen::VectorXd::Zero(ny);
        it.zU = Eigen::VectorXd::Zero(ny);
        for (int i = 0; i < ny; ++i) {
            const double l = scaled.lower()[i], u = scaled.upper()[i];
            const bool lo = std::isfinite(l), up = std::isfinite(u);
            if (lo && up) it.y[i] = std::clamp(it.y[i], l + 0.1 * (u - l), u - 0.1 * (u - l));
            else if (lo) it.y[i] = std::max(it.y[i], l + 0.5);
            else if (up) it.y[i] = std::min(it.y[i], u - 0.5);
            if (lo) it.zL[i] = 0.3 + 0.01 * (i % 7);
            if (up) it.zU[i] = 0.2 + 0.01 * (i % 5);
            if (nearBounds && i % 3 == 0 && lo) {
                it.y[i] = l + 1e-6;
                it.zL[i] = 1.0;
            }
        }
        it.lambda = Eigen::VectorXd::LinSpaced(m, -1.5, 2.0);
        const double mu = nearBounds ? 1e-6 : 0.01;
        Eigen::VectorXd gradient, c, jac, hess;
        scaled.evaluateWithDerivatives(it.y, gradient, c, jac);
        scaled.hessian(it.y, it.lambda, hess);
        QVERIFY(kkt.factorise(it, jac, hess, mu));
        const InteriorPointStep sparse = kkt.step(it, mu, gradient, c);

        // The same system written out: W (both triangles, with the shift the inertia needed), A.
        Eigen::MatrixXd w = Eigen::MatrixXd::Zero(ny, ny), a = Eigen::MatrixXd::Zero(m, ny);
        const auto& hs = scaled.hessianStructure();
        for (size_t e = 0; e < hs.size(); ++e) {
            w(hs[e].row, hs[e].col) += hess[static_cast<Eigen::Index>(e)];
            if (hs[e].row != hs[e].col) w(hs[e].col, hs[e].row) += hess[static_cast<Eigen::Index>(e)];
        }
        w.diagonal().head(ny).array() += kkt.primalShift();
        const auto& js = scaled.jacobianStructure();
        for (size_t e = 0; e < js.size(); ++e) a(js[e].row, js[e].col) += jac[static_cast<Eigen::Index>(e)];
        DenseSystem system;
        const InteriorPointStep dense = denseStep(kkt, it, mu, w, a, gradient, c, system);
        // The step solves the full system to rounding (backward error), and agrees with the dense
        // long-double solution to 1e-10 relative where the system's conditioning lets any double
        // solve do so: near active bounds the condition number reaches 1e16, and the agreement is
        // then bounded by rounding times condition instead.
        const double backward = system.backwardError(sparse);
        const double agreement = std::max(1e-10, 1e-16 / system.reciprocalCondition);
        const auto detail = [&](const char* what, double error) {
            return qPrintable(QString("%1 differs by %2 (allowed %3); backward error %4, rcond %5")
                                  .arg(what).arg(error).arg(agreement).arg(backward).arg(system.reciprocalCondition));
        };
        QVERIFY2(backward <= 1e-16, detail("backward error", backward));
        QVERIFY2(relativeError(sparse.dy, dense.dy) <= agreement, detail("dy", relativeError(sparse.dy, dense.dy)));
        QVERIFY2(relativeError(sparse.dLambda, dense.dLambda) <= agreement, detail("dlambda", relativeError(sparse.dLambda, dense.dLambda)));
        QVERIFY2(relativeError(sparse.dzL, dense.dzL) <= agreement, detail("dzL", relativeError(sparse.dzL, dense.dzL)));
        QVERIFY2(relativeError(sparse.dzU, dense.dzU) <= agreement, detail("dzU", relativeError(sparse.dzU, dense.dzU)));
        QVERIFY(n < ny);  // the problems have inequality rows, so slacks
    }

    void itReachesIpoptsOptimumOnEveryRobot_data()
    {
        QTest::addColumn<QString>("name");
        QTest::addColumn<int>("intervals");
        QTest::addColumn<double>("objectiveTolerance");
        QTest::newRow("pkm-line N=10") << "pkm-line" << 10 << 1e-6;
        QTest::newRow("pkm-passage N=10") << "pkm-passage" << 10 << 1e-6;
        QTest::newRow("arm-circle N=10") << "arm-circle" << 10 << 1e-6;
        QTest::newRow("hexapod N=6") << "hexapod-lift-and-turn" << 6 << 1e-6;
        QTest::newRow("five-bar N=10") << "five-bar-pick" << 10 << 1e-6;
        // Rows that once needed the restoration phase, the deferred zero pivot or the watchdog. The
        // problems are not convex: at N = 30 the arm lands on another local optimum, 0.011 % above
        // Ipopt's, so these rows hold the 0.1 % instead.
        QTest::newRow("pkm-line N=30") << "pkm-line" << 30 << 1e-3;
        QTest::newRow("arm-circle N=30") << "arm-circle" << 30 << 1e-3;
        QTest::newRow("five-bar N=30") << "five-bar-pick" << 30 << 1e-3;
        // The long rows of docs/benchmarks.md (single runs there took 2091 and 153 iterations before the
        // filter reset and the upper-triangle storage, to Ipopt's 197 and 91).
        QTest::newRow("five-bar N=100") << "five-bar-pick" << 100 << 1e-3;
        QTest::newRow("hexapod N=30") << "hexapod-lift-and-turn" << 30 << 1e-3;
    }

    void itReachesIpoptsOptimumOnEveryRobot()
    {
        QFETCH(QString, name);
        QFETCH(int, intervals);
        QFETCH(double, objectiveTolerance);
        const auto problem = builtInProblem(name.toStdString(), intervals);
        const PlanResult ref = solveWithIpopt(*problem);
        QVERIFY2(ref.usable(), ref.message.c_str());
        const PlanResult r = solveWithInteriorPoint(*problem);
        QVERIFY2(r.status == PlanStatus::Optimal, qPrintable(QString::fromStdString(toString(r.status) + ": " + r.message)));
        QVERIFY2(std::abs(r.objective - ref.objective) <= objectiveTolerance * std::abs(ref.objective),
                 qPrintable(QString("objective %1 vs Ipopt %2").arg(r.objective, 0, 'g', 12).arg(ref.objective, 0, 'g', 12)));
        QVERIFY(std::max(r.equalityViolation, r.inequalityViolation) <= 1e-6);
        QVERIFY2(r.iterations <= 2 * std::max(ref.iterations, 10),
                 qPrintable(QString("%1 iterations, Ipopt %2").arg(r.iterations).arg(ref.iterations)));
        // The multipliers are the problem's: grad f + J^T y + yz = 0 at the optimum.
        Eigen::VectorXd grad, jac;
        problem->objectiveGradient(r.z, grad);
        problem->jacobianValues(r.z, jac);
        Eigen::VectorXd stationarity = grad + r.boundMultipliers;
        const auto& js = problem->jacobianStructure();
        for (size_t e = 0; e < js.size(); ++e)
            stationarity[js[e].col] += jac[static_cast<Eigen::Index>(e)] * r.constraintMultipliers[js[e].row];
        QVERIFY2(stationarity.lpNorm<Eigen::Infinity>() <= 1e-5 * std::max(1.0, grad.lpNorm<Eigen::Infinity>()),
                 qPrintable(QString("stationarity %1").arg(stationarity.lpNorm<Eigen::Infinity>())));
        // Repeats are bit-identical.
        const PlanResult again = solveWithInteriorPoint(*problem);
        QVERIFY(again.z == r.z);
        QCOMPARE(again.iterations, r.iterations);
    }

    void thePapersTypeTwoConditionFactorisesAtEveryN_data()
    {
        QTest::addColumn<int>("intervals");
        QTest::newRow("N=30") << 30;
        QTest::newRow("N=50") << 50;
    }

    void thePapersTypeTwoConditionFactorisesAtEveryN()
    {
        // The leg-vertical row's Jacobian loses rank where the leg stands vertical: the dual shift
        // comes on, and its -dc pivots were once counted as zero against an active bound's 1e13 barrier
        // term, so no primal shift gave an accepted factorisation ("failed" at iteration 3).
        QFETCH(int, intervals);
        const auto problem = builtInProblem("pkm-line", intervals, {{"type2-condition", "leg-vertical"}});
        const PlanResult ref = solveWithIpopt(*problem);
        QVERIFY2(ref.usable(), ref.message.c_str());
        const PlanResult r = solveWithInteriorPoint(*problem);
        QVERIFY2(r.status == PlanStatus::Optimal, qPrintable(QString::fromStdString(toString(r.status) + ": " + r.message)));
        QVERIFY2(std::abs(r.objective - ref.objective) <= 1e-3 * std::abs(ref.objective),
                 qPrintable(QString("objective %1 vs Ipopt %2").arg(r.objective, 0, 'g', 12).arg(ref.objective, 0, 'g', 12)));
        QVERIFY(std::max(r.equalityViolation, r.inequalityViolation) <= 1e-6);
    }

    void aProblemNoForceCanCarryIsReportedInfeasibleAsIpoptReportsIt()
    {
        // 40 kg on the PKM's end effector: its force limits cannot hold it. The restoration ends at a
        // local minimum of the violation; that is "infeasible", not a failure of the solver.
        const auto problem = builtInProblem("pkm-line", 30, {{"ee-mass", "40"}});
        const PlanResult ref = solveWithIpopt(*problem);
        QVERIFY2(ref.status == PlanStatus::Infeasible, ref.message.c_str());
        const PlanResult r = solveWithInteriorPoint(*problem);
        QVERIFY2(r.status == PlanStatus::Infeasible, qPrintable(QString::fromStdString(toString(r.status) + ": " + r.message)));
        QVERIFY2(QString::fromStdString(r.message).contains("impossible to meet"), r.message.c_str());
        QVERIFY(std::max(r.equalityViolation, r.inequalityViolation) > 1e-3);
    }

    void ipoptsFailureReportsTheObjectiveOfThePointItReturnsAndSaysWhy()
    {
        // Stopped at iteration 0, Ipopt's own objective is 0 (it had none): the plan's table showed
        // "objective 0" beside an infinite cost, and "return code 11" alone.
        const PlanResult r = solveWithIpopt(OverflowingCost());
        QVERIFY2(r.status == PlanStatus::Failed, toString(r.status).c_str());
        QVERIFY2(std::isinf(r.objective), qPrintable(QString::number(r.objective)));
        QVERIFY2(QString::fromStdString(r.message).contains("not finite (inf or NaN) (return code 11)"), r.message.c_str());
    }

    void theFilterAcceptsTiesAndKeepsOnlyItsFront()
    {
        // Ipopt's FilterEntry::Acceptable: a trial no larger than an entry in theta or in phi passes it,
        // ties included; refused only when larger in both.
        InteriorPointFilter filter;
        filter.add(1.0, 1.0);
        QVERIFY(filter.accepts(1.0, 5.0));  // the entry's theta, a larger phi
        QVERIFY(filter.accepts(5.0, 1.0));  // the entry's phi, a larger theta
        QVERIFY(filter.accepts(1.0, 1.0));
        QVERIFY(!filter.accepts(1.0 + 1e-12, 1.0 + 1e-12));
        // Entries a new one dominates go; what they refused, it refuses.
        filter.add(2.0, 0.5);
        QCOMPARE(filter.size(), 2);
        filter.add(0.5, 0.5);  // dominates both
        QCOMPARE(filter.size(), 1);
        QVERIFY(!filter.accepts(1.5, 2.0) && !filter.accepts(3.0, 0.75));
        QVERIFY(filter.accepts(0.5, 9.0) && filter.accepts(9.0, 0.5));
    }

    void theFilterIsClearedWhenItAloneRefusedTheLastTrialOfFiveLineSearches()
    {
        InteriorPointFilter filter;
        filter.add(1.0, 1.0);
        QVERIFY(!filter.accepts(1.5, 2.0));
        QVERIFY(filter.accepts(0.5, 2.0));
        QVERIFY(filter.accepts(2.0, 0.5));
        // Four line searches whose last refusal was the filter's, then one refused for too little
        // decrease: the count starts again.
        for (int search = 0; search < 4; ++search) {
            filter.refusedByFilter();
            filter.accepted();
        }
        filter.refusedByFilter();
        filter.refusedForDecrease();  // the last refusal is what counts
        filter.accepted();
        for (int search = 0; search < 4; ++search) {
            filter.refusedByFilter();
            filter.accepted();
        }
        QCOMPARE(filter.size(), 1);
        QCOMPARE(filter.resets(), 0);
        // The fifth in a row clears it.
        filter.refusedByFilter();
        filter.accepted();
        QCOMPARE(filter.size(), 0);
        QCOMPARE(filter.resets(), 1);
        QVERIFY(filter.accepts(1.5, 2.0));
        // A search accepted at its first trial counts as no filter refusal.
        filter.add(1.0, 1.0);
        for (int search = 0; search < 4; ++search) {
            filter.refusedByFilter();
            filter.accepted();
        }
        filter.accepted();
        filter.refusedByFilter();
        filter.accepted();
        QCOMPARE(filter.size(), 1);
        // A new barrier parameter empties it and restarts the count (one so far, four with these three:
        // without the restart the next would clear it).
        for (int search = 0; search < 3; ++search) {
            filter.refusedByFilter();
            filter.accepted();
        }
        filter.clear();
        filter.add(1.0, 1.0);
        filter.refusedByFilter();
        filter.accepted();
        QCOMPARE(filter.size(), 1);
        QCOMPARE(filter.resets(), 1);
        // At most kMaxResets clears a solve.
        for (int round = 0; round < 2 * InteriorPointFilter::kMaxResets; ++round) {
            filter.add(1.0, 1.0);
            for (int search = 0; search < InteriorPointFilter::kResetTrigger; ++search) {
                filter.refusedByFilter();
                filter.accepted();
            }
        }
        QCOMPARE(filter.resets(), InteriorPointFilter::kMaxResets);
        QVERIFY(filter.size() > 0);
    }

    void theSolverClearsAFilterThatBlocksItsLineSearches()
    {
        // On seed001-line (N = 10, 30) and the hexapod (N = 30) the filter alone refuses the last trial of
        // five line searches in a row, and the solve says it cleared it (the hexapod took 153 iterations
        // before the heuristic, 99 with it).
        for (const auto& [name, n] : {std::pair{"pkm-line", 10}, std::pair{"pkm-line", 30}, std::pair{"hexapod-lift-and-turn", 30}}) {
            const PlanResult r = solveWithInteriorPoint(*builtInProblem(name, n));
            QVERIFY2(r.status == PlanStatus::Optimal, r.message.c_str());
            QVERIFY2(QString::fromStdString(r.message).contains("filter reset"), r.message.c_str());
        }
    }

    void aWarmStartFromTheOptimumFinishesQuickly()
    {
        const auto problem = builtInProblem("pkm-line", 10);
        const PlanResult cold = solveWithInteriorPoint(*problem);
        QVERIFY(cold.usable());
        InteriorPointOptions o;
        o.start = cold.z;
        const PlanResult warm = solveWithInteriorPoint(*problem, o);
        QVERIFY(warm.usable());
        QVERIFY(std::abs(warm.objective - cold.objective) <= 1e-6 * std::abs(cold.objective));
        o.start = Eigen::VectorXd::Zero(3);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, solveWithInteriorPoint(*problem, o));
    }

    void progressIsReportedAndCancellingStops()
    {
        const auto problem = builtInProblem("pkm-line", 10);
        CancelToken cancel;
        InteriorPointOptions o;
        int calls = 0;
        o.progress = [&](const PlanProgress& p) {
            QVERIFY(p.solver == PlanProgress::Solver::InteriorPoint);
            QVERIFY(p.iterate && p.iterate->size() == problem->variableCount());
            if (++calls == 3) cancel.cancel();
        };
        o.cancel = &cancel;
        const PlanResult r = solveWithInteriorPoint(*problem, o);
        QVERIFY2(r.status == PlanStatus::Cancelled, r.message.c_str());
        QCOMPARE(calls, 3);
        QCOMPARE(r.z.size(), problem->variableCount());
    }

    void badOptionsAreRefusedByName()
    {
        const auto problem = builtInProblem("pkm-line", 4);
        InteriorPointOptions o;
        o.tolerance = 0;
        try {
            solveWithInteriorPoint(*problem, o);
            QFAIL("accepted tolerance 0");
        } catch (const std::invalid_argument& e) {
            QVERIFY(std::string(e.what()).find("interior_point.tolerance") != std::string::npos);
        }
    }
};

QTEST_GUILESS_MAIN(TestInteriorPoint)
#include "test_interior_point.moc"
