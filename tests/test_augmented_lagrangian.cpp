// The augmented Lagrangian and its inner loops (stagewise Newton / DDP, L-BFGS): L-BFGS on Rosenbrock, DDP on a
// separable quadratic, DDP-AL against Ipopt (line, passage) and repeatable, AL on a small problem
// with a known optimum, the decoupled model's gradient pull-back and the DDP's stage expansion against finite
// differences, the merit alone against the full evaluation, one DDP step against the dense Newton
// step near the optimum, and
// AL against Ipopt on seed 001's line, and the Newton preconditioner (restricted solves, modified
// eigenvalues, sparse = dense) with every preconditioner reaching the same optimum.
#include "planning/AugmentedLagrangian.h"
#include "planning/AugmentedLagrangianSubproblem.h"
#include "planning/IpoptSolver.h"
#include "planning/LagrangianModel.h"
#include "planning/NewtonPreconditioner.h"
#include "planning/Seed001Scenarios.h"
#include "planning/StagewiseNewton.h"
#include "planning/TimeEnergyProblem.h"

#include <QtTest>

using namespace variplan;

namespace {
/// min (x0 - 1)^2 + (x1 - 2)^2  s.t.  x0 + x1 = 2,  x0 - x1 <= -1.5 (hence x1 - x0 >= 1.5), 0 <= x.
/// Optimum: x = (0.25, 1.75), objective 0.625.
class SmallQp final : public NlpProblem {
public:
    int variableCount() const override { return 2; }
    int constraintCount() const override { return 2; }
    void variableBounds(Eigen::VectorXd& l, Eigen::VectorXd& u) const override
    {
        l = Eigen::Vector2d::Zero();
        u = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
    }
    void constraintBounds(Eigen::VectorXd& l, Eigen::VectorXd& u) const override
    {
        l = Eigen::Vector2d(2.0, -std::numeric_limits<double>::infinity());
        u = Eigen::Vector2d(2.0, -1.5);
    }
    Eigen::VectorXd initialPoint() const override { return Eigen::Vector2d(3.0, 0.5); }
    double objective(const Eigen::VectorXd& z) const override { return (z[0] - 1) * (z[0] - 1) + (z[1] - 2) * (z[1] - 2); }
    void objectiveGradient(const Eigen::VectorXd& z, Eigen::VectorXd& g) const override
    {
        g = Eigen::Vector2d(2 * (z[0] - 1), 2 * (z[1] - 2));
    }
    void constraints(const Eigen::VectorXd& z, Eigen::VectorXd& c) const override
    {
        c = Eigen::Vector2d(z[0] + z[1], z[0] - z[1]);
    }
    const std::vector<JacobianEntry>& jacobianStructure() const override { return structure_; }
    void jacobianValues(const Eigen::VectorXd&, Eigen::VectorXd& v) const override { v = Eigen::Vector4d(1, 1, 1, -1); }

private:
    std::vector<JacobianEntry> structure_{{0, 0}, {0, 1}, {1, 0}, {1, 1}};
};
}  // namespace

class TestAugmentedLagrangian : public QObject {
    Q_OBJECT
private slots:
    void lbfgsMinimisesRosenbrock()
    {
        Eigen::VectorXd x = Eigen::Vector2d(-1.2, 1.0);
        LbfgsOptions o;
        o.gradientTolerance = 1e-9;
        const LbfgsResult r = minimizeLbfgs(
            [](const Eigen::VectorXd& v, Eigen::VectorXd& g) {
                const double a = 1 - v[0], b = v[1] - v[0] * v[0];
                g = Eigen::Vector2d(-2 * a - 400 * v[0] * b, 200 * b);
                return a * a + 100 * b * b;
            },
            x, o);
        QVERIFY(r.converged);
        QVERIFY((x - Eigen::Vector2d(1, 1)).norm() < 1e-7);
        QVERIFY(r.iterations < 100);
    }

    void lbfgsStopsWhenProgressStalls()
    {
        // exp(-x) has no minimiser: with an unreachable gradient tolerance the value shrinks
        // towards 0 for ever, so the stall test (less than 1e-7 gained over 10 iterations) must
        // end the run.
        auto f = [](const Eigen::VectorXd& v, Eigen::VectorXd& g) {
            g = Eigen::VectorXd::Constant(1, -std::exp(-v[0]));
            return std::exp(-v[0]);
        };
        LbfgsOptions o;
        o.gradientTolerance = 0.0;
        o.maxIterations = 100000;
        o.stallWindow = 10;
        o.stallTolerance = 1e-7;
        Eigen::VectorXd x = Eigen::VectorXd::Zero(1);
        const LbfgsResult r = minimizeLbfgs(f, x, o);
        QVERIFY2(r.stalled, qPrintable(QString("it %1 f %2 conv %3 ls %4").arg(r.iterations).arg(r.value).arg(r.converged).arg(r.lineSearchFailed)));
        QVERIFY(!r.converged);
        QVERIFY2(r.iterations < 1000, qPrintable(QString::number(r.iterations)));
        QVERIFY(r.value < 1e-6);
    }

