// The interior point's LDL^T with its symbolic work done once (planning/FixedPatternLdlt.h): its
// factors and solves bit for bit Eigen's SimplicialLDLT's (the oracle) on random patterns and on every
// robot's KKT pattern, refactorised with new values, and a zero pivot reported.

#include "BuiltInProblems.h"
#include "planning/FixedPatternLdlt.h"
#include "planning/InteriorPointProblem.h"
#include "planning/KktEliminationOrder.h"

#include <Eigen/SparseCholesky>
#include <QtTest>
#include <cstring>
#include <random>

using namespace variplan;

namespace {
using EigenLdlt = Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Upper, Eigen::NaturalOrdering<int>>;

/// Bitwise equality (a difference in the last bit, or of a zero's sign, fails).
bool sameBits(const double* a, const double* b, Eigen::Index n)
{
    return std::memcmp(a, b, static_cast<size_t>(n) * sizeof(double)) == 0;
}

/// The upper triangle of a symmetric pattern (diagonal included) with fresh values: a quasi-definite
/// matrix (positive diagonal on the first `positive` unknowns, negative on the rest), so no pivot is zero.
Eigen::SparseMatrix<double> withValues(const std::vector<std::pair<int, int>>& offDiagonal, int size, int positive,
                                       std::mt19937& random)
{
    std::uniform_real_distribution<double> value(-1.0, 1.0);
    std::vector<Eigen::Triplet<double>> t;
    for (int i = 0; i < size; ++i) t.emplace_back(i, i, (i < positive ? 1.0 : -1.0) * (4.0 + value(random)));
    for (const auto& [r, c] : offDiagonal) t.emplace_back(std::min(r, c), std::max(r, c), value(random));
    Eigen::SparseMatrix<double> m(size, size);
    m.setFromTriplets(t.begin(), t.end());
    m.makeCompressed();
    return m;
}

/// Ours against Eigen's on `matrix`: D, L and the solution of a random right-hand side, bitwise.
void compareWithEigen(FixedPatternLdlt& ours, const Eigen::SparseMatrix<double>& matrix, std::mt19937& random)
{
    EigenLdlt eigen;
    eigen.compute(matrix);
    QCOMPARE(eigen.info(), Eigen::Success);
    QVERIFY(ours.factorise(matrix));
    QVERIFY(sameBits(ours.pivots().data(), eigen.vectorD().data(), matrix.rows()));
    const Eigen::SparseMatrix<double> oursL = ours.lowerFactor();
    Eigen::SparseMatrix<double> eigenL = eigen.matrixL();  // its unit diagonal made explicit: taken out
    eigenL.prune([](Eigen::Index row, Eigen::Index col, double) { return row != col; });
    QCOMPARE(oursL.nonZeros(), eigenL.nonZeros());
    QVERIFY(sameBits(oursL.valuePtr(), eigenL.valuePtr(), oursL.nonZeros()));
    QVERIFY(std::equal(oursL.innerIndexPtr(), oursL.innerIndexPtr() + oursL.nonZeros(), eigenL.innerIndexPtr()));
    std::uniform_real_distribution<double> value(-1.0, 1.0);
    Eigen::VectorXd b(matrix.rows());
    for (Eigen::Index i = 0; i < b.size(); ++i) b[i] = i % 7 == 3 ? 0.0 : value(random);  // some zeros: the skip
    const Eigen::VectorXd expected = eigen.solve(b);
    Eigen::VectorXd x = b;
    ours.solveInPlace(x);
    QVERIFY(sameBits(x.data(), expected.data(), x.size()));
    // And it solves the system (the oracle could share a mistake with it only by being wrong itself).
    const Eigen::VectorXd residual = matrix.selfadjointView<Eigen::Upper>() * x - b;
    QVERIFY(residual.lpNorm<Eigen::Infinity>() < 1e-10 * (1.0 + b.lpNorm<Eigen::Infinity>()));
}
}  // namespace

class TestFixedPatternLdlt : public QObject {
    Q_OBJECT

private slots:
    void itsFactorsAndSolvesAreEigensOnRandomPatterns()
    {
        std::mt19937 random(20261225);
        for (int trial = 0; trial < 40; ++trial) {
            const int size = 2 + trial * 3;
            std::uniform_int_distribution<int> at(0, size - 1);
            std::vector<std::pair<int, int>> offDiagonal;
            // Banded entries (a stage's neighbours) and a few far ones (the time state's coupling).
            for (int i = 1; i < size; ++i)
                if (at(random) % 3 != 0) offDiagonal.emplace_back(i - 1, i);
            for (int e = 0; e < size; ++e) {
                const int r = at(random), c = at(random);
                if (r != c) offDiagonal.emplace_back(r, c);  // duplicates sum, as in the KKT's assembly
            }
            FixedPatternLdlt ours;
            const Eigen::SparseMatrix<double> first = withValues(offDiagonal, size, size / 2, random);
            ours.analyse(first);
            compareWithEigen(ours, first, random);
            if (QTest::currentTestFailed()) QFAIL(qPrintable(QString("trial %1, size %2").arg(trial).arg(size)));
            // The same pattern, new values: refactorised without a new analysis.
            for (int again = 0; again < 3; ++again) {
                const Eigen::SparseMatrix<double> next = withValues(offDiagonal, size, size / 2, random);
                compareWithEigen(ours, next, random);
                if (QTest::currentTestFailed()) QFAIL(qPrintable(QString("trial %1, refactorisation %2").arg(trial).arg(again)));
            }
        }
    }

