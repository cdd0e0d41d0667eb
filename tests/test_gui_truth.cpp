// The window tells the truth (issue 22): a result is shown as current only while the inputs are
// those it was computed from, an undo re-solves the IK as an edit does, and nothing that cannot be
// done is silent -- an export with nothing to write says why, a stale one asks and is labelled, a
// malformed path file is refused before it replaces anything, and Save As names the file properly.

#include "CanvasView.h"
#include "FieldForm.h"
#include "GuiTestSupport.h"
#include "LinkTableModel.h"
#include "MainWindow.h"
#include "ArmCanvas.h"
#include "ComparisonTable.h"
#include "FiveBarCanvas.h"
#include "GoughStewartCanvas.h"
#include "PlanarPkmCanvas.h"
#include "PlotPanel.h"
#include "WindowDriver.h"
#include "io/FileIo.h"
#include "robots/PlanarPkmCase.h"
#include "robots/GoughStewartCase.h"
#include "robots/FiveBarCase.h"
#include "robots/SerialArmCase.h"
#include "run/ProjectRuns.h"

#include <QAction>
#include <QComboBox>
#include <QJsonArray>
#include <QLabel>
#include <QLineEdit>
#include <QMouseEvent>
#include <QProcess>
#include <QWheelEvent>
#include <QFile>
#include <QTableView>
#include <QTextBrowser>
#include <QTableWidget>
#include <QTemporaryDir>
#include <qcustomplot.h>
#include <QtTest>
#include <cmath>

using namespace variplan;
using namespace variplan::gui;

namespace {
QString noteOf(MainWindow& w, const char* panel) { return w.plots().panel(panel)->note(); }
}  // namespace