    void newtonPreconditionerSolvesOnTheFreeVariables()
    {
        // A random SPD matrix: apply() must equal H_FF^-1 q_F on the free set, dense and sparse.
        Eigen::MatrixXd a = Eigen::MatrixXd::Random(8, 8);
        const Eigen::MatrixXd h = a * a.transpose() + 0.5 * Eigen::MatrixXd::Identity(8, 8);
        const Eigen::VectorXd q = Eigen::VectorXd::LinSpaced(8, -1.0, 2.0);
        std::vector<bool> free(8, true);
        free[2] = free[5] = false;
        std::vector<int> idx;
        for (int i = 0; i < 8; ++i)
            if (free[static_cast<std::size_t>(i)]) idx.push_back(i);
        Eigen::MatrixXd hff(6, 6);
        Eigen::VectorXd qf(6);
        for (int i = 0; i < 6; ++i) {
            qf[i] = q[idx[static_cast<std::size_t>(i)]];
            for (int j = 0; j < 6; ++j) hff(i, j) = h(idx[static_cast<std::size_t>(i)], idx[static_cast<std::size_t>(j)]);
        }
        const Eigen::VectorXd expected = hff.ldlt().solve(qf);
        NewtonPreconditioner dense, sparse;
        QVERIFY(dense.setDense(h));
        QVERIFY(sparse.setSparse(h.sparseView()));
        for (NewtonPreconditioner* p : {&dense, &sparse}) {
            Eigen::VectorXd r;
            QVERIFY(p->apply(q, free, r));
            QCOMPARE(r[2], 0.0);
            QCOMPARE(r[5], 0.0);
            for (int i = 0; i < 6; ++i) QVERIFY(std::abs(r[idx[static_cast<std::size_t>(i)]] - expected[i]) < 1e-9 * (1 + expected.norm()));
        }
    }

    void newtonPreconditionerMakesAnIndefiniteMatrixDefinite()
    {
        // diag(4, -1, 1e-20): eigenvalues flipped and floored, so r = diag(1/4, 1, 1/(4e-10)) q
        // and q^T r > 0 for every q (a descent direction).
        const Eigen::Vector3d d(4.0, -1.0, 1e-20);
        NewtonPreconditioner p;
        QVERIFY(p.setDense(Eigen::MatrixXd(d.asDiagonal())));
        Eigen::VectorXd r;
        QVERIFY(p.apply(Eigen::Vector3d(1, 1, 1), {true, true, true}, r));
        QVERIFY(std::abs(r[0] - 0.25) < 1e-12);
        QVERIFY(std::abs(r[1] - 1.0) < 1e-12);
        QVERIFY(std::abs(r[2] - 1.0 / 4e-10) < 1e-3 / 4e-10);
        // A sparse indefinite matrix gets a positive shift instead.
        NewtonPreconditioner s;
        QVERIFY(s.setSparse(Eigen::MatrixXd(Eigen::Vector3d(4.0, -1e-9, 1.0).asDiagonal()).sparseView()));
        QVERIFY(s.apply(Eigen::Vector3d(1, 1, 1), {true, true, true}, r));
        QVERIFY((r.array() > 0).all());
    }

    void lbfgsWithTheExactInverseHessianTakesOneStep()
    {
        // Quadratic 1/2 x^T A x - b^T x with A's inverse as H0: one Newton step to the minimiser;
        // the bound on x1 makes the step land on it, and the rest solve the restricted system.
        Eigen::Matrix3d amat;
        amat << 4, 1, 0, 1, 3, 1, 0, 1, 2;
        const Eigen::Vector3d b(1, -2, 3);
        auto f = [&](const Eigen::VectorXd& x, Eigen::VectorXd& g) {
            g = amat * x - b;
            return 0.5 * x.dot(amat * x) - b.dot(x);
        };
        NewtonPreconditioner pre;
        QVERIFY(pre.setDense(amat));
        LbfgsOptions o;
        o.gradientTolerance = 1e-10;
        o.initialInverseHessian = [&](const Eigen::VectorXd& q, const std::vector<bool>& free, Eigen::VectorXd& r) {
            return pre.apply(q, free, r);
        };
        Eigen::VectorXd x = Eigen::Vector3d::Zero();
        const LbfgsResult r = minimizeLbfgs(f, x, o);
        QVERIFY(r.converged);
        QCOMPARE(r.iterations, 1);
        QVERIFY((x - amat.ldlt().solve(b)).norm() < 1e-10);
        // Unconstrained minimiser has x1 = -5/3; with x1 >= -1 the optimum has x1 on its bound.
        o.gradientTolerance = 1e-8;  // f changes below its rounding long before 1e-10 here
        o.lower = Eigen::Vector3d(-10, -1, -10);
        o.upper = Eigen::Vector3d::Constant(10);
        x.setZero();
        const LbfgsResult rb = minimizeLbfgs(f, x, o);
        QVERIFY2(rb.converged, qPrintable(QString("it %1 ls %2 g %3 x %4 %5 %6").arg(rb.iterations).arg(rb.lineSearchFailed).arg(rb.gradientNorm).arg(x[0]).arg(x[1]).arg(x[2])));
        QCOMPARE(x[1], -1.0);
        // The restricted optimum: rows 0 and 2 of A x = b with x1 = -1.
        QVERIFY(std::abs(4 * x[0] + x[1] - 1) < 1e-8);
        QVERIFY(std::abs(x[1] + 2 * x[2] - 3) < 1e-8);
        // Measured 11: the secant pairs of the steps before x1 reached its bound linger (see Lbfgs.cpp).
        QVERIFY2(rb.iterations <= 15, qPrintable(QString::number(rb.iterations)));
    }

