// Seed 000's trajectories (geometry, direction, first point), resampling and CSV import.
#include "io/PathCsv.h"
#include "path/PathShapes.h"

#include <QTemporaryDir>
#include <QtTest>
#include <numbers>

using namespace variplan;

namespace {
double signedArea(const Path& p)
{
    double a = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const Point2& u = p.points[i];
        const Point2& v = p.points[(i + 1) % p.size()];
        a += u.x() * v.y() - v.x() * u.y();
    }
    return a / 2.0;
}
bool contains(const Path& p, const Point2& q, double tol = 1e-12)
{
    for (const auto& x : p.points)
        if ((x - q).norm() < tol) return true;
    return false;
}
}  // namespace

class TestPaths : public QObject {
    Q_OBJECT
private slots:
    void seedSquare()
    {
        const Path p = variplan::seedSquare();
        QCOMPARE(p.size(), std::size_t(1000));
        QVERIFY((p.points[0] - Point2(0.5, 0.5)).norm() < 1e-15);
        QVERIFY(std::abs(p.length() - 1.0) < 1e-12);          // 4 x 0.25 m
        QVERIFY(std::abs(signedArea(p) - 0.0625) < 1e-12);    // anticlockwise, 0.25^2
        for (const Point2& c : {Point2(0.5, 0.625), Point2(0.25, 0.625), Point2(0.25, 0.375), Point2(0.5, 0.375)})
            QVERIFY2(contains(p, c), "corner is a sample");
        QVERIFY(p.points[1].y() > p.points[0].y());  // goes up the right edge first
        for (const auto& x : p.points)  // every point on the boundary
            QVERIFY(std::abs(std::max(std::abs(x.x() - 0.375), std::abs(x.y() - 0.5)) - 0.125) < 1e-12);
        for (std::size_t i = 1; i < p.size(); ++i)  // equal spacing 1 mm (corners cut nothing: they are samples)
            QVERIFY(std::abs((p.points[i] - p.points[i - 1]).norm() - 0.001) < 1e-12);
    }

    void seedLozenge()
    {
        const Path p = variplan::seedLozenge();
        QCOMPARE(p.size(), std::size_t(1000));
        QVERIFY((p.points[0] - Point2(0.5, 0.5)).norm() < 1e-15);
        QVERIFY(std::abs(p.length() - 4 * 0.25 * std::numbers::sqrt2) < 1e-12);
        QVERIFY(std::abs(signedArea(p) - 0.125) < 1e-12);  // diagonals 0.5 x 0.5 / 2
        for (const Point2& c : {Point2(0.25, 0.75), Point2(0.0, 0.5), Point2(0.25, 0.25)})
            QVERIFY(contains(p, c));
        for (const auto& x : p.points)
            QVERIFY(std::abs(std::abs(x.x() - 0.25) + std::abs(x.y() - 0.5) - 0.25) < 1e-12);
    }

    void seedCircle()
    {
        const Path p = variplan::seedCircle();
        QCOMPARE(p.size(), std::size_t(1000));
        QVERIFY((p.points[0] - Point2(0.5, 0.5)).norm() < 1e-15);
        QVERIFY(signedArea(p) > 0.0);
        for (const auto& x : p.points) QVERIFY(std::abs((x - Point2(0.3, 0.5)).norm() - 0.2) < 1e-15);
        QVERIFY(std::abs(p.length() - 2 * std::numbers::pi * 0.2) < 1e-5);  // chord sum of 1000 sides
    }

    void lineAndPolylineResampling()
    {
        const Path l = linePath({0, 0}, {1, 0}, 11);
        QCOMPARE(l.size(), std::size_t(11));
        QVERIFY((l.points.back() - Point2(1, 0)).norm() < 1e-15);
        QVERIFY(std::abs(l.points[3].x() - 0.3) < 1e-15);
        // Free-hand polyline with uneven spacing and a repeated point: resampled evenly.
        const Path f = polylinePath({{0, 0}, {0.1, 0}, {0.1, 0}, {1, 0}, {1, 1}}, 21, false);
        QCOMPARE(f.size(), std::size_t(21));
        for (std::size_t i = 1; i < f.size(); ++i)
            QVERIFY(std::abs((f.points[i] - f.points[i - 1]).norm() - 0.1) < 1e-12);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, polylinePath({}, 10, false));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, linePath({0, 0}, {1, 0}, 1));
    }

    void csvImport()
    {
        const Path p = parsePathCsv("x,y\n0.1,0.2\n# comment\n\n0.3, 0.4\r\n", "mem.csv");
        QCOMPARE(p.size(), std::size_t(2));
        QCOMPARE(p.points[1].y(), 0.4);
        try {
            parsePathCsv("0.1,0.2\n0.3;0.4\n", "bad.csv");
            QFAIL("accepted a bad row");
        } catch (const FileFormatError& e) {
            QVERIFY2(QString(e.what()).contains("bad.csv:2"), e.what());
        }
        QVERIFY_THROWS_EXCEPTION(FileFormatError, parsePathCsv("x,y\n", "empty.csv"));
        QVERIFY_THROWS_EXCEPTION(FileFormatError, parsePathCsv("1,2,3\n4,5,6\n", "three.csv"));
        QVERIFY_THROWS_EXCEPTION(FileFormatError, loadPathCsv("/nonexistent/file.csv"));
        // Unreachable points load fine: the solver reports them.
        QCOMPARE(parsePathCsv("5,5\n", "far.csv").size(), std::size_t(1));
        // A header names its columns; a first row of numbers only is data, refused when malformed (it
        // was dropped as a header, the path's first point lost).
        QCOMPARE(parsePathCsv("x [m];y [m]\n0.1,0.2\n", "named.csv").size(), std::size_t(1));
        const auto refusedAt = [](const std::string& text, const char* where) {
            try {
                parsePathCsv(text, "p.csv");
            } catch (const FileFormatError& e) {
                return QString(e.what()).startsWith(where);
            }
            return false;
        };
        QVERIFY(refusedAt("0.45,0.8,1\n0.6,0.9\n", "p.csv:1: expected two numbers"));
        QVERIFY(refusedAt("0.45;0.8\n0.6,0.9\n", "p.csv:1: expected two numbers"));
        QVERIFY(refusedAt("x,1e3\n0.6,0.9\n", "p.csv:1: expected two numbers"));
        QVERIFY(refusedAt("5e-1;8e-1\n0.6,0.9\n", "p.csv:1: expected two numbers"));
        // Beyond +-1e6 m a segment's length overflowed into NaN points that crashed the IK's workers.
        QVERIFY(refusedAt("0.5,0.8\n1e300,0.7\n", "p.csv:2: point lies beyond ±1e6 m"));
        QVERIFY(refusedAt("0.5,0.8\n0.5,-1e155\n", "p.csv:2: point lies beyond ±1e6 m"));
        QCOMPARE(parsePathCsv("0.5,0.8\n1e6,-1e6\n", "edge.csv").size(), std::size_t(2));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, polylinePath({{0.5, 0.8}, {1e200, 0.7}}, 10, false));
    }
};

QTEST_GUILESS_MAIN(TestPaths)
#include "test_paths.moc"
