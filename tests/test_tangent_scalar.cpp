// The fixed-width forward-mode scalar of the stage kernels (model/TangentScalar.h) gives the
// derivatives Eigen's AutoDiffScalar gives, operation by operation and through Eigen's matrix code
// (products with double matrices, cross and dot products, the generic LU), and keeps StableMath.h's
// conventions at the edges (sqrt at 0, tanh far out).
#include "model/GenericLinearSolve.h"
#include "model/TangentScalar.h"

#include <Eigen/Geometry>
#include <QtTest>

#include <cmath>
#include <random>
#include <unsupported/Eigen/AutoDiff>

using namespace variplan;

namespace {
constexpr int kWidth = 3;
using T = Tangent<kWidth>;
using A = Eigen::AutoDiffScalar<Eigen::Matrix<double, kWidth, 1>>;

/// Each of the `kWidth` inputs seeded as its own direction, in both scalars.
template <class S>
std::array<S, kWidth> seeds(const std::array<double, kWidth>& x)
{
    std::array<S, kWidth> s;
    for (int i = 0; i < kWidth; ++i) s[static_cast<std::size_t>(i)] = S(x[static_cast<std::size_t>(i)], kWidth, i);
    return s;
}

/// A function using every operation the kernels use, written once on the scalar type.
template <class S>
S everyOperation(const std::array<S, kWidth>& v)
{
    using std::cos;
    using std::sin;
    const S& a = v[0];
    const S& b = v[1];
    const S& c = v[2];
    S r = a * b - c / a + 2.0 * b - a / 3.0 + 1.5 / c - (0.5 - b) + (c + 0.25) * -a;
    r += sin(a) * cos(b);
    r -= stableTanh(c * 4.0);
    r *= stableSqrt(a * a + b * b);
    r /= (1.0 + c * c);
    S s(r);
    s += 0.5;
    s -= 0.25;
    s *= 3.0;
    s /= 7.0;
    return s + sqrt(b * b + 2.0);
}

/// Eigen's matrix code on the scalar: a rotation-like product with doubles, cross, dot, the LU.
template <class S>
S throughEigen(const std::array<S, kWidth>& v)
{
    const Eigen::Matrix<S, 3, 1> x(v[0], v[1], v[2]);
    Eigen::Matrix3d m;
    m << 1.0, 0.2, -0.3, 0.1, 2.0, 0.4, -0.2, 0.3, 1.5;
    const Eigen::Matrix<S, 3, 1> y = m * x;
    const Eigen::Matrix<S, 3, 1> z = x.cross(y) + Eigen::Vector3d(0.1, -0.2, 0.3).cast<S>();
    Eigen::Matrix<S, 3, 3> k;
    k.col(0) = y;
    k.col(1) = z;
    k.col(2) = x + Eigen::Matrix<S, 3, 1>::Ones();
    const GenericLu<S, 3> lu(k);
    return lu.determinant() + lu.solve(x).dot(z) + x.squaredNorm() + (y.transpose() * k * z)(0);
}

template <class F>
void compare(F f)
{
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0.3, 1.7);
    for (int trial = 0; trial < 20; ++trial) {
        const std::array<double, kWidth> x{u(rng), u(rng) - 1.0, u(rng)};
        const T t = f(seeds<T>(x));
        const A a = f(seeds<A>(x));
        const double scale = 1.0 + std::abs(a.value()) + a.derivatives().cwiseAbs().maxCoeff();
        QVERIFY2(std::abs(t.value() - a.value()) <= 1e-14 * scale, qPrintable(QString("value %1 vs %2").arg(t.value()).arg(a.value())));
        for (int i = 0; i < kWidth; ++i)
            QVERIFY2(std::abs(t.derivatives()(i) - a.derivatives()(i)) <= 1e-13 * scale,
                     qPrintable(QString("trial %1, d/dx%2: %3 vs AutoDiffScalar %4").arg(trial).arg(i).arg(t.derivatives()(i), 0, 'g', 17).arg(a.derivatives()(i), 0, 'g', 17)));
    }
}
}  // namespace

class TestTangentScalar : public QObject {
    Q_OBJECT
private slots:
    void everyOperationMatchesAutoDiffScalar() { compare([](const auto& v) { return everyOperation(v); }); }
    void eigensMatrixCodeMatchesAutoDiffScalar() { compare([](const auto& v) { return throughEigen(v); }); }

    void theDerivativesAreTheCalculusOnes()
    {
        // Independently of AutoDiffScalar: d(a b / c) = (b/c, a/c, -a b / c^2) at (2, 3, 4).
        const std::array<T, kWidth> v = seeds<T>({2.0, 3.0, 4.0});
        const T f = v[0] * v[1] / v[2];
        QCOMPARE(f.value(), 1.5);
        QCOMPARE(f.derivatives()(0), 0.75);
        QCOMPARE(f.derivatives()(1), 0.5);
        QCOMPARE(f.derivatives()(2), -0.375);
        const T constant(5.0);
        QVERIFY(constant.derivatives().isZero(0.0));
        QVERIFY(T(1.0) < T(2.0) && T(2.0) > T(1.0) && T(1.0) == T(1.0, kWidth, 0) && T(1.0) != T(2.0));
    }

    void theStableFunctionsKeepTheirConventions()
    {
        // sqrt at 0 with a zero argument's derivative: 0, not 0 * inf = NaN (StableMath.h).
        const T zero(0.0);
        const T r = stableSqrt(zero * T(1.0, kWidth, 0));
        QCOMPARE(r.value(), 0.0);
        QVERIFY(r.derivatives().isZero(0.0));
        // tanh far out: slope 0, finite.
        const T t = stableTanh(T(800.0, kWidth, 1));
        QCOMPARE(t.value(), 1.0);
        QVERIFY(t.derivatives().allFinite() && t.derivatives().isZero(0.0));
    }
};

QTEST_APPLESS_MAIN(TestTangentScalar)
#include "test_tangent_scalar.moc"