    void everyPreconditionerReachesTheSameOptimum()
    {
        TimeEnergySettings s;
        s.intervals = 10;
        const PlanarPkmTimeEnergyProblem p(PlanarPkm::seed001(), s);
        using P = AugmentedLagrangianOptions::Preconditioner;
        std::vector<double> objectives;
        for (P pre : {P::Newton, P::Diagonal}) {
            AugmentedLagrangianOptions o;
            o.innerSolver = AugmentedLagrangianOptions::InnerSolver::Lbfgs;  // the preconditioners are L-BFGS's
            o.preconditioner = pre;
            const PlanResult r = solveWithAugmentedLagrangian(p, o);
            QVERIFY2(r.status == PlanStatus::Optimal || r.status == PlanStatus::Acceptable, r.message.c_str());
            QVERIFY(r.equalityViolation <= 1e-6 && r.inequalityViolation <= 1e-6);
            objectives.push_back(r.objective);
        }
        QVERIFY2(std::abs(objectives[0] - objectives[1]) < 1e-4 * objectives[1],
                 qPrintable(QString("newton %1 diagonal %2").arg(objectives[0], 0, 'g', 10).arg(objectives[1], 0, 'g', 10)));
    }

    void augmentedLagrangianFindsTheKnownOptimum()
    {
        const SmallQp qp;
        AugmentedLagrangianOptions o;
        o.initialPenalty = 10.0;
        const PlanResult r = solveWithAugmentedLagrangian(qp, o);
        QVERIFY2(r.status == PlanStatus::Optimal, r.message.c_str());
        QVERIFY2((r.z - Eigen::Vector2d(0.25, 1.75)).norm() < 1e-5, qPrintable(QString("%1 %2").arg(r.z[0]).arg(r.z[1])));
        QVERIFY(std::abs(r.objective - 0.625) < 1e-5);
        QVERIFY(!r.history.empty());
        QCOMPARE(r.history.back().outer, r.iterations);
        const PlanResult ref = solveWithIpopt(qp);
        QVERIFY((ref.z - r.z).norm() < 1e-5);
    }

    void decoupledGradientPullBackMatchesFiniteDifferences()
    {
        TimeEnergySettings s;
        s.intervals = 6;
        s.passages = {{Eigen::Vector2d(0.0, -1.3), 1e-2, 3}};
        const PlanarPkmTimeEnergyProblem p(PlanarPkm::seed001(), s);
        Eigen::VectorXd u = p.initialControls();
        u += 0.01 * Eigen::VectorXd::LinSpaced(u.size(), -1, 1);
        const Eigen::VectorXd w = Eigen::VectorXd::LinSpaced(p.constraintCount(), 0.3, 1.7);
        auto total = [&](const Eigen::VectorXd& uu) {
            Eigen::VectorXd zz, g;
            p.expand(uu, zz);
            p.constraints(zz, g);
            return p.objective(zz) + w.dot(g);
        };
        Eigen::VectorXd z, gz, gu, jac;
        p.expand(u, z);
        // The expanded trajectory satisfies the recursion rows exactly.
        Eigen::VectorXd g;
        p.constraints(z, g);
        for (int i = 0; i < p.constraintCount(); ++i)
            if (p.isImplicitRow(i)) QVERIFY(std::abs(g[i]) < 1e-15);
        p.objectiveGradient(z, gz);
        p.jacobianValues(z, jac);
        const auto& st = p.jacobianStructure();
        for (std::size_t e = 0; e < st.size(); ++e) gz[st[e].col] += w[st[e].row] * jac[static_cast<Eigen::Index>(e)];
        p.pullBack(z, gz, gu);
        for (int i = 0; i < u.size(); ++i) {
            Eigen::VectorXd a = u, b = u;
            a[i] += 1e-6;
            b[i] -= 1e-6;
            const double fd = (total(a) - total(b)) / 2e-6;
            QVERIFY2(std::abs(fd - gu[i]) < 1e-5 * std::max(1.0, std::abs(fd)), qPrintable(QString("u[%1]: %2 vs %3").arg(i).arg(fd).arg(gu[i])));
        }
    }

    void stagewiseSolverTakesOneStepOnASeparableQuadratic()
    {
        // Merit sum 1/2 c_i (u_i - a_i)^2 with no state dependence: DDP is Newton here, so one
        // iteration lands on the bound-clamped minimiser, whatever the scales c_i (1e-4 .. 1e4).
        const int n = 4, d = 2, nu = d + 1;
        Eigen::VectorXd c(nu * n), a(nu * n);
        for (int i = 0; i < nu * n; ++i) {
            c[i] = std::pow(10.0, (i % 9) - 4);
            a[i] = 0.3 * (i % 5) - 0.5;
        }
        StagewiseModel m;
        m.intervals = n;
        m.dof = d;
        m.value = [&](const Eigen::VectorXd& u, Eigen::VectorXd& g) {
            g = c.cwiseProduct(u - a);
            return 0.5 * (u - a).dot(g);
        };
        m.expand = [&](const Eigen::VectorXd& u, StageExpansion& e) {
            e.x.assign(n + 1, Eigen::VectorXd::Zero(2 * d));
            e.g.assign(n, Eigen::VectorXd::Zero(3 * d + 1));
            e.H.assign(n, Eigen::MatrixXd::Zero(3 * d + 1, 3 * d + 1));
            for (int k = 0; k < n; ++k)
                for (int j = 0; j < nu; ++j) {
                    e.g[k][2 * d + j] = c[nu * k + j] * (u[nu * k + j] - a[nu * k + j]);
                    e.H[k](2 * d + j, 2 * d + j) = c[nu * k + j];
                }
            e.gN = Eigen::VectorXd::Zero(2 * d);
            e.HN = Eigen::MatrixXd::Zero(2 * d, 2 * d);
        };
        StagewiseOptions o;
        o.gradientTolerance = 1e-10;
        o.lower = Eigen::VectorXd::Constant(nu * n, -0.2);
        o.upper = Eigen::VectorXd::Constant(nu * n, 0.4);
        Eigen::VectorXd u = Eigen::VectorXd::Zero(nu * n);
        const LbfgsResult r = minimizeStagewise(m, u, o);
        QVERIFY(r.converged);
        QCOMPARE(r.iterations, 1);
        QCOMPARE(r.evaluations, 2);
        const Eigen::VectorXd expected = a.cwiseMax(o.lower).cwiseMin(o.upper);
        QVERIFY2((u - expected).cwiseAbs().maxCoeff() < 1e-9, qPrintable(QString("off by %1").arg((u - expected).cwiseAbs().maxCoeff())));
    }

