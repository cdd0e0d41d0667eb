// What the serial arm's canvas says its IK points' colours mean (a user's session found every
// adaptive-gain point one red under "colour by error", with no key): the error scale is against the
// tolerance the solver iterated to, a key in the canvas names each colour, and a replay's worker
// colours give way to what the colour box says when it ends.

#include "ArmCanvas.h"
#include "GuiTestSupport.h"
#include "IkPointColours.h"
#include "WorkerColours.h"
#include "MainWindow.h"
#include "WindowDriver.h"
#include "robots/SerialArmCase.h"

#include <QAction>
#include <QComboBox>
#include <QSpinBox>
#include <QtTest>

using namespace variplan;
using namespace variplan::gui;

namespace {
QStringList labelsOf(const widgets::ArmCanvas& canvas)
{
    QStringList labels;
    for (const auto& e : canvas.colourKey()) labels << e.label;
    return labels;
}

/// Chooses `text` in the colour box as a user does, with the arrow keys.
void chooseColouring(QComboBox* box, const QString& text)
{
    const int wanted = box->findText(text);
    QVERIFY(wanted >= 0);
    box->setFocus();
    while (box->currentIndex() < wanted) QTest::keyClick(box, Qt::Key_Down);
    while (box->currentIndex() > wanted) QTest::keyClick(box, Qt::Key_Up);
}

double hueOf(QRgb c) { return QColor::fromRgb(c).hsvHueF(); }
}  // namespace

class TestGuiPointColours : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void theErrorColoursAreAgainstTheSolversToleranceAndKeyed()
    {
        ScriptedDialogs d;
        MainWindow w(&d);
        w.show();
        w.document().edit("arm", [](Project& p) { p.activate(SerialArmCase::kKind); });
        QVERIFY(runAndWait(w, "solveIk"));  // the adaptive gain: every point stops at its tolerance, 1e-6 m
        auto* arm = qobject_cast<widgets::ArmCanvas*>(w.canvas());
        auto* box = w.findChild<QComboBox*>("colourBy");
        QVERIFY(arm && box);
        QVERIFY2(arm->colourKeyTitle().startsWith("IK worker"), qPrintable(arm->colourKeyTitle()));
        QVERIFY2(labelsOf(*arm).contains("worker 0"), qPrintable(labelsOf(*arm).join(", ")));

        chooseColouring(box, "colour by error");
        QCOMPARE(arm->colourKeyTitle(), QString("Position error (adaptive-gain)"));
        QVERIFY2(labelsOf(*arm).contains("1e-6 m: the tolerance"), qPrintable(labelsOf(*arm).join(", ")));
        // Every point converged within the tolerance: none is painted as if it had failed (red, the
        // hue of "not converged" and "unreachable"); they sit at the key's "tolerance" colour.
        const QVector<QRgb>& colours = arm->pointColours();
        QVERIFY(!colours.isEmpty());
        const QRgb atTolerance = arm->colourKey()[3].colour;
        QVERIFY(arm->colourKey()[3].label.endsWith("the tolerance"));
        int nearTolerance = 0;
        for (QRgb c : colours) {
            QVERIFY(c != 0 && c != kUnreachableColour);  // red's hue wraps to ~0.99: checked by name
            QVERIFY2(hueOf(c) >= hueOf(atTolerance) - 1e-3, qPrintable(QString("hue %1").arg(hueOf(c))));
            if (std::abs(hueOf(c) - hueOf(atTolerance)) < 0.03) ++nearTolerance;
        }
        QVERIFY2(nearTolerance > colours.size() / 2, "the adaptive gain's errors sit at its tolerance");

        // Newton solves to 1e-9 m and lands far below it: green, under its own tolerance's key.
        w.document().edit("method", [](Project& p) { p.robotCase<SerialArmCase>().scenario.method = IkMethod::Newton; });
        QVERIFY(runAndWait(w, "solveIk"));
        QCOMPARE(box->currentText(), QString("colour by error"));
        QCOMPARE(arm->colourKeyTitle(), QString("Position error (newton)"));
        QVERIFY2(labelsOf(*arm).contains("1e-9 m: the tolerance"), qPrintable(labelsOf(*arm).join(", ")));
        int green = 0;
        for (QRgb c : arm->pointColours())
            if (hueOf(c) > 0.25 && hueOf(c) < 0.5) ++green;  // red wraps to ~0.99
        QVERIFY2(green > arm->pointColours().size() / 2, qPrintable(QString("%1 of %2 green").arg(green).arg(arm->pointColours().size())));

        chooseColouring(box, "colour by status");
        QCOMPARE(arm->colourKeyTitle(), QString("IK status (newton)"));
        QCOMPARE(labelsOf(*arm), (QStringList{"converged", "iteration cap: not converged", "unreachable"}));
        QVERIFY(std::all_of(arm->pointColours().begin(), arm->pointColours().end(), [](QRgb c) { return c == kConvergedColour; }));
    }

    void aReplayGivesWayToTheChosenColouringWhenItEnds()
    {
        ScriptedDialogs d;
        MainWindow w(&d);
        w.show();
        w.document().edit("arm", [](Project& p) { p.activate(SerialArmCase::kKind); });
        QVERIFY(runAndWait(w, "solveIk"));
        auto* arm = qobject_cast<widgets::ArmCanvas*>(w.canvas());
        auto* box = w.findChild<QComboBox*>("colourBy");
        chooseColouring(box, "colour by error");
        const QVector<QRgb> byError = arm->pointColours();
        w.findChild<QSpinBox*>("replayPace")->setValue(1000);
        w.action("replay")->trigger();
        QCOMPARE(arm->colourKeyTitle(), QString("Replay: IK worker"));
        QVERIFY(labelsOf(*arm).contains("not replayed yet"));
        QTRY_COMPARE_WITH_TIMEOUT(arm->colourKeyTitle(), QString("Position error (adaptive-gain)"), 20000);
        QCOMPARE(arm->pointColours(), byError);
        QVERIFY(!w.action("cancel")->isEnabled());
        // Stopped half way (Run > Cancel, Esc, which a replay enables), the same.
        w.findChild<QSpinBox*>("replayPace")->setValue(1);
        w.action("replay")->trigger();
        QCOMPARE(arm->colourKeyTitle(), QString("Replay: IK worker"));
        QVERIFY(w.action("cancel")->isEnabled());
        QTest::keyClick(&w, Qt::Key_Escape);
        QVERIFY(!w.action("cancel")->isEnabled());
        QCOMPARE(arm->colourKeyTitle(), QString("Position error (adaptive-gain)"));
        QCOMPARE(arm->pointColours(), byError);
    }
};

QTEST_MAIN(TestGuiPointColours)
#include "test_gui_point_colours.moc"
