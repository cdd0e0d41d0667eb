// The window driven as a user drives it, offscreen: choosing and drawing paths, dragging and
// undoing, editing the robot with validation at the field, live and cancelled runs, superseded
// runs, save / reopen, autosave recovery, CSV exports byte-identical to the CLI's.
#include "ArmCanvas.h"
#include "GoughStewartCanvas.h"
#include "PlanarPkmCanvas.h"
#include "model/GoughStewart.h"
#include "FieldForm.h"
#include "GuiTestSupport.h"
#include "LinkTableModel.h"
#include "LiveSeries.h"
#include "PassageTableModel.h"
#include "MainWindow.h"
#include "WorkerColours.h"
#include "PlotPanel.h"
#include "WindowDriver.h"
#include "io/FileIo.h"
#include "io/JointCsv.h"
#include "model/Kinematics.h"
#include "run/ProjectRuns.h"
#include "robots/PlanarPkmCase.h"
#include "robots/SerialArmCase.h"

#include <QAbstractItemModelTester>
#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QLineEdit>
#include <QProcess>
#include <QRegularExpression>
#include <QSlider>
#include <QSpinBox>
#include <QTableView>
#include <QToolButton>
#include <QTemporaryDir>
#include <QDir>
#include <QtTest>
#include <cmath>
#include <numeric>
#include <qcustomplot.h>

using namespace variplan;
using namespace variplan::gui;

namespace {
void choosePath(MainWindow& w, const QString& name)
{
    QComboBox* c = w.findChild<QComboBox*>("pathChooser");
    const int i = c->findText(name);
    c->setCurrentIndex(i);
    emit c->activated(i);  // what a user's pick sends
}

/// A mouse move with the left button held (what a drag sends between press and release).
void dragMoveTo(QWidget* w, QPointF local)
{
    QMouseEvent move(QEvent::MouseMove, local, w->mapToGlobal(local), Qt::NoButton, Qt::LeftButton, {});
    QApplication::sendEvent(w, &move);
}

/// A small, fast, deterministic arm project (Newton, one thread).
void makeSmall(MainWindow& w, std::size_t points = 300)
{
    w.document().edit("small", [points](Project& p) {
        p.robotCase<SerialArmCase>().scenario.method = IkMethod::Newton;
        p.robotCase<SerialArmCase>().scenario.trajectory.threads = 1;
        p.robotCase<SerialArmCase>().scenario.pathSpec.count = points;
    });
}
}  // namespace