    // The DDP's line-search trials take the merit without derivatives (LagrangianModel::meritOnly,
    // one force pass through TimeEnergyProblem::evaluate): it must be the merit of value() at any
    // point, active rows, bounds and multipliers included.
    void theMeritAloneIsTheMeritOfTheFullEvaluation()
    {
        PlanarPkmPlanningCase c = seed001Case("seed001-passage");
        c.settings.intervals = 12;
        const PlanarPkmTimeEnergyProblem problem(c.pkm, c.settings);
        const Eigen::VectorXd z0 = problem.initialPoint();
        Eigen::VectorXd values, reference;
        problem.constraints(z0, reference);
        QCOMPARE(problem.evaluate(z0, values), problem.objective(z0));
        QCOMPARE(values, reference);

        LagrangianModel model(problem, &problem);
        // Multipliers on every row and every bound (alternating signs: both sides of each).
        const Eigen::VectorXd rowMultipliers = Eigen::VectorXd::LinSpaced(problem.constraintCount(), -2.0, 2.0);
        const Eigen::VectorXd boundMultipliers = Eigen::VectorXd::LinSpaced(problem.variableCount(), -3.0, 3.0);
        model.setMultipliers(rowMultipliers, boundMultipliers);
        Eigen::VectorXd u = model.initialPoint(), grad;
        for (int step = 0; step < 3; ++step) {
            for (double rho : {10.0, 1e4}) {
                const double full = model.value(u, grad, rho), alone = model.meritOnly(u, rho);
                QVERIFY2(std::abs(full - alone) <= 1e-12 * std::max(1.0, std::abs(full)), qPrintable(QString("%1 vs %2").arg(full, 0, 'g', 17).arg(alone, 0, 'g', 17)));
            }
            model.updateMultipliers(u, 1e3);
            u += 0.01 * Eigen::VectorXd::LinSpaced(u.size(), -1.0, 1.0).cwiseProduct(u.cwiseAbs() + Eigen::VectorXd::Ones(u.size()));
        }
    }

    // The DDP's stage expansion (LagrangianModel::stageExpansion: the merit's gradient and dense
    // Hessian blocks per stage, the elapsed-time rows apart) against central differences of the
    // merit's gradient over z, on the passage case with multipliers on every row and bound.
    void theStageExpansionIsTheMeritsSecondOrderModel()
    {
        PlanarPkmPlanningCase c = seed001Case("seed001-passage");
        c.settings.intervals = 6;
        const PlanarPkmTimeEnergyProblem problem(c.pkm, c.settings);
        LagrangianModel model(problem, &problem);
        model.setMultipliers(Eigen::VectorXd::LinSpaced(problem.constraintCount(), -2.0, 2.0),
                             Eigen::VectorXd::LinSpaced(problem.variableCount(), -3.0, 3.0));
        const Eigen::VectorXd u = model.initialPoint();
        int compared = 0;
        // rho = 1: the state bounds' multipliers (3 at most) outweigh rho times the distance to the
        // bound, so the bound terms are active and curved; rho = 50: they are not.
        for (const double rho : {1.0, 50.0}) {
            StageExpansion e;
            model.stageExpansion(u, rho, e);
            const Eigen::VectorXd z = model.toFull(u);
            Eigen::VectorXd g0, gp, gm;
            model.valueFull(z, g0, rho);
            const int n = problem.stageCount(), d = problem.stageDof(), block = 3 * d + 1;
            for (int k = 0; k <= n; ++k) {
                const int size = k < n ? block : 2 * d, at = problem.stageOffset(k);
                const Eigen::MatrixXd& H = k < n ? e.H[static_cast<std::size_t>(k)] : e.HN;
                const Eigen::VectorXd& g = k < n ? e.g[static_cast<std::size_t>(k)] : e.gN;
                QVERIFY(e.x[static_cast<std::size_t>(k)] == z.segment(at, 2 * d));
                for (int j = 0; j < size; ++j) {
                    const bool jIsH = k < n && j == 3 * d;
                    // The elapsed-time rows (sum of h) come as terms of T: add them back.
                    QVERIFY2(std::abs(g[j] + (jIsH ? e.timeGradient : 0.0) - g0[at + j]) <= 1e-9 * std::max(1.0, std::abs(g0[at + j])),
                             qPrintable(QString("stage %1 entry %2: gradient %3 vs %4").arg(k).arg(j).arg(g[j]).arg(g0[at + j])));
                    // A step of 1e-4 balances rounding and truncation here (the blocks' entries reach 4e6;
                    // at 1e-6 rounding moved the small entries by 1e-3 of their value).
                    const double step = 1e-4 * std::max(1.0, std::abs(z[at + j]));
                    Eigen::VectorXd zp = z, zm = z;
                    zp[at + j] += step;
                    zm[at + j] -= step;
                    model.valueFull(zp, gp, rho);
                    model.valueFull(zm, gm, rho);
                    const Eigen::VectorXd column = (gp - gm) / (2 * step);
                    const double scale = std::max(1.0, column.segment(at, size).cwiseAbs().maxCoeff());
                    for (int i = 0; i < size; ++i) {
                        const bool iIsH = k < n && i == 3 * d;
                        const double expanded = H(i, j) + (iIsH && jIsH ? e.timeCurvature : 0.0);
                        QVERIFY2(std::abs(expanded - column[at + i]) <= 1e-5 * scale,
                                 qPrintable(QString("stage %1 (%2, %3): %4 vs %5").arg(k).arg(i).arg(j).arg(expanded).arg(column[at + i])));
                        ++compared;
                    }
                    // Every other term lies within a stage: nothing couples it to another stage but T.
                    for (int other = 0; other < z.size(); ++other) {
                        if (other >= at && other < at + size) continue;
                        const bool otherIsH = (other % block) == 3 * d && other < n * block;
                        const double expected = jIsH && otherIsH ? e.timeCurvature : 0.0;
                        QVERIFY2(std::abs(column[other] - expected) <= 1e-5 * scale,
                                 qPrintable(QString("stage %1 entry %2 couples to z[%3]: %4").arg(k).arg(j).arg(other).arg(column[other])));
                    }
                }
            }
        }
        QVERIFY(compared > 0);
    }

