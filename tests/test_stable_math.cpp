// The smooth functions of the robots' kernels (model/StableMath.h) keep finite derivatives at
// extreme arguments at every nesting depth of forward-mode AD, where Eigen's own tanh gives NaN
// (its 1 / cosh^2 nested: inf / inf), and every generic kernel uses them, never std::tanh/sqrt.
#include "model/StableMath.h"

#include <QDirIterator>
#include <QFile>
#include <QRegularExpression>
#include <QtTest>

#include <cmath>
#include <limits>

using namespace variplan;

namespace {
// One variable, three nesting depths: d1 = AD over double, d2 = AD over d1, d3 = AD over d2.
using D1 = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;
using D2 = Eigen::AutoDiffScalar<Eigen::Matrix<D1, 1, 1>>;
using D3 = Eigen::AutoDiffScalar<Eigen::Matrix<D2, 1, 1>>;

/// The active variable x at depth 3: the value, and derivative 1 at every level.
D3 seeded(double x)
{
    D1 a(x, 1, 0);
    D2 b;
    b.value() = a;
    b.derivatives().resize(1);
    b.derivatives()(0) = D1(1.0, 1, 0);
    b.derivatives()(0).derivatives().setZero();
    D3 c;
    c.value() = b;
    c.derivatives().resize(1);
    c.derivatives()(0) = D2(D1(1.0, Eigen::Matrix<double, 1, 1>::Zero()), Eigen::Matrix<D1, 1, 1>::Zero());
    return c;
}

/// f, f', f'', f''' at depth 3 (each derivative read along the nesting path where it is exact).
struct Taylor {
    double f, d1, d2, d3;
};
Taylor taylor(const D3& y)
{
    return {y.value().value().value(), y.derivatives()(0).value().value(), y.derivatives()(0).derivatives()(0).value(),
            y.derivatives()(0).derivatives()(0).derivatives()(0)};
}

bool close(double a, double b) { return std::abs(a - b) <= 1e-12 * (1.0 + std::abs(b)); }
}  // namespace

class TestStableMath : public QObject {
    Q_OBJECT
private slots:
    void tanhHasFiniteDerivativesAtEveryDepthAndArgument()
    {
        for (double x : {0.0, 0.3, -0.3, 5.0, -20.0, 354.0, 356.0, -417.0, 1e3, -1e6, 1e300}) {
            const Taylor t = taylor(stableTanh(seeded(x)));
            const double th = std::tanh(x), s = 1.0 - th * th;
            QVERIFY2(std::isfinite(t.f) && std::isfinite(t.d1) && std::isfinite(t.d2) && std::isfinite(t.d3), qPrintable(QString::number(x)));
            QVERIFY(close(t.f, th));
            QVERIFY(close(t.d1, s));
            QVERIFY(close(t.d2, -2.0 * th * s));
            QVERIFY(close(t.d3, s * (6.0 * th * th - 2.0)));
        }
        // The failure it replaces: Eigen's nested tanh at 417 (a 0.42 m/s leg speed over a 1e-3 m/s
        // smoothing) has a NaN second derivative.
        const D2 x2 = seeded(417.0).value();
        using std::tanh;
        QVERIFY(std::isnan(tanh(x2).derivatives()(0).derivatives()(0)));
        QVERIFY(std::isfinite(stableTanh(x2).derivatives()(0).derivatives()(0)));
        // Below the overflow both agree.
        const D2 y2 = seeded(0.7).value();
        QVERIFY(close(tanh(y2).derivatives()(0).derivatives()(0), stableTanh(y2).derivatives()(0).derivatives()(0)));
    }

    void sqrtHasItsDerivativesAndNoNanAtZero()
    {
        for (double x : {1e-100, 1e-8, 0.25, 2.0, 1e100}) {
            const Taylor t = taylor(stableSqrt(seeded(x)));
            const double r = std::sqrt(x);
            QVERIFY(close(t.f, r));
            QVERIFY(close(t.d1, 0.5 / r));
            QVERIFY(close(t.d2, -0.25 / (r * r * r)));
            QVERIFY(close(t.d3, 0.375 / (r * r * r * r * r)));
        }
        // At 0 the derivatives are those of sqrt(max(x, 0)) from below: zero, never 0 * inf = NaN.
        const Taylor zero = taylor(stableSqrt(seeded(0.0)));
        QCOMPARE(zero.f, 0.0);
        QCOMPARE(zero.d1, 0.0);
        QCOMPARE(zero.d2, 0.0);
        QCOMPARE(zero.d3, 0.0);
        // An argument outside the domain stays NaN (the planner's evaluation check names it).
        const Taylor negative = taylor(stableSqrt(seeded(-1.0)));
        QVERIFY(std::isnan(negative.f) && std::isnan(negative.d1) && std::isnan(negative.d2));
        // Expressions (AD arithmetic results) are accepted as arguments, as the kernels pass them.
        const D2 a = seeded(3.0).value();
        const D2 viaExpression = stableSqrt(a * a + D1(16.0));
        QVERIFY(close(viaExpression.value().value(), 5.0));
        QVERIFY(close(viaExpression.derivatives()(0).value(), 3.0 / 5.0));
    }

    void genericKernelsCallOnlyTheStableFunctions()
    {
        // Every header that holds a kernel templated on its scalar (the *T.h of model/ and dynamics/,
        // the models the planner differentiates): no bare tanh / sqrt / exp / log / pow / atan2 /
        // acos / asin, which Eigen's AutoDiffScalar would differentiate unguarded.
        const QRegularExpression bare(R"((?<![A-Za-z_0-9])(std::)?(tanh|sqrt|exp|log|pow|atan2|acos|asin)\s*\()");
        int scanned = 0;
        for (const char* folder : {"model", "dynamics"}) {
            QDirIterator it(QStringLiteral(VARIPLAN_CORE_DIR "/") + folder, {"*T.h"}, QDir::Files);
            while (it.hasNext()) {
                QFile f(it.next());
                QVERIFY(f.open(QIODevice::ReadOnly));
                const QString text = QString::fromUtf8(f.readAll());
                int line = 1;
                for (const QString& l : text.split('\n')) {
                    const QString code = l.section("//", 0, 0);
                    QVERIFY2(!bare.match(code).hasMatch(), qPrintable(f.fileName() + ":" + QString::number(line) + ": " + l.trimmed()));
                    ++line;
                }
                ++scanned;
            }
        }
        QVERIFY2(scanned >= 4, "the kernel headers were not found");
    }
};

QTEST_APPLESS_MAIN(TestStableMath)
#include "test_stable_math.moc"