class TestGuiWorkbench : public QObject {
    Q_OBJECT
private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QVERIFY(!QFontInfo(QApplication::font()).family().isEmpty());
    }

    void linkModelPassesTheModelTester()
    {
        widgets::LinkTableModel model;
        QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
        model.setArm(SerialArm::seed000());
        model.setArm(SerialArm::uniform(5, 0.3));
        model.setIssues({{"links[1].length", "bad"}});
        QCOMPARE(model.rowCount(), 5);
        QVERIFY(model.data(model.index(1, 0), Qt::BackgroundRole).isValid());
    }

    void choosingAPathSolvesItAndThePlotsMatchAHeadlessSolve()
    {
        ScriptedDialogs d;
        MainWindow w(&d);
        w.resize(1400, 900);
        w.show();
        makeSmall(w);
        choosePath(w, "square");
        QVERIFY(waitForRuns(w));
        QCOMPARE(w.document().project().robotCase<SerialArmCase>().scenario.pathSpec.type, std::string("square"));
        const IkRun headless = runIk(w.document().project());
        QVERIFY(w.lastIk());
        QCOMPARE(w.findChild<widgets::ArmCanvas*>()->pathPoints().size(), qsizetype(300));
        auto* errors = w.plots().panel("Error and iterations");
        auto* joints = w.plots().panel("Joint angles");
        QCOMPARE(errors->pointCount(0), 300);
        for (int i = 0; i < 300; i += 17) {
            QCOMPARE(errors->value(0, i), headless.result.points[static_cast<std::size_t>(i)].error * 1e3);
            QCOMPARE(errors->value(1, i), double(headless.result.points[static_cast<std::size_t>(i)].iterations));
            QCOMPARE(joints->value(2, i), headless.result.joints(2, i) * 180.0 / M_PI);
        }
        QVERIFY(w.statusSummary().contains("300/300 solved"));
    }

    void aLiveSeriesHoldsBinsWhileRunningAndEveryPointAfterwards()
    {
        QCustomPlot plot;
        QCPGraph* g = plot.addGraph();
        widgets::LiveSeries series;
        series.begin(g, 10000, 100);  // bins of 100 points: two data points each
        QVERIFY(series.binned());
        QCOMPARE(series.binSize(), 100);
        QCOMPARE(g->dataCount(), 200);
        QVERIFY(std::isnan(g->data()->at(0)->value));
        for (int i : {250, 210, 299, 205}) series.set(i, i * 0.5);  // bin 2, in any order
        QCOMPARE(g->data()->at(4)->key, 200.0);
        QCOMPARE(g->data()->at(4)->value, 102.5);  // the bin's minimum at its first index
        QCOMPARE(g->data()->at(5)->key, 299.0);
        QCOMPARE(g->data()->at(5)->value, 149.5);  // its maximum at its last index
        QVERIFY(std::isnan(g->data()->at(6)->value));
        QCOMPARE(series.minimum(), 102.5);
        QCOMPARE(series.maximum(), 149.5);
        series.finish();
        QCOMPARE(g->dataCount(), 10000);
        QCOMPARE(g->data()->at(210)->value, 105.0);
        QVERIFY(std::isnan(g->data()->at(211)->value));
        // The next run of the same size starts from NaN again (the containers are reused).
        series.begin(g, 10000, 100);
        QCOMPARE(g->dataCount(), 200);
        series.finish();
        QVERIFY(std::isnan(g->data()->at(210)->value));
        // Small series are never binned.
        series.begin(g, 150, 100);
        QVERIFY(!series.binned());
        QCOMPARE(g->dataCount(), 150);

        // A scatter graph shows its bins as a band (one thin polyline), and its markers again at the end.
        QCPGraph* dots = plot.addGraph();
        dots->setLineStyle(QCPGraph::lsNone);
        dots->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssSquare, 3));
        dots->setPen(QPen(Qt::blue, 1.6));
        widgets::LiveSeries scatter;
        scatter.begin(dots, 10000, 100);
        QCOMPARE(dots->lineStyle(), QCPGraph::lsLine);
        QCOMPARE(dots->scatterStyle().shape(), QCPScatterStyle::ssNone);
        QCOMPARE(dots->pen().widthF(), 1.0);
        scatter.begin(dots, 10000, 100);  // a run that never finished, then a new one: still a band
        QCOMPARE(dots->lineStyle(), QCPGraph::lsLine);
        scatter.finish();
        QCOMPARE(dots->lineStyle(), QCPGraph::lsNone);
        QCOMPARE(dots->scatterStyle().shape(), QCPScatterStyle::ssSquare);
        QCOMPARE(dots->pen().widthF(), 1.6);
        QVERIFY(dots->antialiased());
        scatter.begin(dots, 150, 100);  // not binned: markers throughout
        QCOMPARE(dots->scatterStyle().shape(), QCPScatterStyle::ssSquare);
    }

    void aLargeLiveSolveEndsWithEveryPointPlotted()
    {
        ScriptedDialogs d;
        MainWindow w(&d);
        w.resize(1400, 900);
        w.show();
        makeSmall(w, 20000);
        QVERIFY(runAndWait(w, "solveIk"));
        const IkRun headless = runIk(w.document().project());
        auto* errors = w.plots().panel("Error and iterations");
        auto* joints = w.plots().panel("Joint angles");
        QCOMPARE(errors->pointCount(0), 20000);
        QCOMPARE(joints->pointCount(1), 20000);
        for (int i = 0; i < 20000; i += 997) {
            QCOMPARE(errors->value(0, i), headless.result.points[static_cast<std::size_t>(i)].error * 1e3);
            QCOMPARE(joints->value(1, i), headless.result.joints(1, i) * 180.0 / M_PI);
        }
    }

    void aPlotInAHiddenTabIsDrawnWhenShownNotDuringTheRun()
    {
        // The plot docks are tabbed: only the raised one is on screen, and only it replots while
        // a run feeds points; another is drawn once, when the user brings it forward.
        ScriptedDialogs d;
        MainWindow w(&d);
        w.resize(1400, 900);
        w.show();
        makeSmall(w, 20000);
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        auto* errors = w.plots().panel("Error and iterations");
        auto* joints = w.plots().panel("Joint angles");
        const auto onScreen = [](widgets::PlotPanel* p) { return !p->plot()->visibleRegion().isEmpty(); };
        QVERIFY(onScreen(errors));
        QVERIFY(!onScreen(joints));  // a tab behind: Qt moves it out of the window, it does not hide it
        int errorReplots = 0, jointReplots = 0;
        connect(errors->plot(), &QCustomPlot::beforeReplot, [&] { ++errorReplots; });
        connect(joints->plot(), &QCustomPlot::beforeReplot, [&] { ++jointReplots; });
        QVERIFY(runAndWait(w, "solveIk"));
        QTest::qWait(50);  // a queued replot would have run by now
        QVERIFY(errorReplots > 0);
        QCOMPARE(jointReplots, 0);
        auto* dock = qobject_cast<QDockWidget*>(joints->parentWidget());
        QVERIFY(dock);
        dock->raise();
        QTRY_VERIFY(onScreen(joints));
        QTRY_COMPARE(jointReplots, 1);  // drawn as it comes on screen, from the finished run's data
        QCOMPARE(joints->pointCount(1), 20000);
        QVERIFY(joints->plot()->yAxis->range().size() > 10.0);  // its axes follow the data (not the default 0..5)
        QTest::qWait(50);
        QCOMPARE(jointReplots, 1);  // once

        // A closed floating dock, opened again at its size, is redrawn on its first paint.
        auto* workers = w.plots().panel("Workers");
        auto* workersDock = qobject_cast<QDockWidget*>(workers->parentWidget());
        workersDock->setFloating(true);
        workersDock->resize(500, 300);
        QTRY_VERIFY(onScreen(workers));
        workersDock->close();
        QTRY_VERIFY(!workers->plot()->isVisible());
        int workerReplots = 0;
        connect(workers->plot(), &QCustomPlot::beforeReplot, [&] { ++workerReplots; });
        w.document().edit("two workers", [](Project& p) { p.robotCase<SerialArmCase>().scenario.trajectory.threads = 2; });
        QVERIFY(runAndWait(w, "solveIk"));
        QTest::qWait(50);
        QCOMPARE(workerReplots, 0);
        workersDock->show();
        QTRY_COMPARE(workerReplots, 1);
        auto* bars = qobject_cast<QCPBars*>(workers->plot()->plottable(0));
        QVERIFY(bars);
        double shares = 0.0;
        for (auto it = bars->data()->constBegin(); it != bars->data()->constEnd(); ++it) shares += it->value;
        QCOMPARE(shares, 20000.0);  // every point counted to a worker
        QVERIFY(workers->plot()->yAxis->range().upper >= bars->data()->constBegin()->value);
    }

    void pointsRecolouredOneBatchAtATimeLookAsIfRedrawnWhole()
    {
        // The canvas draws a live batch into its cached layer; the result must be the image a
        // full redraw gives (batches in path order here, so overlapping dots stack the same way).
        QVector<QPointF> path;
        for (int i = 0; i < 400; ++i) path << QPointF(0.4 + 0.3 * std::cos(i * 0.0157), 0.4 + 0.3 * std::sin(i * 0.0157));
        QVector<QRgb> colours(400);
        for (int i = 0; i < 400; ++i) colours[i] = qRgb(40 * (i / 100), 200 - 40 * (i / 100), 90);
        widgets::ArmCanvas live, whole;
        for (auto* c : {&live, &whole}) {
            c->resize(500, 400);
            c->setPath(path, false);
            c->fitAll();
        }
        live.setPointColours(QVector<QRgb>(400, 0));
        (void)live.grab();  // the layer exists, with no point drawn
        std::vector<int> indices(400);
        std::iota(indices.begin(), indices.end(), 0);
        for (std::size_t b = 0; b < 4; ++b) {
            for (std::size_t k = 100 * b; k < 100 * (b + 1); ++k) live.pointColours()[indices[k]] = colours[indices[k]];
            live.pointsRecoloured(indices, 100 * b, 100 * (b + 1));
        }
        whole.setPointColours(colours);
        const QImage a = live.grab().toImage(), b = whole.grab().toImage();
        QCOMPARE(a.size(), b.size());
        QVERIFY(a == b);
        // And a dot sits where its point is.
        const QPoint at = whole.toScreen(path[150]).toPoint();
        QCOMPARE(QColor(b.pixel(at)).rgb(), colours[150]);
    }

    void clickedWaypointsAndAFreeHandStrokeBecomeTheDrawnPath()
    {
        ScriptedDialogs d;
        MainWindow w(&d);
        w.resize(1400, 900);
        w.show();
        makeSmall(w);
        auto* canvas = w.findChild<widgets::ArmCanvas*>();
        canvas->setTool(widgets::ArmCanvas::Tool::AddWaypoints);
        for (QPointF world : {QPointF(0.3, 0.8), QPointF(0.7, 0.6), QPointF(0.6, 0.2)})
            QTest::mouseClick(canvas, Qt::LeftButton, {}, canvas->toScreen(world).toPoint());
        const PathSpec& s = w.document().project().robotCase<SerialArmCase>().scenario.pathSpec;
        QCOMPARE(s.type, std::string("polyline"));
        QCOMPARE(s.vertices.size(), std::size_t(3));
        QVERIFY(std::abs(s.vertices[1].x() - 0.7) < 3.0 / canvas->pixelsPerMetre());
        w.action("undo")->trigger();
        QCOMPARE(w.document().project().robotCase<SerialArmCase>().scenario.pathSpec.vertices.size(), std::size_t(2));
        w.action("redo")->trigger();
        QCOMPARE(w.document().project().robotCase<SerialArmCase>().scenario.pathSpec.vertices.size(), std::size_t(3));
        QVERIFY(waitForRuns(w));
        // Free-hand.
        canvas->setTool(widgets::ArmCanvas::Tool::FreeHand);
        QTest::mousePress(canvas, Qt::LeftButton, {}, canvas->toScreen({0.2, 0.5}).toPoint());
        for (int k = 1; k <= 20; ++k) {
            dragMoveTo(canvas, canvas->toScreen({0.2 + 0.02 * k, 0.5 + 0.01 * k}));
        }
        QTest::mouseRelease(canvas, Qt::LeftButton, {}, canvas->toScreen({0.6, 0.7}).toPoint());
        QVERIFY(w.document().project().robotCase<SerialArmCase>().scenario.pathSpec.vertices.size() >= 10);
        QVERIFY(waitForRuns(w));
        QCOMPARE(w.lastIk()->result.size(), std::size_t(300));
    }

    void aWaypointDragIsOneUndoStepAndReSolvesLive()
    {
        ScriptedDialogs d;
        MainWindow w(&d);
        w.resize(1400, 900);
        w.show();
        makeSmall(w, 1000);
        choosePath(w, "drawn");
        QVERIFY(waitForRuns(w));
        auto* canvas = w.findChild<widgets::ArmCanvas*>();
        const Point2 before = w.document().project().robotCase<SerialArmCase>().scenario.pathSpec.vertices[1];
        const int steps = w.document().undoStack()->count();
        const QPoint from = canvas->toScreen({before.x(), before.y()}).toPoint();
        QTest::mousePress(canvas, Qt::LeftButton, {}, from);
        for (int k = 1; k <= 10; ++k) {
            dragMoveTo(canvas, QPointF(from + QPoint(3 * k, 2 * k)));
            // Re-solved on the move, before any run: the drawn robot follows the latest path.
            QCOMPARE(w.lastIk()->path.size(), std::size_t(1000));
        }
        QTest::mouseRelease(canvas, Qt::LeftButton, {}, from + QPoint(30, 20));
        QCOMPARE(w.document().undoStack()->count(), steps + 1);
        const Point2 after = w.document().project().robotCase<SerialArmCase>().scenario.pathSpec.vertices[1];
        QVERIFY((after - before).norm() > 1e-3);
        w.action("undo")->trigger();
        QCOMPARE(w.document().project().robotCase<SerialArmCase>().scenario.pathSpec.vertices[1], before);
        w.action("redo")->trigger();
        QCOMPARE(w.document().project().robotCase<SerialArmCase>().scenario.pathSpec.vertices[1], after);
        QVERIFY(waitForRuns(w));
    }

    void passagesAreAddedEditedAndRemovedInTheirTable()
    {
        ScriptedDialogs d;
        MainWindow w(&d);
        w.resize(1400, 900);
        w.show();
        auto* robot = w.findChild<QComboBox*>("robotKind");
        robot->setCurrentIndex(1);
        emit robot->activated(1);
        QVERIFY(w.document().project().isActive<PlanarPkmCase>());
        QTableView* table = w.findChild<QTableView*>("passageTable");
        QVERIFY(table);
        QAbstractItemModelTester tester(table->model(), QAbstractItemModelTester::FailureReportingMode::QtTest);
        const std::size_t before = w.document().project().robotCase<PlanarPkmCase>().settings.passages.size();
        QTest::mouseClick(w.findChild<QToolButton*>("addPassage"), Qt::LeftButton);
        QCOMPARE(w.document().project().robotCase<PlanarPkmCase>().settings.passages.size(), before + 1);
        QCOMPARE(table->model()->rowCount(), static_cast<int>(before + 1));
        const int row = static_cast<int>(before);
        // Type a tolerance of 0 mm into the new row: stored in metres, marked, planning blocked.
        const QModelIndex cell = table->model()->index(row, widgets::PassageTableModel::Tolerance);
        QCOMPARE(table->model()->data(cell, Qt::DisplayRole).toString(), QString("1"));
        table->setCurrentIndex(cell);
        table->edit(cell);
        auto* editor = table->viewport()->findChild<QLineEdit*>();
        QVERIFY(editor);
        editor->selectAll();
        QTest::keyClicks(editor, "0");
        QTest::keyClick(editor, Qt::Key_Return);
        QTRY_COMPARE(w.document().project().robotCase<PlanarPkmCase>().settings.passages[static_cast<std::size_t>(row)].tolerance, 0.0);
        QVERIFY(table->model()->data(cell, Qt::BackgroundRole).isValid());
        QVERIFY(table->model()->data(cell, Qt::ToolTipRole).toString().contains("tolerance must be > 0"));
        QVERIFY(!w.action("planAl")->isEnabled());
        w.action("undo")->trigger();
        QCOMPARE(w.document().project().robotCase<PlanarPkmCase>().settings.passages[static_cast<std::size_t>(row)].tolerance, 1e-3);
        QVERIFY(w.action("planAl")->isEnabled());
        // The sample column takes "auto" or a stage index.
        QVERIFY(table->model()->setData(table->model()->index(row, widgets::PassageTableModel::Sample), "12", Qt::EditRole));
        QCOMPARE(w.document().project().robotCase<PlanarPkmCase>().settings.passages[static_cast<std::size_t>(row)].sample, 12);
        QVERIFY(!table->model()->setData(table->model()->index(row, widgets::PassageTableModel::X), "abc", Qt::EditRole));
        // Remove the selected passage (the first one), one undo step.
        const Eigen::VectorXd second = w.document().project().robotCase<PlanarPkmCase>().settings.passages.size() > 1
                                           ? w.document().project().robotCase<PlanarPkmCase>().settings.passages[1].position
                                           : Eigen::VectorXd();
        table->setCurrentIndex(table->model()->index(0, 0));
        QTest::mouseClick(w.findChild<QToolButton*>("removePassage"), Qt::LeftButton);
        QCOMPARE(w.document().project().robotCase<PlanarPkmCase>().settings.passages.size(), before);
        if (second.size() > 0) QCOMPARE(w.document().project().robotCase<PlanarPkmCase>().settings.passages[0].position, second);
        w.action("undo")->trigger();
        QCOMPARE(w.document().project().robotCase<PlanarPkmCase>().settings.passages.size(), before + 1);
    }

    void switchesAndChoicesEditTheProjectAsUndoableSteps()
    {
        ScriptedDialogs d;
        MainWindow w(&d);
        w.show();
        // The PKM's switches show while the PKM is the robot: choose it first, as a user does.
        auto* kind = w.findChild<QComboBox*>("robotKind");
        kind->setCurrentIndex(1);
        emit kind->activated(1);
        auto* friction = w.findChild<QCheckBox*>("pkmFriction");
        auto* actuator = w.findChild<QCheckBox*>("pkmActuator");
        QVERIFY(friction && actuator && friction->isVisible() && !w.findChild<QCheckBox*>("hexapodFriction")->isVisible());
        // The type-2 condition: the paper's (a leg vertical) shades another region than the legs-parallel one.
        auto* type2 = w.findChild<QComboBox*>("pkmType2Condition");
        QVERIFY(type2 && type2->isVisible());
        const double parallelShade = w.findChild<widgets::PlanarPkmCanvas*>()->shadedFraction(2);
        type2->setCurrentIndex(1);
        emit type2->activated(1);
        QVERIFY(w.document().project().robotCase<PlanarPkmCase>().settings.type2Condition == Type2Condition::LegVertical);
        QVERIFY(w.findChild<widgets::PlanarPkmCanvas*>()->type2Condition() == Type2Condition::LegVertical);
        QVERIFY(w.findChild<widgets::PlanarPkmCanvas*>()->shadedFraction(2) > 0.0 && w.findChild<widgets::PlanarPkmCanvas*>()->shadedFraction(2) != parallelShade);
        w.action("undo")->trigger();
        QVERIFY(w.findChild<widgets::PlanarPkmCanvas*>()->type2Condition() == Type2Condition::LegsParallel);
        QCOMPARE(w.findChild<widgets::PlanarPkmCanvas*>()->shadedFraction(2), parallelShade);
        QVERIFY(!w.document().project().robotCase<PlanarPkmCase>().pkm.friction.enabled);
        QTest::mouseClick(friction, Qt::LeftButton);
        QVERIFY(w.document().project().robotCase<PlanarPkmCase>().pkm.friction.enabled);
        QTest::mouseClick(actuator, Qt::LeftButton);
        QVERIFY(w.document().project().robotCase<PlanarPkmCase>().pkm.actuator.enabled);
        w.action("undo")->trigger();
        QVERIFY(!w.document().project().robotCase<PlanarPkmCase>().pkm.actuator.enabled);
        QVERIFY(!actuator->isChecked());
        QVERIFY(friction->isChecked());
        // The seed's objective (the arm's editors: back to the arm, as a user does): K0 stays the
        // same in SI, and its paper units follow the objective.
        kind->setCurrentIndex(0);
        emit kind->activated(0);
        const double k0 = w.document().project().robotCase<SerialArmCase>().scenario.adaptiveGain.initialGain;
        QLineEdit* gain = w.form("ik")->editor("serial-arm.solver.adaptive_gain.initial_gain");
        QCOMPARE(gain->text().toDouble(), k0 * 1e-3);
        auto* objective = w.findChild<QComboBox*>("seedObjective");
        objective->setCurrentIndex(1);
        emit objective->activated(1);
        QVERIFY(w.document().project().robotCase<SerialArmCase>().scenario.adaptiveGain.objective == DescentObjective::SquaredError);
        QCOMPARE(w.document().project().robotCase<SerialArmCase>().scenario.adaptiveGain.initialGain, k0);
        QCOMPARE(gain->text().toDouble(), k0 * 1e-6);
        auto* overshoot = w.findChild<QComboBox*>("seedOvershoot");
        overshoot->setCurrentIndex(1);
        emit overshoot->activated(1);
        QVERIFY(w.document().project().robotCase<SerialArmCase>().scenario.adaptiveGain.overshootPolicy == OvershootPolicy::Reject);
        auto* inner = w.findChild<QComboBox*>("alInner");
        auto* preconditioner = w.findChild<QComboBox*>("alPreconditioner");
        QCOMPARE(inner->currentIndex(), 0);  // the interior point's inner loop by default
        QVERIFY(!preconditioner->isEnabled());  // L-BFGS's option: greyed out for it
        inner->setCurrentIndex(2);
        emit inner->activated(2);
        QVERIFY(w.document().project().planner.al.innerSolver == AugmentedLagrangianOptions::InnerSolver::Lbfgs);
        QVERIFY(preconditioner->isEnabled());
        preconditioner->setCurrentIndex(1);
        emit preconditioner->activated(1);
        QVERIFY(w.document().project().planner.al.preconditioner == AugmentedLagrangianOptions::Preconditioner::Diagonal);
        w.action("undo")->trigger();
        w.action("undo")->trigger();
        QVERIFY(w.document().project().planner.al.innerSolver == AugmentedLagrangianOptions::InnerSolver::InteriorPoint);
        QCOMPARE(inner->currentIndex(), 0);
        QVERIFY(!preconditioner->isEnabled());
        w.action("undo")->trigger();
        w.action("undo")->trigger();  // the overshoot and the objective; the arm stays the robot
        QVERIFY(w.document().project().isActive<SerialArmCase>());
        QVERIFY(w.document().project().robotCase<SerialArmCase>().scenario.adaptiveGain.objective == DescentObjective::Distance);
        QCOMPARE(objective->currentIndex(), 0);
        QCOMPARE(gain->text().toDouble(), k0 * 1e-3);
    }

    void anInvalidLinkLengthIsMarkedAndBlocksSolving()
    {
        ScriptedDialogs d;
        MainWindow w(&d);
        w.resize(1400, 900);
        w.show();
        QTableView* table = w.findChild<QTableView*>("linkTable");
        const QModelIndex cell = table->model()->index(0, widgets::LinkTableModel::Length);
        table->setCurrentIndex(cell);
        table->edit(cell);  // what F2 or a double click does
        auto* editor = table->viewport()->findChild<QLineEdit*>();
        QVERIFY(editor);
        editor->selectAll();
        QTest::keyClicks(editor, "-5");
        QCOMPARE(editor->text(), QString("-5"));
        QTest::keyClick(editor, Qt::Key_Return);
        // The delegate commits on Return through a queued call: let the event loop run it.
        QTRY_COMPARE(w.document().project().robotCase<SerialArmCase>().scenario.arm.links[0].length, -0.005);
        QVERIFY(table->model()->data(table->model()->index(0, 0), Qt::BackgroundRole).isValid());
        QVERIFY(table->model()->data(table->model()->index(0, 0), Qt::ToolTipRole).toString().contains("links[0].length"));
        QVERIFY(!w.action("solveIk")->isEnabled());
        QVERIFY(!w.action("planAl")->isEnabled());
        // A field of a form: torque limit typed invalid, marked with the message.
        auto* form = w.form("armPlanning");
        QLineEdit* torque = form->editor("serial-arm-planning.torque_limit");
        torque->setFocus();
        torque->selectAll();
        QTest::keyClicks(torque, "-3");
        QTest::keyClick(torque, Qt::Key_Return);
        QVERIFY(form->isMarked("serial-arm-planning.torque_limit"));
        QVERIFY(form->message().contains("torque_limit"));
        w.action("undo")->trigger();
        w.action("undo")->trigger();
        QVERIFY(w.action("solveIk")->isEnabled());
        QVERIFY(!form->isMarked("serial-arm-planning.torque_limit"));
        QVERIFY(waitForRuns(w));
    }

    void cancelStopsALongRunWithinAHundredMillisecondsAndKeepsThePartialResult()
    {
        ScriptedDialogs d;
        MainWindow w(&d);
        w.show();
        w.document().edit("long", [](Project& p) {
            // The seed solver with a tiny K0 needs ~10^5 iterations a point: the run takes seconds,
            // one point a few milliseconds.
            p.robotCase<SerialArmCase>().scenario.method = IkMethod::AdaptiveGain;
            p.robotCase<SerialArmCase>().scenario.adaptiveGain.initialGain = 1e-9;
            p.robotCase<SerialArmCase>().scenario.adaptiveGain.maxIterations = 100000;
            p.robotCase<SerialArmCase>().scenario.pathSpec.count = 2000;
        });
        QVERIFY(waitForRuns(w));
        w.action("solveIk")->trigger();
        QTest::qWait(150);
        QVERIFY(w.runs().isRunning());
        // Timed to the run's end signal, which comes after the partial result is plotted (the
        // window's repaint that follows is not part of stopping; it took ~30 ms here, more under ASan).
        QElapsedTimer t;
        t.start();
        qint64 stopped = -1;
        QObject::connect(&w.runs(), &RunController::finished, [&] { stopped = t.elapsed(); });
        w.action("cancel")->trigger();
        QVERIFY(waitForRuns(w, 5000));
        QVERIFY2(stopped >= 0 && stopped < 100, qPrintable(QString("%1 ms").arg(stopped)));
        QVERIFY(w.lastIk() && w.lastIk()->result.cancelled);
        QVERIFY(w.lastIk()->result.solvedCount() < 2000);
        QVERIFY(w.statusSummary().contains("cancelled"));
    }

    void aNewRunDropsTheStaleOne()
    {
        ScriptedDialogs d;
        MainWindow w(&d);
        w.show();
        w.document().edit("long", [](Project& p) { p.robotCase<SerialArmCase>().scenario.pathSpec.count = 200000; });
        QVERIFY(waitForRuns(w));
        w.action("solveIk")->trigger();
        QTest::qWait(20);
        makeSmall(w, 250);
        w.action("solveIk")->trigger();
        QVERIFY(waitForRuns(w));
        QCOMPARE(w.lastIk()->result.size(), std::size_t(250));
        QCOMPARE(w.plots().panel("Error and iterations")->pointCount(0), 250);
    }

    void theAnimationFollowsThePlannedMotionBetweenSamples()
    {
        ScriptedDialogs d;
        MainWindow w(&d);
        w.show();
        makeSmall(w, 200);
        w.document().edit("N", [](Project& p) { p.robotCase<SerialArmCase>().planning.intervals = 10; p.robotCase<SerialArmCase>().planning.passages = 1; });
        QVERIFY(runAndWait(w, "solveIk"));
        QVERIFY(runAndWait(w, "planIpopt"));
        const auto plan = w.lastPlan(PlannerKind::Ipopt);
        const PlannedSample& s = plan->samples[3];
        const double tau = 0.4 * s.h;
        w.showAtTime(s.t + tau);
        const Eigen::VectorXd q = s.p + tau * s.w + 0.5 * tau * tau * s.v;
        const Point2 ee = forwardKinematics(w.document().project().robotCase<SerialArmCase>().scenario.arm, q);
        const QPointF drawn = w.findChild<widgets::ArmCanvas*>()->robot().back();
        QVERIFY(std::abs(drawn.x() - ee.x()) < 1e-12 && std::abs(drawn.y() - ee.y()) < 1e-12);
        // Between samples the arm is neither at sample 3 nor at sample 4.
        const Point2 at3 = forwardKinematics(w.document().project().robotCase<SerialArmCase>().scenario.arm, s.p);
        QVERIFY(std::abs(drawn.x() - at3.x()) + std::abs(drawn.y() - at3.y()) > 1e-6);
        // The play button runs it in real time.
        auto* play = w.findChild<QToolButton*>("playButton");
        play->click();
        QTest::qWait(200);
        play->click();
        QVERIFY(w.findChild<QSlider*>("scrub")->value() > 0);
    }

    void theReplayShowsTheSolversBatchesAtTheChosenPace()
    {
        ScriptedDialogs d;
        MainWindow w(&d);
        w.show();
        makeSmall(w, 1000);
        w.document().edit("dynamic", [](Project& p) {
            p.robotCase<SerialArmCase>().scenario.trajectory.scheme = WorkSharing::PointByPoint;
            p.robotCase<SerialArmCase>().scenario.trajectory.reportInterval = 25;
            p.robotCase<SerialArmCase>().scenario.trajectory.threads = 2;
        });
        QVERIFY(runAndWait(w, "solveIk"));
        auto* pace = w.findChild<QSpinBox*>("replayPace");
        pace->setValue(10);
        w.action("replay")->trigger();
        QTest::qWait(450);
        // "Replay of the recorded batches (not a solve): k of n": at 10 per second, about 4 of 40+.
        const QRegularExpression re("(\\d+) of (\\d+)");
        auto progress = [&] {
            const auto m = re.match(w.statusSummary());
            return std::pair{m.captured(1).toInt(), m.captured(2).toInt()};
        };
        QVERIFY2(w.statusSummary().contains("not a solve"), qPrintable(w.statusSummary()));
        auto [shown, total] = progress();
        QVERIFY2(total >= 40, qPrintable(w.statusSummary()));  // the solver's batches, not the feed's ticks
        QVERIFY2(shown >= 2 && shown <= 7, qPrintable(w.statusSummary()));
        pace->setValue(1000);
        QTest::qWait(300);
        std::tie(shown, total) = progress();
        QCOMPARE(shown, total);
        // At the end every point wears the colour of the worker that solved it, as after the run.
        const auto ik = w.lastIk();
        const QVector<QRgb>& colours = w.findChild<widgets::ArmCanvas*>()->pointColours();
        QCOMPARE(colours.size(), static_cast<qsizetype>(ik->result.size()));
        for (qsizetype i = 0; i < colours.size(); ++i)
            QCOMPARE(colours[i], workerColour(ik->result.points[static_cast<std::size_t>(i)].worker));
    }

    void thePlotsReadOutUnderTheCrossHair()
    {
        ScriptedDialogs d;
        MainWindow w(&d);
        w.resize(1400, 900);
        w.show();
        makeSmall(w, 300);
        QVERIFY(runAndWait(w, "solveIk"));
        auto* p = w.plots().panel("Error and iterations");
        const QRect r = p->plot()->axisRect()->rect();
        const QString text = p->crossHairAt(r.center());
        // Every series, not only the first: the error and the iterations at the nearest path point.
        QVERIFY2(text.contains("path point = ") && text.contains("error [mm]: ") && text.contains("iterations: "), qPrintable(text));
    }

    void aBrokenFileLeavesTheProjectAsItWas()
    {
        QTemporaryDir dir;
        const QString broken = dir.filePath("broken.json");
        QFile f(broken);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("{\"format\": \"variplan-project\", \"version\": 1, \"robot_kind\": \"delta\"}");
        f.close();
        ScriptedDialogs d;
        MainWindow w(&d);
        w.show();
        w.document().edit("Name", [](Project& p) { p.name = "kept"; });
        const QString title = w.windowTitle();
        d.nextFile = broken;
        w.action("open")->trigger();
        QCOMPARE(d.errors.size(), 1);
        QVERIFY2(d.errors[0].contains("robot_kind") && d.errors[0].contains("gough-stewart"), qPrintable(d.errors[0]));
        QCOMPARE(w.document().project().name, std::string("kept"));
        QCOMPARE(w.windowTitle(), title);
    }

    void saveReopenAndExportMatchTheCli()
    {
        QTemporaryDir dir;
        ScriptedDialogs d;
        MainWindow w(&d);
        w.show();
        makeSmall(w, 200);
        w.document().edit("N", [](Project& p) { p.robotCase<SerialArmCase>().planning.intervals = 10; p.robotCase<SerialArmCase>().planning.passages = 1; });
        QVERIFY(runAndWait(w, "solveIk"));
        QVERIFY(runAndWait(w, "planIpopt"));
        const QString project = dir.filePath("session.json");
        d.nextFile = project;
        w.action("saveAs")->trigger();
        QVERIFY(!w.document().isModified());
        const QString joints = dir.filePath("gui-joints.csv"), plan = dir.filePath("gui-plan.csv");
        QVERIFY(w.exportJointsCsv(joints));
        QVERIFY(w.exportPlanCsv(plan));
        QProcess cli;
        cli.start(VARIPLAN_CLI, {"solve", project, "--out", dir.filePath("cli-joints.csv")});
        QVERIFY(cli.waitForFinished(60000) && cli.exitCode() == 0);
        cli.start(VARIPLAN_CLI, {"plan", project, "--solver", "ipopt", "--out", dir.filePath("cli-plan.csv")});
        QVERIFY(cli.waitForFinished(60000) && cli.exitCode() == 0);
        QCOMPARE(readFileText(joints.toStdString()), readFileText(dir.filePath("cli-joints.csv").toStdString()));
        QCOMPARE(readFileText(plan.toStdString()), readFileText(dir.filePath("cli-plan.csv").toStdString()));
        // Reopen in a fresh window: the same document (and, in its results, the plan on screen,
        // shown again without solving: the same CSV).
        MainWindow again(&d);
        QVERIFY(again.openProject(project));
        Project reopened = again.document().project();
        QVERIFY(reopened.results.contains("plans"));
        reopened.results = {};
        QCOMPARE(projectJsonText(reopened), projectJsonText(w.document().project()));
        QVERIFY(waitForRuns(again));
        QVERIFY(again.shownRun() && !again.planIsStale());
        QCOMPARE(planCsvText(again.document().project(), *again.shownRun()), readFileText(plan.toStdString()));
        // Plots export as PNG and PDF.
        const QStringList files = w.exportPlots(dir.filePath("plots"));
        int withData = 0;  // the robot on screen's plots that hold data (an empty one's file would show its hint alone)
        for (const QString& tab : w.activeRobot().plotTabs()) withData += w.plots().panel(tab)->hasData();
        QVERIFY(withData >= 4);
        QCOMPARE(files.size(), 2 * withData);  // the robot on screen's
    }

    void anAutosaveIsRecoveredAfterACrash()
    {
        QTemporaryDir dir;
        ScriptedDialogs d;
        {
            // A session that "crashes": it edits, autosaves, and never ends cleanly.
            auto* crashed = new MainWindow(&d, dir.path());
            crashed->offerRecovery();
            crashed->document().edit("payload", [](Project& p) { p.robotCase<SerialArmCase>().scenario.arm.payloadMass = 1.25; });
            QCOMPARE(QDir(dir.path()).entryList({"autosave-*.variplan.json"}).size(), 1);
            crashed->runs().waitForIdle();
            delete crashed;  // the destructor is not closeEvent: the autosave stays behind, without its lock
        }
        d.recoverAnswer = true;
        MainWindow w(&d, dir.path());
        w.offerRecovery();
        QCOMPARE(w.document().project().robotCase<SerialArmCase>().scenario.arm.payloadMass, 1.25);
        QVERIFY(w.document().isModified());
        // The recovered work is this session's autosave until the next edit (a second crash kept it).
        QCOMPARE(QDir(dir.path()).entryList({"autosave-*.variplan.json"}).size(), 1);
        w.close();  // clean exit: the autosave and lock go
        QVERIFY2(QDir(dir.path()).entryList(QDir::Files).isEmpty(), qPrintable(QDir(dir.path()).entryList(QDir::Files).join(", ")));
    }

    // A second window open beside the first (session 24's user): the first one's autosave is a live
    // session's, not a crash's, and is not offered; each keeps its own autosave.
    void aSecondWindowDoesNotOfferTheFirstOnesWork()
    {
        QTemporaryDir dir;
        ScriptedDialogs d;
        d.recoverAnswer = true;
        MainWindow first(&d, dir.path());
        first.offerRecovery();
        first.document().edit("payload", [](Project& p) { p.robotCase<SerialArmCase>().scenario.arm.payloadMass = 1.25; });
        first.runs().waitForIdle();
        MainWindow second(&d, dir.path());
        second.offerRecovery();
        QVERIFY(second.document().project().robotCase<SerialArmCase>().scenario.arm.payloadMass != 1.25);
        QVERIFY(!second.document().isModified());
        second.document().edit("payload", [](Project& p) { p.robotCase<SerialArmCase>().scenario.arm.payloadMass = 2.5; });
        second.runs().waitForIdle();
        QCOMPARE(QDir(dir.path()).entryList({"autosave-*.variplan.json"}).size(), 2);
        QCOMPARE(QDir(dir.path()).entryList({"session-*.lock"}).size(), 2);
        second.close();
        first.close();
        QVERIFY(QDir(dir.path()).entryList(QDir::Files).isEmpty());
    }
};

QTEST_MAIN(TestGuiWorkbench)
#include "test_gui_workbench.moc"