    // Issue 8's oracle test on the real problem: near the optimum of seed001-line (N = 8, no control
    // at a bound), one DDP iteration takes the step of the dense reduced Newton matrix (the L-BFGS
    // preconditioner's, exact when definite) to first order: their difference is of second order, so
    // it halves with the distance to the optimum (the DDP's rollout is the nonlinear closed loop,
    // not the linearised one), and the DDP step leaves a gradient ~1e-6 of the one it started from.
    void theDdpStepIsNewtonsStepOnTheControls()
    {
        PlanarPkmPlanningCase c = seed001Case("seed001-line");
        c.settings.intervals = 8;
        const PlanarPkmTimeEnergyProblem problem(c.pkm, c.settings);
        AugmentedLagrangianOptions o;
        o.continuationIntervals = 0;
        const PlanResult solved = solveWithAugmentedLagrangian(problem, o);
        QVERIFY(solved.status == PlanStatus::Optimal);
        LagrangianModel model(problem, &problem);
        model.setMultipliers(solved.constraintMultipliers, solved.boundMultipliers);
        const double rho = solved.finalPenalty;
        const Eigen::VectorXd optimum = problem.controlsOf(solved.z);
        Eigen::VectorXd lo, hi;
        model.solverBounds(lo, hi);
        for (Eigen::Index i = 0; i < optimum.size(); ++i) QVERIFY(optimum[i] > lo[i] && optimum[i] < hi[i]);
        StagewiseModel m;
        m.intervals = problem.stageCount();
        m.dof = problem.stageDof();
        m.value = [&](const Eigen::VectorXd& u, Eigen::VectorXd& g) { return model.value(u, g, rho); };
        m.merit = [&](const Eigen::VectorXd& u) { return model.meritOnly(u, rho); };
        m.expand = [&](const Eigen::VectorXd& u, StageExpansion& e) { model.stageExpansion(u, rho, e); };
        StagewiseOptions so;
        so.maxIterations = 1;
        so.gradientTolerance = 0.0;
        so.lower = lo;
        so.upper = hi;
        std::vector<double> differences;
        for (const double offset : {1e-5, 5e-6}) {
            Eigen::VectorXd start = optimum;  // the v_k moved, the h_k kept
            for (Eigen::Index i = 0; i < start.size(); ++i)
                if (i % 3 != 2) start[i] *= 1.0 + offset * static_cast<double>((i * 7) % 5 - 2) / 2.0;
            Eigen::VectorXd g, after;
            model.value(start, g, rho);
            NewtonPreconditioner newton;
            QVERIFY(model.factorizeNewton(start, rho, newton));
            Eigen::VectorXd solve;
            QVERIFY(newton.apply(g, std::vector<bool>(static_cast<std::size_t>(g.size()), true), solve));
            Eigen::VectorXd u = start;
            const LbfgsResult r = minimizeStagewise(m, u, so);
            QCOMPARE(r.iterations, 1);
            model.value(u, after, rho);
            QVERIFY2(after.norm() < 1e-4 * g.norm(), qPrintable(QString("%1 -> %2").arg(g.norm()).arg(after.norm())));
            differences.push_back((u - start + solve).norm() / solve.norm());
        }
        QVERIFY2(differences[0] < 0.2 && differences[1] < 0.6 * differences[0],
                 qPrintable(QString("relative differences %1, %2").arg(differences[0]).arg(differences[1])));
    }

