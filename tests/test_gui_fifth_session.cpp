// What a tenth new user's session found (2026-12-25, a helper driving the window under Xvfb), as a
// user meets it: a project with a count out of range in a robot not shown opens (the whole file was
// refused); a file that does not open at start leaves the arm solved, as a plain start does; the
// line of restored plans counts each robot's and the studies, and its stale mark follows the inputs;
// a field's SI value goes while its text is no number; the Sensitivity plot's two series show where
// they coincide; a plot with nothing on it gives no read-out; a saved project's description is not
// the arm's.

#include "GuiTestSupport.h"
#include "MainWindow.h"
#include "PlotBoard.h"
#include "PlotPanel.h"
#include "WindowDriver.h"
#include "io/FileIo.h"
#include "project/Project.h"
#include "qcustomplot.h"
#include "robots/FiveBarCase.h"
#include "robots/PlanarPkmCase.h"
#include "robots/SerialArmCase.h"

#include <QLabel>
#include <QLineEdit>
#include <QTemporaryDir>
#include <QtTest>

using namespace variplan;
using namespace variplan::gui;

class TestGuiFifthSession : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void aProjectWithACountOutOfRangeInARobotNotShownOpens()
    {
        // The five-bar active, the PKM's N at -3: "planar-pkm.planning.intervals: must be in 2 ..
        // 100000" in a box, and the project did not open.
        QTemporaryDir dir;
        Project p;
        p.activate(FiveBarCase::kKind);
        p.robotCase<FiveBarCase>().settings.intervals = 6;
        p.robotCase<PlanarPkmCase>().settings.intervals = -3;
        const QString file = dir.filePath("pkm-broken.json");
        saveProjectFile(p, file.toStdString());
        ScriptedDialogs d;
        MainWindow w(&d);
        QVERIFY(showLarge(w));
        QVERIFY(w.openProject(file));
        QVERIFY2(d.errors.isEmpty(), qPrintable(d.errors.join("\n")));
        QVERIFY2(w.statusSummary().contains("planar-pkm.planning.intervals must be in 2 .. 100000"), qPrintable(w.statusSummary()));
        QVERIFY(w.action("plan")->isEnabled());  // the five-bar plans
        QVERIFY(runAndWait(w, "plan"));
        QVERIFY2(w.statusSummary().contains("optimal"), qPrintable(w.statusSummary()));
        // On the PKM, its N shows as saved, marked, and it does not plan until mended.
        w.document().edit("pkm", [](Project& q) { q.activate(PlanarPkmCase::kKind); });
        auto* n = w.findChild<QLineEdit*>("planar-pkm.planning.intervals");
        QVERIFY(n);
        QCOMPARE(n->text(), QString("-3"));
        QVERIFY(n->property("invalid").toBool());
        QVERIFY(!w.action("plan")->isEnabled());
        typeInto(n, "10");
        QVERIFY(!n->property("invalid").toBool());
        QVERIFY(w.action("plan")->isEnabled());
    }

    void aFileThatDoesNotOpenAtStartLeavesTheArmSolved()
    {
        // `variplan broken.json`, the box answered: the arm undrawn, no IK ("Solve the IK (F5) to see
        // it here"), where a plain start solves it.
        QTemporaryDir dir;
        QFile broken(dir.filePath("broken.json"));
        QVERIFY(broken.open(QIODevice::WriteOnly));
        broken.write("{\"format\": \"variplan-project\", \"version\": 2, ");
        broken.close();
        ScriptedDialogs d;
        MainWindow w(&d);
        QVERIFY(showLarge(w));
        w.start(broken.fileName());
        QCOMPARE(d.errors.size(), 1);
        QTRY_VERIFY_WITH_TIMEOUT(w.statusSummary().contains("1000/1000 solved"), 60000);
        QVERIFY(waitForRuns(w));
    }

    void theRestoredLineCountsEachRobotsPlansAndItsStaleMarkFollowsTheInputs()
    {
        // "2 plan(s) of the planar five-bar, the Gough-Stewart platform restored ...": one plan of each,
        // read as two of the five-bar; the study restored unsaid; and "stale" stayed on the line after
        // the inputs were brought back.
        QTemporaryDir dir;
        const QString file = dir.filePath("two-robots.json");
        {
            ScriptedDialogs d;
            MainWindow w(&d);
            QVERIFY(showLarge(w));
            QVERIFY(waitForRuns(w));
            useSmallPkm(w);
            QVERIFY(runAndWait(w, "plan"));
            useSmallFiveBar(w);
            QVERIFY(runAndWait(w, "plan"));
            StudySettings s;
            s.parameter = "ee-mass";
            s.values = {0.25, 0.5};
            s.solver = PlannerKind::InteriorPoint;
            d.studyAnswer = s;
            w.action("study")->trigger();
            QVERIFY(waitForRuns(w));
            QVERIFY(w.saveProjectAs(file));
        }
        ScriptedDialogs d;
        MainWindow w(&d);
        QVERIFY(showLarge(w));
        QVERIFY(w.openProject(file));
        QVERIFY(waitForRuns(w));
        const QString line = w.statusSummary();
        // The plan shown named by its robot (after the last robot listed, it read as that robot's).
        QVERIFY2(line.contains("Restored from the project without solving: 1 plan of the planar PKM and 1 of the planar five-bar; "
                               "shown, the planar five-bar's: interior point optimal"),
                 qPrintable(line));
        QVERIFY2(line.contains("1 study restored (not re-run)"), qPrintable(line));
        QVERIFY2(!line.contains("stale"), qPrintable(line));
        // An edit marks the line stale; its undo takes the mark off again.
        w.document().edit("iota", [](Project& p) { p.robotCase<FiveBarCase>().settings.weights.iota = 3.0; });
        QVERIFY2(w.statusSummary().contains("[stale"), qPrintable(w.statusSummary()));
        w.action("undo")->trigger();
        QVERIFY(!w.planIsStale());
        QVERIFY2(w.statusSummary().startsWith("Restored from the project") && !w.statusSummary().contains("stale"), qPrintable(w.statusSummary()));
    }

    void onTheArmTheOpenedAndRestoredLinesComeWithItsIk()
    {
        // The arm solves its IK once opened, and the IK's line replaced the "Opened" one (the other
        // robots' problems went unsaid) and wrote the restored plan's stale mark into its text.
        QTemporaryDir dir;
        Project p;
        p.robotCase<SerialArmCase>().planning.intervals = 10;
        p.robotCase<PlanarPkmCase>().settings.intervals = -3;
        const QString broken = dir.filePath("arm-beside-a-broken-pkm.json");
        saveProjectFile(p, broken.toStdString());
        const QString planned = dir.filePath("arm-planned.json");
        {
            ScriptedDialogs d;
            MainWindow w(&d);
            QVERIFY(showLarge(w));
            QVERIFY(w.openProject(broken));
            QVERIFY(waitForRuns(w));
            QTRY_VERIFY_WITH_TIMEOUT(w.statusSummary().contains("1000/1000 solved"), 60000);
            QVERIFY2(w.statusSummary().contains("planar-pkm.planning.intervals must be in 2 .. 100000"), qPrintable(w.statusSummary()));
            w.document().edit("mend", [](Project& q) { q.robotCase<PlanarPkmCase>().settings.intervals = 10; });
            QVERIFY(runAndWait(w, "plan"));
            QVERIFY(w.saveProjectAs(planned));
        }
        ScriptedDialogs d;
        MainWindow w(&d);
        QVERIFY(showLarge(w));
        QVERIFY(w.openProject(planned));
        QVERIFY(waitForRuns(w));
        QTRY_VERIFY_WITH_TIMEOUT(w.statusSummary().contains("1000/1000 solved"), 60000);
        QVERIFY2(w.statusSummary().contains("Restored from the project without solving: 1 plan of the serial arm: "), qPrintable(w.statusSummary()));
        QVERIFY2(!w.statusSummary().contains("stale"), qPrintable(w.statusSummary()));
        w.document().edit("u", [](Project& q) { q.robotCase<SerialArmCase>().planning.u = 2.0; });
        QVERIFY2(w.statusSummary().contains("[stale"), qPrintable(w.statusSummary()));
        w.action("undo")->trigger();
        QVERIFY(!w.planIsStale());
        QVERIFY2(w.statusSummary().contains("Restored from the project") && !w.statusSummary().contains("stale"), qPrintable(w.statusSummary()));
    }

    void aFieldsSiValueGoesWhileItsTextIsNoNumber()
    {
        // Proximal length -200 mm, then "abc": the field red with "= -0.2 m" beside it.
        ScriptedDialogs d;
        MainWindow w(&d);
        QVERIFY(showLarge(w));
        useSmallFiveBar(w);
        auto* field = w.findChild<QLineEdit*>("five-bar.robot.proximal_length");
        auto* si = w.findChild<QLabel*>("five-bar.robot.proximal_length.si");
        QVERIFY(field && si);
        typeInto(field, "-200");
        QCOMPARE(si->text(), QString("= -0.2 m"));
        typeInto(field, "abc");
        QVERIFY(field->property("invalid").toBool());
        QCOMPARE(si->text(), QString());
        typeInto(field, "200");
        QCOMPARE(si->text(), QString("= 0.2 m"));
        QVERIFY(!field->property("invalid").toBool());
    }

    void theSensitivitysTwoSeriesShowWhereTheyCoincide()
    {
        // Work and T on their own axes, both linear in the mass: one curve over the other, the second
        // hid the first. Their lines and markers differ.
        ScriptedDialogs d;
        MainWindow w(&d);
        QVERIFY(showLarge(w));
        useSmallFiveBar(w);
        StudySettings s;
        s.parameter = "ee-mass";
        s.values = {0.25, 0.5, 1.0};
        s.solver = PlannerKind::InteriorPoint;
        d.studyAnswer = s;
        w.action("study")->trigger();
        QVERIFY(waitForRuns(w));
        QCustomPlot* plot = w.plots().panel("Sensitivity")->plot();
        QCOMPARE(plot->graphCount(), 2);
        const QCPGraph* work = plot->graph(0);
        const QCPGraph* time = plot->graph(1);
        QCOMPARE(work->data()->size(), 3);
        QCOMPARE(time->data()->size(), 3);
        QVERIFY(work->pen().style() != time->pen().style());
        QVERIFY(work->scatterStyle().shape() != time->scatterStyle().shape());
        QVERIFY(time->scatterStyle().size() > work->scatterStyle().size());  // the larger one around the other
        QCOMPARE(time->scatterStyle().brush().style(), Qt::NoBrush);
    }

    void aPlotWithNothingOnItGivesNoReadOut()
    {
        // "time [s] = 0.4711, leg force [N] = 0.6312" over "Plan (F6) to see this robot's plan here".
        widgets::PlotPanel panel("Leg forces", "time [s]", "leg force [N]");
        panel.resize(400, 300);
        panel.graph(0, "leg 1", Qt::blue, false, false);
        QCOMPARE(panel.crossHairAt(QPointF(200, 150)), QString("nothing plotted here yet"));
        panel.setData(0, {0.0, 1.0}, {2.0, 3.0});
        panel.plot()->rescaleAxes();
        panel.plot()->replot();
        QVERIFY(panel.crossHairAt(QPointF(200, 150)).contains("time [s] = "));
        // Bars are data too (the Workers plot's points per worker).
        widgets::PlotPanel workers("Workers", "worker", "points");
        workers.resize(400, 300);
        auto* bars = new QCPBars(workers.plot()->xAxis, workers.plot()->yAxis);
        QCOMPARE(workers.crossHairAt(QPointF(200, 150)), QString("nothing plotted here yet"));
        bars->setData({1.0, 2.0}, {500.0, 500.0});
        QVERIFY(workers.crossHairAt(QPointF(200, 150)).contains("worker = "));
    }

    void aSavedProjectsDescriptionIsNotTheArms()
    {
        // Saved with the five-bar active, the file's description was the arm's circle ("Seed 000 circle ...").
        QTemporaryDir dir;
        ScriptedDialogs d;
        MainWindow w(&d);
        QVERIFY(showLarge(w));
        useSmallFiveBar(w);
        const QString file = dir.filePath("five-bar.json");
        QVERIFY(w.saveProjectAs(file));
        const QJsonObject json = readJsonObjectFile(file.toStdString());
        QCOMPARE(json.value("robot_kind").toString(), QString("five-bar"));
        QCOMPARE(json.value("description").toString(), QString());
    }
};

QTEST_MAIN(TestGuiFifthSession)
#include "test_gui_fifth_session.moc"
