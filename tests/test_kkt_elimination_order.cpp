// The interior point's elimination order (planning/KktEliminationOrder.h): its stability rules by hand
// and on every robot's KKT system, and its fill against the natural order (each row after its last variable).

#include "BuiltInProblems.h"
#include "planning/InteriorPointKkt.h"
#include "planning/InteriorPointProblem.h"
#include "planning/KktEliminationOrder.h"
#include "planning/TimeEnergyProblem.h"

#include <QtTest>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>

using namespace variplan;

namespace {
const auto idx = [](int i) { return static_cast<size_t>(i); };

/// The off-diagonal nonzeros of L when the KKT graph is eliminated in `position`'s order (symbolic:
/// each eliminated unknown's later neighbours become a clique).
long factorNonzeros(int ny, int m, const std::vector<JacobianEntry>& jacobian, const std::vector<JacobianEntry>& hessian,
                    const std::vector<int>& position)
{
    const int n = ny + m;
    std::vector<std::set<int>> later(idx(n));  // neighbours, as elimination positions
    std::vector<int> unknownAt(idx(n));
    for (int u = 0; u < n; ++u) unknownAt[idx(position[idx(u)])] = u;
    const auto link = [&](int a, int b) {
        const int pa = position[idx(a)], pb = position[idx(b)];
        if (pa != pb) later[idx(std::min(pa, pb))].insert(std::max(pa, pb));
    };
    for (const JacobianEntry& e : hessian) link(e.row, e.col);
    for (const JacobianEntry& e : jacobian) link(ny + e.row, e.col);
    long nonzeros = 0;
    for (int p = 0; p < n; ++p) {
        const std::set<int>& column = later[idx(p)];
        nonzeros += static_cast<long>(column.size());
        if (column.empty()) continue;
        // The fill lands in the column of the first later neighbour (the elimination tree's parent).
        const int parent = *column.begin();
        for (int q : column)
            if (q != parent) later[idx(parent)].insert(q);
    }
    return nonzeros;
}

/// The natural order (variables in their own order, each row right after its last variable): the
/// yardstick for the fill.
std::vector<int> naturalOrder(int ny, int m, const std::vector<JacobianEntry>& jacobian)
{
    std::vector<int> last(idx(m), -1);
    for (const JacobianEntry& e : jacobian) last[idx(e.row)] = std::max(last[idx(e.row)], e.col);
    std::vector<std::vector<int>> rowsAfter(idx(ny));
    for (int r = 0; r < m; ++r) rowsAfter[idx(std::max(0, last[idx(r)]))].push_back(r);
    std::vector<int> position(idx(ny + m));
    int next = 0;
    for (int col = 0; col < ny; ++col) {
        position[idx(col)] = next++;
        for (int r : rowsAfter[idx(col)]) position[idx(ny + r)] = next++;
    }
    return position;
}
}  // namespace

class TestKktEliminationOrder : public QObject {
    Q_OBJECT

private slots:
    void aRowFollowsItsVariablesAndASlackNeedNotWait()
    {
        // y = (x0, x1, s): row 0 is x0 + x1 = 1, row 1 is x1 - s = 0 (s its slack); x0 and x1 coupled in
        // the Hessian. Minimum degree alone would take row 1's slack and then the row (one neighbour
        // left); the row must wait for x1.
        const std::vector<JacobianEntry> jacobian{{0, 0}, {0, 1}, {1, 1}, {1, 2}};
        const std::vector<JacobianEntry> hessian{{0, 0}, {1, 0}, {1, 1}};
        const std::vector<int> position = kktEliminationOrder(3, 2, jacobian, hessian, {true, true, true}, {true, true, true, true});
        std::vector<int> sorted = position;
        std::sort(sorted.begin(), sorted.end());
        QCOMPARE(sorted, (std::vector<int>{0, 1, 2, 3, 4}));
        QCOMPARE(position[2], 0);            // the slack first: one neighbour
        QVERIFY(position[3] > position[0]);  // row 0 after x0 and x1
        QVERIFY(position[3] > position[1]);
        QVERIFY(position[4] > position[1]);  // row 1 after x1, though its slack went long before
    }

    void aVariableWithoutDiagonalWaitsForARowThatHoldsIt()
    {
        // x1 has no bound and no Hessian diagonal: it is fixed by row 1 (x1 - x0 = 0) alone. Row 0
        // lists it in its pattern with a zero value (a holding force's derivative along the velocity at
        // rest): eliminating row 0 gives x1 nothing, so x1 must wait for row 1.
        const std::vector<JacobianEntry> jacobian{{0, 0}, {0, 1}, {1, 0}, {1, 1}};
        const std::vector<JacobianEntry> hessian{{0, 0}};
        const std::vector<int> position = kktEliminationOrder(2, 2, jacobian, hessian, {true, false}, {true, false, true, true});
        QCOMPARE(position[0], 0);
        QVERIFY(position[1] > position[3]);  // after row 1
        // Had row 0's coefficient counted, x1 could have gone right after row 0, its pivot an exact zero.
        const std::vector<int> trusting = kktEliminationOrder(2, 2, jacobian, hessian, {true, false}, {true, true, true, true});
        QVERIFY(trusting[1] < trusting[3]);
    }

    void everyRobotsSystemFollowsTheRulesWithLessFill_data()
    {
        QTest::addColumn<QString>("name");
        for (const char* name : {"pkm-line", "pkm-passage", "arm-circle", "hexapod-lift-and-turn", "five-bar-pick"})
            QTest::newRow(name) << QString(name);
    }