    // Issue 23 item 3: the AL's inner problem for the interior point (AugmentedLagrangianSubproblem):
    // its merit's gradient, its kept rows' Jacobian and its Hessian (the problem's with the penalty's
    // multipliers, plus rho s^2 grad g grad g^T of each merit row) against central differences, on the
    // passage case (target and passage rows in the merit, with multipliers), at a point off the optimum.
    void theInteriorPointsInnerProblemHasExactDerivatives()
    {
        TimeEnergySettings s;
        s.intervals = 6;
        s.passages = {{Eigen::Vector2d(0.0, -1.4), 1e-3, -1}};
        const PlanarPkmTimeEnergyProblem problem(PlanarPkm::seed001(), s);
        const std::vector<bool> kept = AugmentedLagrangianSubproblem::keptRows(problem);
        Eigen::VectorXd gl, gu;
        problem.constraintBounds(gl, gu);
        int merit = 0;
        for (int r = 0; r < problem.constraintCount(); ++r) {
            QVERIFY(kept[static_cast<std::size_t>(r)] || gl[r] == gu[r]);  // inequality rows stay constraints
            merit += kept[static_cast<std::size_t>(r)] ? 0 : 1;
        }
        QVERIFY2(merit >= 2, qPrintable(QString::number(merit)));  // the target and the passage
        LagrangianModel model(problem, nullptr, &kept);
        Eigen::VectorXd y = Eigen::VectorXd::Zero(problem.constraintCount()), yz;
        for (int r = 0; r < y.size(); ++r) y[r] = kept[static_cast<std::size_t>(r)] ? 0.0 : 0.3 * std::sin(1.0 + r);
        model.setMultipliers(y, yz);
        AugmentedLagrangianSubproblem sub(problem, model, kept);
        sub.setPenalty(50.0);
        Eigen::VectorXd z = problem.initialPoint();
        for (Eigen::Index i = 0; i < z.size(); ++i) z[i] += 1e-2 * std::cos(0.7 * i);
        const GradientCheck g = checkGradients(sub, z);
        QVERIFY2(g.objectiveError < 1e-6 && g.jacobianError < 1e-6 && g.missingEntries == 0,
                 qPrintable(QString("%1 %2 %3").arg(g.objectiveError).arg(g.jacobianError).arg(g.missingEntries)));
        Eigen::VectorXd lambda(sub.constraintCount());
        for (Eigen::Index i = 0; i < lambda.size(); ++i) lambda[i] = 0.1 * std::cos(2.0 + i);
        const double h = checkHessian(sub, z, 0.7, lambda);
        QVERIFY2(h < 1e-5, qPrintable(QString::number(h)));
    }

    void stagewiseStepIsNewtonsThroughTheRecursion()
    {
        // A smooth merit over controls whose states follow the recursion, with a terminal target
        // and a time term, so that the costates are far from zero and the recursion's second
        // derivatives (h.w, h.v, h.h) count. With them the DDP step is Newton's on the controls:
        // from a point 1e-3 off the optimum one step takes the gradient from ~1 to ~its square
        // (a backward pass without them, iLQR, leaves an error of the order of the step).
        const int n = 6, nu = 2;
        const double targetQ = 0.8, targetT = 1.5;
        auto rollout = [&](const Eigen::VectorXd& u, std::vector<Eigen::Vector2d>& x) {
            x.assign(n + 1, Eigen::Vector2d::Zero());
            for (int k = 0; k < n; ++k) {
                const double v = u[nu * k], h = u[nu * k + 1];
                x[k + 1] = Eigen::Vector2d(x[k][0] + h * x[k][1] + 0.5 * h * h * v, x[k][1] + h * v);
            }
        };
        auto merit = [&](const Eigen::VectorXd& u) {
            std::vector<Eigen::Vector2d> x;
            rollout(u, x);
            double f = 0.0, t = 0.0;
            for (int k = 0; k < n; ++k) {
                const double v = u[nu * k], h = u[nu * k + 1];
                f += 0.05 * v * v + 0.1 * x[k][1] * x[k][1] + 5.0 * (h - 0.25) * (h - 0.25);
                t += h;
            }
            return f + 50.0 * std::pow(x[n][0] - targetQ, 2) + 50.0 * x[n][1] * x[n][1] + 2.0 * std::pow(t - targetT, 2);
        };
        auto gradient = [&](const Eigen::VectorXd& u) {
            Eigen::VectorXd g(u.size());
            for (int i = 0; i < u.size(); ++i) {  // central differences: ~1e-10 here
                Eigen::VectorXd a = u, b = u;
                a[i] += 1e-5;
                b[i] -= 1e-5;
                g[i] = (merit(a) - merit(b)) / 2e-5;
            }
            return g;
        };
        StagewiseModel m;
        m.intervals = n;
        m.dof = 1;
        m.value = [&](const Eigen::VectorXd& u, Eigen::VectorXd& g) {
            g = gradient(u);
            return merit(u);
        };
        m.expand = [&](const Eigen::VectorXd& u, StageExpansion& e) {
            std::vector<Eigen::Vector2d> x;
            rollout(u, x);
            e.x.assign(x.begin(), x.end());
            e.g.assign(n, Eigen::VectorXd::Zero(4));  // over (q, w, v, h)
            e.H.assign(n, Eigen::MatrixXd::Zero(4, 4));
            double t = 0.0;
            for (int k = 0; k < n; ++k) {
                e.g[k][1] = 0.2 * x[k][1];
                e.H[k](1, 1) = 0.2;
                e.g[k][2] = 0.1 * u[nu * k];
                e.H[k](2, 2) = 0.1;
                e.g[k][3] = 10.0 * (u[nu * k + 1] - 0.25);
                e.H[k](3, 3) = 10.0;
                t += u[nu * k + 1];
            }
            e.gN = Eigen::Vector2d(100.0 * (x[n][0] - targetQ), 100.0 * x[n][1]);
            e.HN = 100.0 * Eigen::Matrix2d::Identity();
            e.timeGradient = 4.0 * (t - targetT);
            e.timeCurvature = 4.0;
        };
        Eigen::VectorXd u(nu * n);
        for (int k = 0; k < n; ++k) u.segment(nu * k, 2) = Eigen::Vector2d(0.3, 0.25);
        StagewiseOptions o;
        o.gradientTolerance = 1e-7;
        const LbfgsResult solved = minimizeStagewise(m, u, o);
        QVERIFY2(solved.converged, qPrintable(QString("gradient %1 after %2 iterations").arg(solved.gradientNorm).arg(solved.iterations)));
        std::vector<Eigen::Vector2d> x;
        rollout(u, x);
        QVERIFY(std::abs(x[n][0] - targetQ) < 0.05);
        for (int i = 0; i < u.size(); ++i) u[i] += 1e-3 * std::sin(3.0 * i + 1);
        const double before = gradient(u).cwiseAbs().maxCoeff();
        StagewiseOptions one;
        one.maxIterations = 1;
        one.gradientTolerance = 0.0;
        const LbfgsResult step = minimizeStagewise(m, u, one);
        QCOMPARE(step.iterations, 1);
        QCOMPARE(step.evaluations, 2);  // the full step is accepted
        const double after = gradient(u).cwiseAbs().maxCoeff();
        QVERIFY2(before > 0.1 && after < 2e-3 * before, qPrintable(QString("%1 -> %2").arg(before).arg(after)));
    }

