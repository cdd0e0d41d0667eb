// The augmented Lagrangian and its L-BFGS inner loop: L-BFGS on Rosenbrock, AL on a small problem
// with a known optimum, the decoupled model's gradient pull-back against finite differences, and
// AL against Ipopt on seed 001's line.
#include "planning/AugmentedLagrangian.h"
#include "planning/IpoptSolver.h"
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
        s.passages = {{{0.0, -1.3}, 1e-2, 3}};
        const PkmTimeEnergyProblem p(PlanarPkm::seed001(), s);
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

    void matchesIpoptOnTheSeedLine()
    {
        TimeEnergySettings s;
        s.intervals = 10;
        const PkmTimeEnergyProblem p(PlanarPkm::seed001(), s);
        const PlanResult ref = solveWithIpopt(p);
        QVERIFY(ref.status == PlanStatus::Optimal);
        AugmentedLagrangianOptions o;
        o.describe = [&](const Eigen::VectorXd& z, OuterIterationRecord& rec) {
            rec.travelTime = p.travelTime(z);
            rec.energy = p.energy(z);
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