    void itsFactorsAreEigensOnEveryRobotsKktPattern_data()
    {
        QTest::addColumn<QString>("name");
        for (const char* name : {"pkm-line", "pkm-passage", "arm-circle", "hexapod-lift-and-turn", "five-bar-pick"})
            QTest::newRow(name) << QString(name);
    }

    void itsFactorsAreEigensOnEveryRobotsKktPattern()
    {
        // The interior point's condensed KKT pattern (InteriorPointKkt.h) in its elimination order:
        // Hessian and Jacobian entries, variables then rows, each row after its variables.
        QFETCH(QString, name);
        const auto problem = builtInProblem(name.toStdString(), 10);
        const InteriorPointProblem scaled(*problem, problem->initialPoint());
        const int ny = scaled.primalCount(), m = scaled.rowCount();
        const auto& jacobian = scaled.jacobianStructure();
        const auto& hessian = scaled.hessianStructure();
        const std::vector<int> position =
            kktEliminationOrder(ny, m, jacobian, hessian, std::vector<bool>(static_cast<size_t>(ny), true),
                                std::vector<bool>(jacobian.size(), true));
        std::vector<std::pair<int, int>> offDiagonal;
        for (const JacobianEntry& e : hessian)
            if (e.row != e.col) offDiagonal.emplace_back(position[static_cast<size_t>(e.row)], position[static_cast<size_t>(e.col)]);
        for (const JacobianEntry& e : jacobian)
            offDiagonal.emplace_back(position[static_cast<size_t>(ny + e.row)], position[static_cast<size_t>(e.col)]);
        // Quasi-definite values: positive on the variables' positions, negative on the rows'.
        std::mt19937 random(23);
        std::uniform_real_distribution<double> value(-1.0, 1.0);
        std::vector<Eigen::Triplet<double>> t;
        for (int u = 0; u < ny + m; ++u) t.emplace_back(position[static_cast<size_t>(u)], position[static_cast<size_t>(u)], (u < ny ? 1.0 : -1.0) * (4.0 + value(random)));
        for (const auto& [r, c] : offDiagonal) t.emplace_back(std::min(r, c), std::max(r, c), value(random));
        Eigen::SparseMatrix<double> kkt(ny + m, ny + m);
        kkt.setFromTriplets(t.begin(), t.end());
        kkt.makeCompressed();
        FixedPatternLdlt ours;
        ours.analyse(kkt);
        compareWithEigen(ours, kkt, random);
        // Its inertia: ny positive pivots, m negative.
        QCOMPARE(int((ours.pivots().array() > 0.0).count()), ny);
        QCOMPARE(int((ours.pivots().array() < 0.0).count()), m);
    }

    void aZeroPivotIsReportedAndTheNextFactorisationIsRight()
    {
        // [[0 1] [1 0]] in natural order: the first pivot is zero, as Eigen's factorisation finds.
        std::vector<Eigen::Triplet<double>> t{{0, 0, 0.0}, {0, 1, 1.0}, {1, 1, 0.0}};
        Eigen::SparseMatrix<double> zeroFirst(2, 2);
        zeroFirst.setFromTriplets(t.begin(), t.end());
        zeroFirst.makeCompressed();
        FixedPatternLdlt ours;
        ours.analyse(zeroFirst);
        QVERIFY(!ours.factorise(zeroFirst));
        Eigen::VectorXd x = Eigen::VectorXd::Ones(2);
        QVERIFY_THROWS_EXCEPTION(std::logic_error, ours.solveInPlace(x));  // no factors to solve with
        EigenLdlt eigen(zeroFirst);
        QVERIFY(eigen.info() != Eigen::Success);
        // After a failure mid-way (the second pivot 2 - 2*2/2 = 0), the same pattern with good values
        // factorises as Eigen does: nothing of the failed row is left behind.
        zeroFirst.coeffRef(0, 0) = 2.0;
        zeroFirst.coeffRef(0, 1) = 2.0;
        zeroFirst.coeffRef(1, 1) = 2.0;
        QVERIFY(!ours.factorise(zeroFirst));
        zeroFirst.coeffRef(1, 1) = -3.0;
        std::mt19937 random(1);
        compareWithEigen(ours, zeroFirst, random);
        // Another pattern is refused, not read out of bounds.
        Eigen::SparseMatrix<double> other(3, 3);
        other.setIdentity();
        other.makeCompressed();
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, ours.factorise(other));
    }
};

QTEST_APPLESS_MAIN(TestFixedPatternLdlt)
#include "test_fixed_pattern_ldlt.moc"