    void stagewiseInnerLoopMatchesIpopt_data()
    {
        QTest::addColumn<int>("intervals");
        QTest::addColumn<bool>("passage");
        QTest::addColumn<QString>("inner");
        for (const char* inner : {"ddp", "ipm"}) {
            QTest::addRow("line N=10, %s", inner) << 10 << false << QString(inner);
            QTest::addRow("line N=30, %s", inner) << 30 << false << QString(inner);
            QTest::addRow("passage N=15, %s", inner) << 15 << true << QString(inner);
        }
    }

    void stagewiseInnerLoopMatchesIpopt()
    {
        QFETCH(int, intervals);
        QFETCH(bool, passage);
        TimeEnergySettings s;
        s.intervals = intervals;
        if (passage) s.passages = {{Eigen::Vector2d(0.0, -1.4), 1e-3, -1}};
        const PlanarPkmTimeEnergyProblem p(PlanarPkm::seed001(), s);
        const PlanResult ref = solveWithIpopt(p);
        QVERIFY(ref.status == PlanStatus::Optimal);
        QFETCH(QString, inner);
        AugmentedLagrangianOptions o;
        QVERIFY(o.innerSolver == AugmentedLagrangianOptions::InnerSolver::InteriorPoint);  // the default
        o.innerSolver = innerSolverFromString(inner.toStdString());
        const PlanResult al = solveWithAugmentedLagrangian(p, o);
        QVERIFY2(al.method.find(inner == "ddp" ? "stagewise" : "interior-point inner loop") != std::string::npos, al.method.c_str());
        QVERIFY2(al.status == PlanStatus::Optimal || al.status == PlanStatus::Acceptable, al.message.c_str());
        QVERIFY(al.equalityViolation <= 1e-6 && al.inequalityViolation <= 1e-6);
        const double gap = (al.objective - ref.objective) / ref.objective;
        // The DDP within 1 %, the AL on the interior point within 0.1 % (the ensembles' criterion).
        QVERIFY2(std::abs(gap) < (inner == "ddp" ? 0.01 : 0.001),
                 qPrintable(QString("AL %1 vs Ipopt %2").arg(al.objective, 0, 'g', 10).arg(ref.objective, 0, 'g', 10)));
        // Deterministic: a second solve is bit-identical (checked on the smallest case: time).
        if (intervals == 10) {
            const PlanResult again = solveWithAugmentedLagrangian(p, o);
            QVERIFY(again.z == al.z);
            QCOMPARE(again.innerIterations, al.innerIterations);
        }
    }