class TestGuiTruth : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void aPlanIsStaleExactlyWhileItsInputsDiffer()
    {
        // Saving changes no input: the plan stays current. An edit makes it stale (plots and
        // canvas say so); undoing back to the inputs it was planned from makes it current again.
        QTemporaryDir dir;
        ScriptedDialogs d;
        MainWindow w(&d);
        w.show();
        useSmallPkm(w);
        QVERIFY(runAndWait(w, "planIpopt"));
        QVERIFY(!w.planIsStale());
        d.nextFile = dir.filePath("plan.json");
        w.action("saveAs")->trigger();
        QVERIFY2(!w.planIsStale(), "a save marked a fresh plan stale");
        w.document().edit("iota", [](Project& p) { p.robotCase<PlanarPkmCase>().settings.weights.iota = 2.0; });
        QVERIFY(w.planIsStale());
        QVERIFY(noteOf(w, "Torques").contains("stale"));
        w.action("undo")->trigger();
        QVERIFY2(!w.planIsStale(), "back at the planned inputs, the plan is current");
        QVERIFY(noteOf(w, "Torques").isEmpty());
        w.action("redo")->trigger();
        QVERIFY(w.planIsStale());
        // The status line, while it speaks of the plan, says so too.
        QVERIFY(runAndWait(w, "planIpopt"));
        QVERIFY2(w.statusSummary().startsWith("Ipopt optimal: T = ") && !w.statusSummary().contains("stale"), qPrintable(w.statusSummary()));
        w.document().edit("iota", [](Project& p) { p.robotCase<PlanarPkmCase>().settings.weights.iota = 3.0; });
        QVERIFY2(w.statusSummary().startsWith("Ipopt optimal: T = ") && w.statusSummary().contains("stale"), qPrintable(w.statusSummary()));
        // Cut at the bar's width, the line says so ("...") and its tooltip is the whole of it; a stale
        // plan's line is cut in the middle, so its mark at the end stays on screen (a user found a
        // Compare's long line cut before it).
        auto* line = w.findChild<QLabel*>("runSummary");
        QCOMPARE(line->toolTip(), w.statusSummary());
        w.resize(700, 600);
        QApplication::processEvents();
        const QString shown = line->QLabel::text();
        QVERIFY2(shown.contains(QChar(0x2026)) && shown.size() < w.statusSummary().size() && shown.startsWith("Ipopt optimal") &&
                     shown.endsWith("since this plan]"),
                 qPrintable(shown));
        w.action("undo")->trigger();
        QVERIFY2(!w.statusSummary().contains("stale"), qPrintable(w.statusSummary()));
        // Another message in its place (the layout reset) takes no plan's mark, whatever it says.
        w.action("resetLayout")->trigger();
        const QString message = w.statusSummary();
        w.action("redo")->trigger();
        QVERIFY(w.planIsStale());
        QCOMPARE(w.statusSummary(), message);
        w.document().markSaved();
    }

    void anUndoReSolvesTheIkOfThePathItBringsBack()
    {
        ScriptedDialogs d;
        MainWindow w(&d);
        w.show();
        w.document().edit("small", [](Project& p) { p.robotCase<SerialArmCase>().scenario.pathSpec.count = 200; });
        QVERIFY(runAndWait(w, "solveIk"));
        auto* chooser = w.findChild<QComboBox*>("pathChooser");
        chooser->setCurrentIndex(chooser->findText("square"));
        emit chooser->activated(chooser->currentIndex());
        QVERIFY(waitForRuns(w));
        QVERIFY(w.lastIk() && ikMatchesProject(*w.lastIk(), w.document().project()));
        w.action("undo")->trigger();  // back to the circle
        QVERIFY(waitForRuns(w));
        std::string why;
        QVERIFY2(w.lastIk() && ikMatchesProject(*w.lastIk(), w.document().project(), &why), why.c_str());
        QCOMPARE(w.lastIk()->path.points.size(), std::size_t(200));
        w.action("redo")->trigger();
        QVERIFY(waitForRuns(w));
        QVERIFY(ikMatchesProject(*w.lastIk(), w.document().project()));
        w.document().markSaved();
    }

    void anUndoAndARedoOfALinkReSolveTheIkOfAPathOutOfReach()
    {
        // A user's session: a path out of reach, link 1 lengthened, Ctrl+Z, Ctrl+Shift+Z: after each
        // step the IK on screen is the one of the arm in the table.
        ScriptedDialogs d;
        MainWindow w(&d);
        w.show();
        w.document().edit("far", [](Project& p) {
            PathSpec& s = p.robotCase<SerialArmCase>().scenario.pathSpec;
            s.centre = {3.0, 2.0};
            s.size = 0.3;
            s.count = 300;
        });
        QVERIFY(runAndWait(w, "solveIk"));
        QAbstractItemModel* links = w.findChild<QTableView*>("linkTable")->model();
        QVERIFY(links->setData(links->index(0, widgets::LinkTableModel::Length), "1500", Qt::EditRole));
        QVERIFY(waitForRuns(w));
        std::string why;
        QVERIFY2(w.lastIk() && ikMatchesProject(*w.lastIk(), w.document().project(), &why), why.c_str());
        const double longer = w.lastIk()->result.worstError();
        QTest::keyClick(&w, Qt::Key_Z, Qt::ControlModifier);
        QVERIFY(waitForRuns(w));
        QCOMPARE(w.document().project().robotCase<SerialArmCase>().scenario.arm.links[0].length, 0.5);
        QVERIFY2(ikMatchesProject(*w.lastIk(), w.document().project(), &why), why.c_str());
        QVERIFY(w.lastIk()->result.worstError() > longer);
        QTest::keyClick(&w, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
        QVERIFY(waitForRuns(w));
        QCOMPARE(w.document().project().robotCase<SerialArmCase>().scenario.arm.links[0].length, 1.5);
        QVERIFY2(ikMatchesProject(*w.lastIk(), w.document().project(), &why), why.c_str());
        QCOMPARE(w.lastIk()->result.worstError(), longer);
        QVERIFY(w.statusSummary().contains(QString::number(longer, 'e', 2)));
        w.document().markSaved();
    }

    void anExportThatCannotBeDoneSaysWhyAndAStaleOneAsks()
    {
        QTemporaryDir dir;
        ScriptedDialogs d;
        MainWindow w(&d);
        w.show();
        useSmallPkm(w);
        // Nothing planned: a message, no file, and no file name asked for from the menu.
        const QString plan = dir.filePath("plan.csv");
        QVERIFY(!w.exportPlanCsv(plan));
        QVERIFY(!QFile::exists(plan));
        QVERIFY2(!d.errors.isEmpty() && d.errors.last().contains("no plan of the planar PKM"), qPrintable(d.errors.join('|')));
        // A stale plan: asked first; declined, nothing is written.
        QVERIFY(runAndWait(w, "planIpopt"));
        w.document().edit("iota", [](Project& p) { p.robotCase<PlanarPkmCase>().settings.weights.iota = 2.0; });
        d.askAnswer = false;
        QVERIFY(!w.exportPlanCsv(plan));
        QVERIFY(!QFile::exists(plan) && !d.questions.isEmpty() && d.questions.last().contains("stale"));
        // Accepted, the file says in its first line what it is.
        d.askAnswer = true;
        QVERIFY(w.exportPlanCsv(plan));
        const std::string text = readFileText(plan.toStdString());
        QVERIFY2(text.rfind("# stale", 0) == 0, text.substr(0, 80).c_str());
        QVERIFY(text.find("\nk,t,h,x,y") != std::string::npos);
        // Current again (undo): written as the CLI writes it, no label.
        w.action("undo")->trigger();
        QVERIFY(w.exportPlanCsv(plan));
        QVERIFY(readFileText(plan.toStdString()).rfind("k,t,h,x,y", 0) == 0);
        w.document().markSaved();
    }

    void compareShowsBothSolversOnEveryPlanPlotAndInTheTable()
    {
        ScriptedDialogs d;
        MainWindow w(&d);
        w.show();
        useSmallPkm(w);
        QVERIFY(runAndWait(w, "compare"));
        const auto al = w.lastPlan(PlannerKind::AugmentedLagrangian), ipopt = w.lastPlan(PlannerKind::Ipopt);
        QVERIFY(al && ipopt);
        auto names = [&w](const char* panel) {
            QStringList out;
            QCustomPlot* plot = w.plots().panel(panel)->plot();
            for (int g = 0; g < plot->graphCount(); ++g) out << plot->graph(g)->name();
            return out.join('|');
        };
        for (const char* panel : {"Torques", "Power and energy", "Timing"}) {
            const QString n = names(panel);
            QVERIFY2(n.contains("(AL)") && n.contains("(Ipopt)"), qPrintable(QString(panel) + ": " + n));
        }
        // The table: the three planners' columns, T as each plan has it.
        auto* table = w.findChild<QTableWidget*>("comparisonTable");
        const auto ipm = w.lastPlan(PlannerKind::InteriorPoint);
        QVERIFY(table && ipm && ipm->robot == al->robot);
        QCOMPARE(table->horizontalHeaderItem(1)->text(), QString("interior point"));
        QCOMPARE(table->item(0, 2)->text(), QString("optimal"));
        QCOMPARE(table->item(1, 0)->text(), QString::number(al->travelTime, 'f', 4));
        QCOMPARE(table->item(1, 1)->text(), QString::number(ipm->travelTime, 'f', 4));
        QCOMPARE(table->item(1, 2)->text(), QString::number(ipopt->travelTime, 'f', 4));
        QCOMPARE(table->item(4, 2)->text(), QString::number(ipopt->work, 'f', 3));
        QVERIFY(table->item(7, 0)->text().contains("inner"));
        QCOMPARE(table->item(7, 1)->text(), QString::number(ipm->result.iterations));
        QVERIFY2(w.statusSummary().contains("interior point"), qPrintable(w.statusSummary()));
        QVERIFY(table->verticalHeaderItem(5)->text().contains("[N]"));
        // Ipopt's iterations on their own axis.
        QCustomPlot* c = w.plots().panel("Convergence")->plot();
        QVERIFY(c->graph(1)->keyAxis() == c->xAxis2 && c->graph(0)->keyAxis() == c->xAxis);
        // Each axis spans its own solver's iterations (the AL's inner ones below, Ipopt's above).
        QVERIFY(c->xAxis2->range().upper >= ipopt->result.iterations && c->xAxis->range().upper >= al->result.innerIterations);
        // A plan alone empties the table: two plans of different set-ups are never side by side.
        w.document().edit("iota", [](Project& p) { p.robotCase<PlanarPkmCase>().settings.weights.iota = 2.0; });
        QVERIFY(runAndWait(w, "planIpopt"));
        QVERIFY(!table->item(0, 0));
        w.document().markSaved();
    }

    void aSavedProjectReopensWithItsPlansAndTheirStaleState()
    {
        // Planned, saved, reopened in a fresh window: the plans are there at once, without solving,
        // the same CSV, plots drawn; a plan saved after an edit reopens stale, with the numbers it had.
        QTemporaryDir dir;
        const QString file = dir.filePath("kept.json"), staleFile = dir.filePath("stale.json");
        QString planned;
        {
            ScriptedDialogs d;
            MainWindow w(&d);
            w.show();
            useSmallPkm(w);
            QVERIFY(runAndWait(w, "compare"));
            planned = QString::fromStdString(planCsvText(w.document().project(), *w.shownRun()));
            QVERIFY(w.saveProjectAs(file));
            w.document().edit("iota", [](Project& p) { p.robotCase<PlanarPkmCase>().settings.weights.iota = 2.0; });
            QVERIFY(w.planIsStale());
            QVERIFY(w.saveProjectAs(staleFile));
        }
        {
            ScriptedDialogs d;
            MainWindow w(&d);
            w.show();
            QVERIFY(w.openProject(file));
            QVERIFY2(w.statusSummary().contains("Restored from the project without solving"), qPrintable(w.statusSummary()));
            QVERIFY(!w.planIsStale());
            QVERIFY(w.shownRun() && w.lastPlan(PlannerKind::Ipopt) && w.lastPlan(PlannerKind::InteriorPoint));
            QCOMPARE(QString::fromStdString(planCsvText(w.document().project(), *w.shownRun())), planned);
            QCustomPlot* torques = w.plots().panel("Torques")->plot();
            QVERIFY(torques->graphCount() > 0 && torques->graph(0)->dataCount() > 0);
            auto* table = w.findChild<QTableWidget*>("comparisonTable");
            QVERIFY2(table && table->item(0, 2), "the Compare table comes back with the Compare");
            QVERIFY(noteOf(w, "Torques").isEmpty());
            // Exported from the reopened window: the same file as before.
            const QString out = dir.filePath("again.csv");
            QVERIFY(w.exportPlanCsv(out));
            QCOMPARE(QString::fromStdString(readFileText(out.toStdString())), planned);
        }
        {
            ScriptedDialogs d;
            MainWindow w(&d);
            w.show();
            QVERIFY(w.openProject(staleFile));
            QVERIFY(w.planIsStale());
            QVERIFY(noteOf(w, "Torques").contains("stale"));
            QVERIFY2(w.statusSummary().contains("stale"), qPrintable(w.statusSummary()));
            // The plan as it was planned (iota 1), not re-evaluated with the edited weight.
            QCOMPARE(QString::fromStdString(planCsvText(w.document().project(), *w.shownRun())), planned);
            w.action("undo")->trigger();  // nothing to undo in a freshly opened file: still stale
            QVERIFY(w.planIsStale());
        }
    }

    void aBrokenSavedPlanSaysSoAndTheProjectStillOpens()
    {
        QTemporaryDir dir;
        Project p = loadProject("pkm-line");
        p.results["plans"] = QJsonObject{{"inputs", projectToJson(p)}, {"runs", QJsonArray{QJsonObject{{"robot", "planar-pkm"}}}}};
        const QString file = dir.filePath("broken.json");
        saveProjectFile(p, file.toStdString());
        ScriptedDialogs d;
        MainWindow w(&d);
        w.show();
        QVERIFY(w.openProject(file));
        QVERIFY(!w.shownRun());
        QVERIFY2(w.statusSummary().contains("could not be read") && w.statusSummary().contains("results.plans.runs[0].solver"),
                 qPrintable(w.statusSummary()));
    }

    void aUniformRodsInertiaFollowsItsLengthUnlessSetByHand()
    {
        ScriptedDialogs d;
        MainWindow w(&d);
        w.show();
        QAbstractItemModel* links = w.findChild<QTableView*>("linkTable")->model();
        const auto link = [&w] { return w.document().project().robotCase<SerialArmCase>().scenario.arm.links[0]; };
        QVERIFY(links->setData(links->index(0, widgets::LinkTableModel::Length), "600", Qt::EditRole));  // mm
        QCOMPARE(link().length, 0.6);
        QVERIFY(std::abs(link().inertia - link().mass * 0.36 / 12.0) < 1e-15);
        QVERIFY(links->setData(links->index(0, widgets::LinkTableModel::Inertia), "0.05", Qt::EditRole));
        QVERIFY(links->setData(links->index(0, widgets::LinkTableModel::Length), "400", Qt::EditRole));
        QCOMPARE(link().inertia, 0.05);  // set by hand: kept
        w.document().markSaved();
    }

    void theCanvasFitsToViewAndReadsOutTheCursor()
    {
        ScriptedDialogs d;
        MainWindow w(&d);
        w.resize(1400, 900);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        auto* view = qobject_cast<widgets::CanvasView*>(w.canvas());
        QVERIFY(view);
        const double fitted = view->pixelsPerMetre();
        const QPointF at(view->width() / 2.0, view->height() / 2.0);
        QWheelEvent zoom(at, view->mapToGlobal(at), QPoint(), QPoint(0, 480), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(view, &zoom);
        QVERIFY(view->pixelsPerMetre() != fitted);
        w.action("fitCanvas")->trigger();
        QCOMPARE(view->pixelsPerMetre(), fitted);
        // The cursor's world position, in mm, in the status bar.
        const QPointF screen = view->toScreen({0.25, 0.5});
        QMouseEvent move(QEvent::MouseMove, screen, view->mapToGlobal(screen), Qt::NoButton, Qt::NoButton, Qt::NoModifier);
        QApplication::sendEvent(view, &move);
        QCOMPARE(w.findChild<QLabel*>("cursorPosition")->text(), QString("x 250.0 mm, y 500.0 mm"));
    }

    void theArmsCanvasFollowsAPathThatLeavesTheViewUnlessTheUserChoseIt()
    {
        ScriptedDialogs d;
        MainWindow w(&d);
        w.resize(1400, 900);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        auto* canvas = w.findChild<widgets::ArmCanvas*>();
        QVERIFY(canvas && canvas->isVisible());
        const auto allInView = [canvas] {
            const QRectF visible = canvas->visibleWorld();
            for (const QPointF& p : canvas->pathPoints())
                if (!visible.contains(p)) return false;
            return !canvas->pathPoints().isEmpty();
        };
        QVERIFY(allInView());
        // The circle moved far off (beyond the fitted view): the canvas brings it back whole.
        w.document().edit("centre", [](Project& p) { p.robotCase<SerialArmCase>().scenario.pathSpec.centre = {-1.1, -0.6}; });
        QTRY_VERIFY(canvas->pathPoints().size() > 0 && canvas->pathPoints().front().x() < -0.5);
        QVERIFY(allInView());
        // Zoomed in by the user: an edit leaves that view alone; Fit canvas shows everything again.
        const QPointF at(canvas->width() / 2.0, canvas->height() / 2.0);
        QWheelEvent zoom(at, canvas->mapToGlobal(at), QPoint(), QPoint(0, 960), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(canvas, &zoom);
        const double chosen = canvas->pixelsPerMetre();
        w.document().edit("centre", [](Project& p) { p.robotCase<SerialArmCase>().scenario.pathSpec.centre = {0.3, 0.5}; });
        QTRY_VERIFY(canvas->pathPoints().front().x() > 0.0);
        QCOMPARE(canvas->pixelsPerMetre(), chosen);
        w.action("fitCanvas")->trigger();
        QVERIFY(allInView());
        w.document().markSaved();
    }

    void messagesAndTooltipsNameTheFieldAsTheEditorsShowIt()
    {
        ScriptedDialogs d;
        MainWindow w(&d);
        w.show();
        QAbstractItemModel* links = w.findChild<QTableView*>("linkTable")->model();
        QVERIFY(links->setData(links->index(0, widgets::LinkTableModel::Length), "-5", Qt::EditRole));
        // The label first, as the message reads; the file's key at the end (the tooltip has it whole).
        const QString status = w.findChild<QLabel*>("validationStatus")->toolTip();
        QVERIFY2(status.startsWith("Cannot run: link 1 length must be > 0") && status.endsWith("(serial-arm.robot.links[0].length)"), qPrintable(status));
        w.action("undo")->trigger();
        w.document().edit("limit", [](Project& p) { p.robotCase<SerialArmCase>().planning.torqueLimit = -1.0; });
        const QString limit = w.findChild<QLabel*>("validationStatus")->toolTip();
        QVERIFY2(limit.startsWith("Cannot run: Torque limit must be > 0") && limit.endsWith("(serial-arm-planning.torque_limit)"), qPrintable(limit));
        w.action("undo")->trigger();
        // A field's tooltip: its help, the unit typed and the unit kept, the file's key.
        const QString tip = w.form("armPlanning")->editor("serial-arm-planning.max_joint_speed")->toolTip();
        QVERIFY2(tip.contains("deg/s") && tip.contains("rad/s") && tip.contains("serial-arm-planning.max_joint_speed"), qPrintable(tip));
        // The rates' weight has its unit too (it had none, where U and iota had theirs).
        const QString q = w.form("armPlanning")->editor("serial-arm-planning.q")->toolTip();
        QVERIFY2(q.contains("s/rad²"), qPrintable(q));
        w.document().markSaved();
    }

    void theUserGuideOpensInTheWindowAndFollowsItsLinks()
    {
        ScriptedDialogs d;
        MainWindow w(&d);
        w.show();
        QVERIFY(QTest::qWaitForWindowActive(&w));  // shortcuts go to the active window
        w.canvas()->setFocus();
        QTest::keyClick(w.canvas(), Qt::Key_F1);  // Help > User guide
        auto* guide = w.findChild<QTextBrowser*>("userGuide");
        QVERIFY(guide && guide->isVisible());
        const QString text = guide->toPlainText();
        QVERIFY2(text.contains("Set-up (fresh Debian 12, as root)") && text.contains("Command line"), qPrintable(text.left(300)));
        QVERIFY2(!text.contains("## "), "the Markdown is rendered, not shown as text");
        // The screenshots it shows are there, and a link to the docs opens them in the same window.
        QVERIFY(!guide->document()->resource(QTextDocument::ImageResource, QUrl("screenshots/window.png")).isNull());
        guide->setSource(QUrl("docs/python.md"));
        QVERIFY2(guide->toPlainText().contains("VariPlan from Python"), qPrintable(guide->toPlainText().left(200)));
        QVERIFY(guide->isBackwardAvailable());
        guide->backward();
        QVERIFY(guide->toPlainText().contains("Set-up (fresh Debian 12, as root)"));
        // Asked again: the same window, not a second one.
        w.action("userGuide")->trigger();
        QCOMPARE(w.findChildren<QTextBrowser*>("userGuide").size(), 1);
    }

    void aboutNamesTheVersionAndThePapers()
    {
        ScriptedDialogs d;
        MainWindow w(&d);
        w.action("about")->trigger();
        w.action("references")->trigger();
        QCOMPARE(d.texts.size(), 2);
        QVERIFY(d.texts[0].contains(QCoreApplication::applicationVersion()) && d.texts[0].contains("Khoukhi"));
        QVERIFY(d.texts[0].contains("five-bar"));
        QVERIFY(d.texts[1].contains("CDT-P2877-05") && d.texts[1].contains("Hirakawa") && !d.texts[1].contains("shared/seeds"));
    }

    void saveAsAddsTheExtensionAndNamesTheProject()
    {
        QTemporaryDir dir;
        ScriptedDialogs d;
        MainWindow w(&d);
        w.show();
        d.nextFile = dir.filePath("p1");
        w.action("saveAs")->trigger();
        QVERIFY2(QFile::exists(dir.filePath("p1.json")), "no p1.json");
        QVERIFY(!QFile::exists(dir.filePath("p1")));
        QCOMPARE(w.document().fileName(), dir.filePath("p1.json"));
        QCOMPARE(QString::fromStdString(w.document().project().name), QString("p1"));
        QCOMPARE(QString::fromStdString(loadProject(dir.filePath("p1.json").toStdString()).name), QString("p1"));
        QVERIFY(!w.document().isModified());
        // The CLI names the project, not the built-in it started from, in its summary and its file.
        QProcess cli;
        cli.setWorkingDirectory(dir.path());
        cli.start(VARIPLAN_CLI, {"solve", "p1.json", "--method", "newton"});
        QVERIFY(cli.waitForFinished(60000) && cli.exitCode() == 0);
        QVERIFY2(cli.readAllStandardOutput().startsWith("project       p1\n"), "the summary does not name the project");
        QVERIFY(QFile::exists(dir.filePath("p1-joints.csv")));
        // Saved as another file, a name that came from the first is the new file's (it stayed "p1").
        d.nextFile = dir.filePath("p2.json");
        w.action("saveAs")->trigger();
        QCOMPARE(QString::fromStdString(loadProject(dir.filePath("p2.json").toStdString()).name), QString("p2"));
        QCOMPARE(QString::fromStdString(loadProject(dir.filePath("p1.json").toStdString()).name), QString("p1"));
    }

    void anotherRobotsResultsNeverStayOnScreen()
    {
        // A user's session (issue 22 item 1): Compare on the PKM, switch to the five-bar and the
        // hexapod, plan the five-bar, switch back: no plot, table, canvas or status line ever shows
        // another robot's result, and the PKM's plans come back as they were, current.
        ScriptedDialogs d;
        MainWindow w(&d);
        w.resize(1280, 800);
        w.show();
        QVERIFY(runAndWait(w, "solveIk"));  // the arm's IK on screen first
        useSmallPkm(w);
        QVERIFY(runAndWait(w, "compare"));
        auto* table = w.findChild<ComparisonTable*>("comparisonTable");
        QVERIFY(table && table->item(0, 0));
        const double pkmObjective = w.shownRun()->result.objective;
        QVERIFY(w.plots().panel("Convergence")->pointCount(0) > 0);
        auto nothingShown = [&](const char* robot) {
            for (const char* name : {"Torques", "Power and energy", "Timing", "Convergence", "Manipulability", "Joint angles", "Leg lengths"})
                QVERIFY2(w.plots().panel(name)->plot()->graphCount() == 0, qPrintable(QString("%1 on the %2").arg(name, robot)));
            QVERIFY2(w.plots().panel("Torques")->hint().contains("Plan (F6)"), qPrintable(w.plots().panel("Torques")->hint()));
            QVERIFY(!table->item(0, 0));
            QVERIFY(!w.shownRun());
            QVERIFY2(w.statusSummary().contains("not planned yet"), qPrintable(w.statusSummary()));
            // Nor the arm's IK point under the canvas; nor the arm's path points on an empty axis.
            const QString readOut = w.findChild<QLabel*>("playerReadOut")->text();
            QVERIFY2(!readOut.contains("worker") && !readOut.contains("error"), qPrintable(readOut));
            QCOMPARE(w.plots().panel("Manipulability")->plot()->xAxis->range().upper, 1.0);
            QCOMPARE(w.plots().panel("Torques")->plot()->yAxis->label(), w.activeRobot().forceAxis());
        };
        w.document().edit("five-bar", [](Project& p) {
            p.activate(FiveBarCase::kKind);
            p.active().setIntervals(10);
        });
        nothingShown("five-bar");
        QVERIFY(!w.findChild<widgets::FiveBarCanvas*>()->isStale());
        w.document().edit("hexapod", [](Project& p) { p.activate(GoughStewartCase::kKind); });
        nothingShown("hexapod");
        QVERIFY(!w.findChild<widgets::GoughStewartCanvas*>()->isStale());
        w.document().edit("five-bar", [](Project& p) { p.activate(FiveBarCase::kKind); });
        QVERIFY(runAndWait(w, "planInteriorPoint"));
        QCOMPARE(w.shownRun()->robot, std::string(FiveBarCase::kKind));
        // One solver ran: the convergence legend lists what is drawn, not the other solvers' empty series.
        QCustomPlot* convergence = w.plots().panel("Convergence")->plot();
        int drawn = 0;
        for (int g = 0; g < convergence->graphCount(); ++g) drawn += !convergence->graph(g)->data()->isEmpty() && !convergence->graph(g)->name().isEmpty();
        QVERIFY(drawn > 0);
        for (int i = 0; i < convergence->legend->itemCount(); ++i)
            if (auto* item = qobject_cast<QCPPlottableLegendItem*>(convergence->legend->item(i)))
                if (auto* graph = qobject_cast<QCPGraph*>(item->plottable())) QVERIFY2(!graph->data()->isEmpty(), qPrintable(graph->name()));
        // Back to the PKM: its Compare, current (nothing of it changed), its convergence drawn again.
        w.document().edit("pkm", [](Project& p) { p.activate(PlanarPkmCase::kKind); });
        QVERIFY(w.shownRun() && w.shownRun()->robot == PlanarPkmCase::kKind);
        QCOMPARE(w.shownRun()->result.objective, pkmObjective);
        QVERIFY(!w.planIsStale());
        QVERIFY(!w.findChild<widgets::PlanarPkmCanvas*>()->isStale());
        QVERIFY(noteOf(w, "Torques").isEmpty());
        QVERIFY(table->item(0, 0) && !table->isStale());
        QVERIFY(w.plots().panel("Convergence")->pointCount(0) > 0);
        QVERIFY2(w.statusSummary().contains("optimal"), qPrintable(w.statusSummary()));
        // The arm: its IK again, no plan of a PKM on its plots or canvas.
        w.document().edit("arm", [](Project& p) { p.activate(SerialArmCase::kKind); });
        QCOMPARE(w.plots().panel("Torques")->plot()->graphCount(), 0);
        QVERIFY(w.plots().panel("Joint angles")->pointCount(0) > 0);
        QVERIFY(!w.findChild<widgets::ArmCanvas*>()->isStale());
        // Saved and reopened: both robots' plans come back.
        QTemporaryDir dir;
        QVERIFY(w.saveProjectAs(dir.filePath("two.json")));
        MainWindow again(&d);
        again.show();
        QVERIFY(again.openProject(dir.filePath("two.json")));
        QVERIFY(waitForRuns(again));
        again.document().edit("pkm", [](Project& p) { p.activate(PlanarPkmCase::kKind); });
        QVERIFY(again.shownRun() && again.shownRun()->robot == PlanarPkmCase::kKind && !again.planIsStale());
        QVERIFY(again.plots().panel("Convergence")->pointCount(0) > 0);  // kept with the plan
        again.document().edit("five-bar", [](Project& p) { p.activate(FiveBarCase::kKind); });
        QVERIFY(again.shownRun() && again.shownRun()->robot == FiveBarCase::kKind && !again.planIsStale());
    }

    void aStalePlanIsMarkedOnEveryPlotItDrewAndInTheTable()
    {
        ScriptedDialogs d;
        MainWindow w(&d);
        w.show();
        useSmallPkm(w);
        QVERIFY(runAndWait(w, "compare"));
        w.document().edit("mass", [](Project& p) { p.robotCase<PlanarPkmCase>().pkm.endEffectorMass = 25.0; });
        for (const char* name : {"Torques", "Power and energy", "Timing", "Convergence", "Manipulability"})
            QVERIFY2(noteOf(w, name).contains("stale"), name);
        auto* table = w.findChild<ComparisonTable*>("comparisonTable");
        QVERIFY(table->isStale() && table->horizontalHeaderItem(0)->text().contains("stale"));
        w.action("undo")->trigger();
        QVERIFY(noteOf(w, "Convergence").isEmpty() && !table->isStale());
    }

    void ctrlZRightAfterAFieldsReturnUndoesTheDocument()
    {
        // Typed, Return, Ctrl+Z with the cursor still in the field: the document undoes (the plan
        // current again) and the field shows the value undone to; leaving the field edits nothing.
        ScriptedDialogs d;
        MainWindow w(&d);
        w.show();
        QApplication::setActiveWindow(&w);
        useSmallPkm(w);
        QVERIFY(runAndWait(w, "planIpopt"));
        auto* mass = w.findChild<QLineEdit*>("planar-pkm.robot.end_effector_mass");
        QVERIFY(mass);
        const QString before = mass->text();
        mass->setFocus();
        mass->selectAll();
        QTest::keyClicks(mass, "25");
        QTest::keyClick(mass, Qt::Key_Return);
        QCOMPARE(w.document().project().robotCase<PlanarPkmCase>().pkm.endEffectorMass, 25.0);
        QVERIFY(w.planIsStale());
        const int steps = w.document().undoStack()->index();
        QTest::keyClick(mass, Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(w.document().project().robotCase<PlanarPkmCase>().pkm.endEffectorMass, 20.0);
        QCOMPARE(mass->text(), before);
        QVERIFY(!w.planIsStale());
        QCOMPARE(w.document().undoStack()->index(), steps - 1);
        mass->clearFocus();  // leaving the field: no edit of the value it shows
        QCOMPARE(w.document().undoStack()->index(), steps - 1);
        // Redo from the field too; while typing, Ctrl+Z is the field's own.
        mass->setFocus();
        QTest::keyClick(mass, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
        QCOMPARE(w.document().project().robotCase<PlanarPkmCase>().pkm.endEffectorMass, 25.0);
        QCOMPARE(mass->text(), QString("25"));
        QTest::keyClicks(mass, "0");
        QTest::keyClick(mass, Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(mass->text(), QString("25"));
        QCOMPARE(w.document().project().robotCase<PlanarPkmCase>().pkm.endEffectorMass, 25.0);
    }

    void aPassageLabelIsNeverHiddenUnderAnotherMarker()
    {
        // P3 right where P2's label usually goes: the label moves to a free side.
        ScriptedDialogs d;
        MainWindow w(&d);
        w.resize(1280, 800);
        w.show();
        w.document().edit("pkm", [](Project& p) { p = loadProject("pkm-passage"); });
        auto* canvas = w.findChild<widgets::PlanarPkmCanvas*>();
        QVERIFY(canvas && canvas->isVisible());
        const QPointF p2 = canvas->passages().isEmpty() ? canvas->start() : canvas->passages().front();
        const QPointF p3 = canvas->toWorld(canvas->toScreen(p2) + QPointF(14, -14));
        w.document().edit("passages", [&](Project& p) {
            auto& passages = p.robotCase<PlanarPkmCase>().settings.passages;
            passages.clear();
            passages.emplace_back(Eigen::Vector2d(canvas->toWorld(canvas->toScreen(p2) + QPointF(-80, 0)).x(), p2.y()));
            passages.emplace_back(Eigen::Vector2d(p2.x(), p2.y()));
            passages.emplace_back(Eigen::Vector2d(p3.x(), p3.y()));
        });
        QCOMPARE(canvas->passages().size(), qsizetype(3));
        for (int k = 0; k < 3; ++k) {
            const QRectF label = canvas->labelRect(widgets::TaskPointCanvas::Handle::Passage, k);
            for (int j = 0; j < 3; ++j) {
                const QPointF c = canvas->toScreen(canvas->passages()[j]);
                const double dx = std::max({label.left() - c.x(), 0.0, c.x() - label.right()});
                const double dy = std::max({label.top() - c.y(), 0.0, c.y() - label.bottom()});
                QVERIFY2(std::hypot(dx, dy) >= 7.0, qPrintable(QString("P%1's label over P%2's marker").arg(k + 1).arg(j + 1)));
            }
        }
    }

    void theCanvasLegendListsOnlyTheRegionsInView()
    {
        ScriptedDialogs d;
        MainWindow w(&d);
        w.resize(1280, 800);
        w.show();
        useSmallPkm(w);
        auto* canvas = w.findChild<widgets::PlanarPkmCanvas*>();
        canvas->fitAll();
        // The seed machine's singular regions lie outside the box and its border: none is listed
        // (the legend used to list both whatever was shaded).
        QCOMPARE(canvas->legend(), QStringList{"workspace box"});
        // The paper's type-2 condition (a leg vertical) shades part of the box: listed, with the box.
        w.document().edit("type2", [](Project& p) { p.robotCase<PlanarPkmCase>().settings.type2Condition = Type2Condition::LegVertical; });
        QVERIFY(canvas->shadedFraction(2) > 0.0);
        const QStringList whole = canvas->legend();
        QVERIFY2(whole.size() == 2 && whole.front().contains("type-2") && whole.back() == "workspace box", qPrintable(whole.join("|")));
        // Looking well above the machine, nothing shaded is in view: only the box is listed.
        canvas->setView({QPointF(0.0, 5.0), 2000.0});
        QCOMPARE(canvas->legend(), QStringList{"workspace box"});
        canvas->fitAll();
        QCOMPARE(canvas->legend(), whole);
    }

    void aPointPlacedWithTheMouseHasTheViewsResolution()
    {
        ScriptedDialogs d;
        MainWindow w(&d);
        w.resize(1280, 800);
        w.show();
        useSmallPkm(w);
        auto* canvas = w.findChild<widgets::PlanarPkmCanvas*>();
        canvas->fitAll();
        const QPoint from = canvas->toScreen(canvas->target()).toPoint();
        QTest::mousePress(canvas, Qt::LeftButton, {}, from);
        QMouseEvent move(QEvent::MouseMove, QPointF(from + QPoint(-13, 7)), canvas->mapToGlobal(QPointF(from + QPoint(-13, 7))), Qt::NoButton,
                         Qt::LeftButton, {});
        QApplication::sendEvent(canvas, &move);
        QTest::mouseRelease(canvas, Qt::LeftButton, {}, from + QPoint(-13, 7));
        const Eigen::VectorXd target = w.document().project().robotCase<PlanarPkmCase>().settings.target;
        const double step = std::pow(10.0, std::floor(std::log10(1.0 / canvas->pixelsPerMetre())));
        QVERIFY2(std::abs(target[0] - canvas->target().x()) < 1e-15 && target[0] != 0.0, "the drag moved the target");
        for (int c = 0; c < 2; ++c)
            QVERIFY2(std::abs(target[c] / step - std::round(target[c] / step)) < 1e-6, qPrintable(QString::number(target[c], 'g', 17)));
        // As the editor shows it: no run of digits past the view's resolution.
        auto* field = w.findChild<QLineEdit*>("planar-pkm.planning.target[0]");
        QVERIFY(field);
        QVERIFY2(!field->text().contains('.') || field->text().section('.', 1).size() <= 1, qPrintable(field->text()));
    }

    void aPlotsLegendGoesWhereItCoversNoData()
    {
        widgets::PlotPanel panel("legend test", "x", "y");
        panel.resize(700, 400);
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        QVector<double> x, up, top;
        for (int i = 0; i <= 100; ++i) {
            x << i;
            up << i;      // the diagonal: the top-left and bottom-right corners are free
            top << 100.0;  // along the top, with one point at the bottom
        }
        panel.graph(0, "rising", Qt::blue);
        panel.setData(0, x, up);
        panel.refresh();
        panel.plot()->replot();
        const Qt::Alignment a = panel.plot()->axisRect()->insetLayout()->insetAlignment(0);
        QVERIFY2(a == (Qt::AlignTop | Qt::AlignLeft) || a == (Qt::AlignBottom | Qt::AlignRight), qPrintable(QString::number(a, 16)));
        QVERIFY(!panel.legendOutside());
        top[0] = 0.0;
        panel.setData(0, x, top);
        panel.refresh();
        QVERIFY(panel.plot()->axisRect()->insetLayout()->insetAlignment(0) & Qt::AlignBottom);
        // Limits along the top and the bottom (as the torque plots have): no corner is free, the
        // legend goes beside the axes; back to the diagonal alone, into its corner again.
        QVector<double> floor(x.size(), 0.0);
        panel.graph(1, "limit", Qt::red);
        panel.setData(0, x, QVector<double>(x.size(), 100.0));
        panel.setData(1, x, floor);
        panel.refresh();
        QVERIFY(panel.legendOutside());
        panel.plot()->replot();
        const QRect legend = panel.plot()->legend->outerRect(), axes = panel.plot()->axisRect()->rect();
        QVERIFY2(legend.left() >= axes.right(), "the legend's column is beside the axes");
        panel.plot()->removeGraph(1);
        panel.setData(0, x, up);
        panel.refresh();
        QVERIFY(!panel.legendOutside());
        panel.plot()->replot();
        QVERIFY(panel.plot()->axisRect()->rect().contains(panel.plot()->legend->outerRect()));
    }

    void aMalformedPathCsvIsRefusedWithItsLineAndThePathKept()
    {
        QTemporaryDir dir;
        ScriptedDialogs d;
        MainWindow w(&d);
        w.show();
        const QString bad = dir.filePath("bad.csv");
        QFile f(bad);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("0.2,0.6\n0.5,abc\n0.7,0.4\n");
        f.close();
        const PathSpec before = w.document().project().robotCase<SerialArmCase>().scenario.pathSpec;
        const int steps = w.document().undoStack()->index();
        d.nextFile = bad;
        w.action("importCsv")->trigger();
        QVERIFY2(!d.errors.isEmpty() && d.errors.last().contains("bad.csv:2"), qPrintable(d.errors.join('|')));
        QCOMPARE(w.document().undoStack()->index(), steps);
        QCOMPARE(QString::fromStdString(w.document().project().robotCase<SerialArmCase>().scenario.pathSpec.type),
                 QString::fromStdString(before.type));
        QVERIFY(!w.runs().isRunning());
        // A good file: the path chooser names it (it read "drawn"), and the entry goes with it.
        const QString good = dir.filePath("good.csv");
        QFile g(good);
        QVERIFY(g.open(QIODevice::WriteOnly));
        g.write("0.2,0.6\n0.5,0.7\n0.7,0.4\n");
        g.close();
        d.nextFile = good;
        w.action("importCsv")->trigger();
        QVERIFY(waitForRuns(w));
        auto* chooser = w.findChild<QComboBox*>("pathChooser");
        QCOMPARE(chooser->currentText(), QString("CSV file"));
        w.action("undo")->trigger();
        QVERIFY(waitForRuns(w));
        QCOMPARE(chooser->currentText(), QString::fromStdString(before.type));
        QCOMPARE(chooser->findText("CSV file"), -1);
    }
};

QTEST_MAIN(TestGuiTruth)
#include "test_gui_truth.moc"