    void everyRobotsSystemFollowsTheRulesWithLessFill()
    {
        QFETCH(QString, name);
        const auto problem = builtInProblem(name.toStdString(), 10);
        const Eigen::VectorXd x0 = problem->initialPoint();
        const InteriorPointProblem scaled(*problem, x0);
        const int ny = scaled.primalCount(), m = scaled.rowCount();
        const auto& jacobian = scaled.jacobianStructure();
        const auto& hessian = scaled.hessianStructure();
        InteriorPointIterate it;
        it.y.resize(ny);
        Eigen::VectorXd g;
        problem->constraints(x0, g);
        it.y << x0, scaled.slacksFor(g);
        for (int i = 0; i < ny; ++i) {
            const double l = scaled.lower()[i], u = scaled.upper()[i];
            if (std::isfinite(l) && std::isfinite(u)) it.y[i] = std::clamp(it.y[i], l + 0.1 * (u - l), u - 0.1 * (u - l));
            else if (std::isfinite(l)) it.y[i] = std::max(it.y[i], l + 0.5);
            else if (std::isfinite(u)) it.y[i] = std::min(it.y[i], u - 0.5);
        }
        it.zL = Eigen::VectorXd::Constant(ny, 0.5);
        it.zU = Eigen::VectorXd::Constant(ny, 0.5);
        it.lambda = Eigen::VectorXd::Zero(m);
        Eigen::VectorXd gradient, c, jac, hess;
        scaled.evaluateWithDerivatives(it.y, gradient, c, jac);
        scaled.hessian(it.y, it.lambda, hess);

        std::vector<bool> ownDiagonal(idx(ny)), nonzero(jacobian.size());
        for (int i = 0; i < ny; ++i) ownDiagonal[idx(i)] = std::isfinite(scaled.lower()[i]) || std::isfinite(scaled.upper()[i]);
        for (size_t e = 0; e < hessian.size(); ++e)
            if (hessian[e].row == hessian[e].col && hess[static_cast<Eigen::Index>(e)] != 0.0) ownDiagonal[idx(hessian[e].row)] = true;
        for (size_t e = 0; e < jacobian.size(); ++e) nonzero[e] = jac[static_cast<Eigen::Index>(e)] != 0.0;
        const std::vector<int> position = kktEliminationOrder(ny, m, jacobian, hessian, ownDiagonal, nonzero);
        const std::vector<int> again = kktEliminationOrder(ny, m, jacobian, hessian, ownDiagonal, nonzero);
        QCOMPARE(position, again);
        std::vector<int> sorted = position;
        std::sort(sorted.begin(), sorted.end());
        std::vector<int> expected(idx(ny + m));
        std::iota(expected.begin(), expected.end(), 0);
        QCOMPARE(sorted, expected);

        // The rules: every row after each variable of it that has a diagonal of its own and is no
        // slack; every variable without one after some row holding a nonzero coefficient of it.
        std::vector<int> rowsOfColumn(idx(ny), 0);
        std::vector<bool> inHessian(idx(ny), false);
        for (const JacobianEntry& e : jacobian) rowsOfColumn[idx(e.col)]++;
        for (const JacobianEntry& e : hessian) inHessian[idx(e.row)] = inHessian[idx(e.col)] = true;
        std::vector<bool> heldAfterARow(idx(ny), false);
        int waiting = 0;
        for (size_t e = 0; e < jacobian.size(); ++e) {
            const int col = jacobian[e].col, row = ny + jacobian[e].row;
            const bool slack = rowsOfColumn[idx(col)] == 1 && !inHessian[idx(col)];
            if (ownDiagonal[idx(col)] && !slack)
                QVERIFY2(position[idx(row)] > position[idx(col)], qPrintable(QString("row %1 before variable %2").arg(row - ny).arg(col)));
            if (!ownDiagonal[idx(col)] && nonzero[e] && position[idx(row)] < position[idx(col)]) heldAfterARow[idx(col)] = true;
        }
        for (int i = 0; i < ny; ++i)
            if (!ownDiagonal[idx(i)] && rowsOfColumn[idx(i)] > 0) {
                ++waiting;
                QVERIFY2(heldAfterARow[idx(i)], qPrintable(QString("variable %1 before every row holding it").arg(i)));
            }
        QVERIFY(waiting > 0);  // the last velocity, at least

        // Less fill than the natural order, and a factorisation with the right inertia and no
        // zero pivot at the start (a zero pivot would bring in the dual shift for the whole solve).
        const long fill = factorNonzeros(ny, m, jacobian, hessian, position);
        const long naturalFill = factorNonzeros(ny, m, jacobian, hessian, naturalOrder(ny, m, jacobian));
        qInfo("%s N = 10: L has %ld off-diagonal nonzeros, %ld in the natural order", qPrintable(name), fill, naturalFill);
        QVERIFY(fill < naturalFill);
        InteriorPointKkt kkt(ny, m, jacobian, hessian, scaled.lower(), scaled.upper());
        QVERIFY(kkt.factorise(it, jac, hess, 0.1));
        QVERIFY(kkt.dualShift() == 0.0);
    }
};

QTEST_GUILESS_MAIN(TestKktEliminationOrder)
#include "test_kkt_elimination_order.moc"