    void lbfgsInnerLoopStaysSelectable()
    {
        TimeEnergySettings s;
        s.intervals = 10;
        const PlanarPkmTimeEnergyProblem p(PlanarPkm::seed001(), s);
        AugmentedLagrangianOptions o;
        o.innerSolver = AugmentedLagrangianOptions::InnerSolver::Lbfgs;
        const PlanResult lbfgs = solveWithAugmentedLagrangian(p, o);
        QVERIFY2(lbfgs.method.find("L-BFGS") != std::string::npos, lbfgs.method.c_str());
        const PlanResult ddp = solveWithAugmentedLagrangian(p, {});
        QVERIFY(std::abs(lbfgs.objective - ddp.objective) < 1e-4 * ddp.objective);
        QCOMPARE(toString(AugmentedLagrangianOptions::InnerSolver::Lbfgs), std::string("lbfgs"));
        QVERIFY(innerSolverFromString("ddp") == AugmentedLagrangianOptions::InnerSolver::Stagewise);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, innerSolverFromString("newton"));
    }

    void multipliersRoundTripThroughAWarmStart()
    {
        // The AL reports its multipliers in the problem's own terms; started again from its own
        // solution with them it is optimal at once (its inner loops have next to nothing to do).
        TimeEnergySettings s;
        s.intervals = 10;
        const PlanarPkmTimeEnergyProblem p(PlanarPkm::seed001(), s);
        const PlanResult first = solveWithAugmentedLagrangian(p, {});
        QCOMPARE(first.constraintMultipliers.size(), Eigen::Index(p.constraintCount()));
        QCOMPARE(first.boundMultipliers.size(), Eigen::Index(p.variableCount()));
        QVERIFY(first.finalPenalty > 0);
        // They are the KKT point's: grad f + J^T y + yz = 0 (the rows and bounds the interior point
        // kept carry its multipliers; the merit's rows the penalty's), to the tolerances' order.
        {
            Eigen::VectorXd grad, jac;
            p.objectiveGradient(first.z, grad);
            p.jacobianValues(first.z, jac);
            Eigen::VectorXd stationarity = grad + first.boundMultipliers;
            const auto& js = p.jacobianStructure();
            for (std::size_t e = 0; e < js.size(); ++e)
                stationarity[js[e].col] += first.constraintMultipliers[js[e].row] * jac[static_cast<Eigen::Index>(e)];
            const double relative = stationarity.cwiseAbs().maxCoeff() / grad.cwiseAbs().maxCoeff();
            QVERIFY2(relative < 1e-3, qPrintable(QString("stationarity %1").arg(relative)));
        }
        AugmentedLagrangianOptions o;
        o.start = first.z;
        o.startConstraintMultipliers = first.constraintMultipliers;
        o.startBoundMultipliers = first.boundMultipliers;
        const PlanResult again = solveWithAugmentedLagrangian(p, o);
        QVERIFY2(again.status == PlanStatus::Optimal, qPrintable(QString::fromStdString(again.message) + QString(" after %1 inner, %2 outer").arg(again.innerIterations).arg(again.iterations)));
        QVERIFY2(again.innerIterations * 10 < first.innerIterations,
                 qPrintable(QString("%1 vs %2 inner iterations").arg(again.innerIterations).arg(first.innerIterations)));
        QVERIFY(std::abs(again.objective - first.objective) <= 1e-6 * first.objective);
        o.startConstraintMultipliers = Eigen::VectorXd::Zero(3);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, solveWithAugmentedLagrangian(p, o));
    }

    void aTotalInnerBudgetBoundsTheWholeSolve()
    {
        // The outer cap times the inner one multiplies into hours at large N: the solve stops once
        // its inner iterations over all outer iterations reach the budget, and says so.
        TimeEnergySettings s;
        s.intervals = 10;
        const PlanarPkmTimeEnergyProblem p(PlanarPkm::seed001(), s);
        AugmentedLagrangianOptions o;
        QCOMPARE(o.resolvedTotalInnerIterations(), 20 * o.stagewiseMaxIterations);
        o.innerSolver = AugmentedLagrangianOptions::InnerSolver::Stagewise;
        const PlanResult free = solveWithAugmentedLagrangian(p, o);
        QVERIFY(free.innerIterations > 60);
        for (auto inner : {AugmentedLagrangianOptions::InnerSolver::InteriorPoint, AugmentedLagrangianOptions::InnerSolver::Stagewise,
                           AugmentedLagrangianOptions::InnerSolver::Lbfgs}) {
            o.innerSolver = inner;
            o.maxTotalInnerIterations = 30;
            const PlanResult r = solveWithAugmentedLagrangian(p, o);
            QVERIFY2(r.innerIterations <= 30, qPrintable(QString::number(r.innerIterations)));
            QCOMPARE(toString(r.status), toString(PlanStatus::MaxIterations));
            QVERIFY2(r.message.find("inner iteration budget (30 over the solve") != std::string::npos, r.message.c_str());
        }
        o.maxTotalInnerIterations = -1;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, o.validate());
    }

    void matchesIpoptOnTheSeedLine()
    {
        TimeEnergySettings s;
        s.intervals = 10;
        const PlanarPkmTimeEnergyProblem p(PlanarPkm::seed001(), s);
        const PlanResult ref = solveWithIpopt(p);
        QVERIFY(ref.status == PlanStatus::Optimal);
        AugmentedLagrangianOptions o;
        o.describe = [&](const Eigen::VectorXd& z, OuterIterationRecord& rec) {
            rec.travelTime = p.travelTime(z);
            rec.cost = p.cost(z);
        };
        const PlanResult al = solveWithAugmentedLagrangian(p, o);
        QVERIFY2(al.status == PlanStatus::Optimal || al.status == PlanStatus::Acceptable, al.message.c_str());
        QVERIFY(al.equalityViolation <= 1e-6 && al.inequalityViolation <= 1e-6);
        const double gap = (al.objective - ref.objective) / ref.objective;
        QVERIFY2(std::abs(gap) < 0.01, qPrintable(QString("AL %1 vs Ipopt %2").arg(al.objective).arg(ref.objective)));
        QVERIFY(al.history.size() >= 2);
        QVERIFY(al.history.back().travelTime > 0.5);
    }
};

QTEST_GUILESS_MAIN(TestAugmentedLagrangian)
#include "test_augmented_lagrangian.moc"
