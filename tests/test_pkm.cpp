// Planar PKM kinematics (seed 001 section 5): IK/FK round trip, Jacobian vs finite differences,
// singularity margins on the default and on edited geometries.
#include "model/PlanarPkm.h"

#include <Eigen/LU>
#include <QtTest>

using namespace variplan;

class TestPkm : public QObject {
    Q_OBJECT
private slots:
    void inverseAndForwardKinematicsRoundTrip()
    {
        const PlanarPkm pkm = PlanarPkm::seed001();
        const WorkspaceBox& b = pkm.workspace;
        for (int i = 0; i <= 10; ++i)
            for (int j = 0; j <= 10; ++j) {
                const Point2 p(b.xMin + (b.xMax - b.xMin) * i / 10.0, b.yMin + (b.yMax - b.yMin) * j / 10.0);
                const auto sliders = sliderPositions(pkm, p);
                QVERIFY(sliders.has_value());
                QVERIFY((*sliders)[0] > p.y() && (*sliders)[1] > p.y());  // sliders above the EE
                // Each leg has length L between its platform joint and its slider.
                QVERIFY(std::abs((Point2(p.x() + pkm.platformHalfWidth, p.y()) - Point2(pkm.baseHalfWidth, (*sliders)[0])).norm() - pkm.legLength) < 1e-12);
                QVERIFY(std::abs((Point2(p.x() - pkm.platformHalfWidth, p.y()) - Point2(-pkm.baseHalfWidth, (*sliders)[1])).norm() - pkm.legLength) < 1e-12);
                const auto back = planarPkmForwardKinematics(pkm, *sliders);
                QVERIFY(back.has_value());
                QVERIFY2((*back - p).norm() < 1e-11, qPrintable(QString("%1 %2").arg(p.x()).arg(p.y())));
            }
        QVERIFY(!sliderPositions(pkm, {5.0, -1.0}).has_value());  // a leg cannot reach its rail
    }

    void inverseJacobianMatchesFiniteDifferences()
    {
        const PlanarPkm pkm = PlanarPkm::seed001();
        const double h = 1e-7;
        for (const Point2& p : {Point2(0.0, -1.2), Point2(-0.7, -1.0), Point2(0.7, -1.6), Point2(0.3, -0.8)}) {
            const Eigen::Matrix2d j = planarPkmInverseJacobian(pkm, p);
            for (int c = 0; c < 2; ++c) {
                const Point2 d = Point2::Unit(c) * h;
                const Eigen::Vector2d fd = (*sliderPositions(pkm, p + d) - *sliderPositions(pkm, p - d)) / (2 * h);
                QVERIFY((fd - j.col(c)).norm() < 1e-7);
            }
            QVERIFY(std::abs(planarPkmManipulability(pkm, p) * std::abs(j.determinant()) - 1.0) < 1e-12);
        }
    }

    void defaultGeometryHasNoSingularityInTheBox()
    {
        const PlanarPkm pkm = PlanarPkm::seed001();
        const WorkspaceBox& b = pkm.workspace;
        double min1 = 1.0, min2 = 1.0;
        for (int i = 0; i <= 40; ++i)
            for (int j = 0; j <= 40; ++j) {
                const Point2 p(b.xMin + (b.xMax - b.xMin) * i / 40.0, b.yMin + (b.yMax - b.yMin) * j / 40.0);
                const SingularityMargins m = singularityMargins(pkm, p);
                min1 = std::min(min1, m.type1);
                min2 = std::min(min2, m.type2);
            }
        QVERIFY2(min1 > 0.5 && min2 > 0.1, qPrintable(QString("%1 %2").arg(min1).arg(min2)));
        QVERIFY(!hasArchitectureSingularity(pkm));
    }

    void editedGeometriesShowTheirSingularities()
    {
        PlanarPkm pkm = PlanarPkm::seed001();
        // Type 1: the platform joint level with the slider, leg horizontal (|dx_1| -> L).
        const double xLevel = pkm.legLength - (pkm.platformHalfWidth - pkm.baseHalfWidth) - 1e-9;
        QVERIFY(singularityMargins(pkm, {xLevel, -1.0}).type1 < 1e-3);
        // Type 2: a platform as wide as the base keeps both legs parallel everywhere.
        PlanarPkm wide = pkm;
        wide.platformHalfWidth = wide.baseHalfWidth;
        QVERIFY(singularityMargins(wide, {0.2, -1.2}).type2 < 1e-12);
        QVERIFY(std::abs(planarPkmInverseJacobian(wide, {0.2, -1.2}).determinant()) < 1e-12);
        // Type 3: L + r = R.
        PlanarPkm flat = pkm;
        flat.baseHalfWidth = flat.legLength + flat.platformHalfWidth;
        QVERIFY(hasArchitectureSingularity(flat));
    }

    void validationNamesTheField()
    {
        PlanarPkm pkm;
        pkm.legMass = 0.0;
        try {
            pkm.validate();
            QFAIL("accepted");
        } catch (const std::invalid_argument& e) {
            QVERIFY(QString(e.what()).contains("leg_mass"));
        }
        pkm = PlanarPkm{};
        pkm.forceMin[1] = 800;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, pkm.validate());
    }
};

QTEST_GUILESS_MAIN(TestPkm)
#include "test_pkm.moc"
