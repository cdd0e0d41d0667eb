#include "MainWindow.h"

#include "CanvasView.h"
#include "ComparisonTable.h"
#include "WindowExports.h"
#include "FieldForm.h"
#include "InputGuard.h"
#include "NarrowDocks.h"
#include "RunStatusBar.h"
#include "StatusSummary.h"
#include "StudyController.h"
#include "robots/RobotRegistry.h"

#include <QAction>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFileInfo>
#include <QMenu>
#include <QMenuBar>
#include <QRegularExpression>
#include <QScrollArea>
#include <QScreen>
#include <QSettings>
#include <QStackedWidget>
#include <QStatusBar>
#include <QTabBar>
#include <QTimer>
#include <QVBoxLayout>

namespace variplan::gui {

MainWindow::MainWindow(Dialogs* dialogs, const QString& autosaveDir, QWidget* parent)
    : QMainWindow(parent), ownDialogs_(dialogs ? nullptr : new Dialogs), dialogs_(dialogs ? dialogs : ownDialogs_.get()),
      ikFollower_(doc_, runs_,
                  {[this] { return ikOnScreen() != nullptr; }, [this] { return ik_ != nullptr; }, [this] { solveIk(); }})
{
    setObjectName("mainWindow");
    setWindowTitle("VariPlan");
    robots_ = makeRobotWorkbenches(doc_);
    canvasStack_ = new QStackedWidget;
    for (const auto& r : robots_) canvasStack_->addWidget(r->canvas());
    auto* central = new QWidget;
    auto* v = new QVBoxLayout(central);
    v->setContentsMargins(0, 0, 0, 0);
    v->addWidget(canvasStack_, 1);
    player_ = new MotionPlayer(doc_, [this]() -> RobotWorkbench& { return activeRobot(); },
                               [this] { return planStale_ ? nullptr : shownRun(); }, [this] { return ikForPlayer(); });
    for (const auto& r : robots_)
        for (QWidget* extra : r->playerWidgets()) {
            extra->setProperty("robotKind", QString::fromStdString(r->kind()));
            player_->addToRow(extra);
        }
    v->addWidget(player_);
    setCentralWidget(central);

    editors_ = new ProjectEditors(doc_, robots_, this);
    files_ = new ProjectFiles(doc_, *dialogs_, this);
    exports_ = std::make_unique<WindowExports>(
        this, *dialogs_, doc_, *files_, plots_,
        WindowExports::Window{[this] { return shownRun(); }, [this] { return ik_; }, [this] { return planStale_; },
                              [this]() -> RobotWorkbench& { return activeRobot(); }, [this] { showAt(player_->position()); },
                              [this](const QString& m) { summary_->setText(m); },
                              [this]() -> const StudyResults& { return studies_->results(); }});
    studies_ = new StudyController(doc_, runs_, plots_, *dialogs_, this);
    connect(studies_, &StudyController::status, this, [this](const QString& m) { summary_->setText(m); });
    // A saved project keeps the plans and studies on screen, with the inputs they were computed from.
    files_->setResultsWriter([this](Project& p) { storeResults(p); });
    connect(files_, &ProjectFiles::status, this, [this](const QString& m) {
        summary_->setText(m);
        fileStatusLine_ = m;
    });
    connect(files_, &ProjectFiles::opened, this, &MainWindow::onProjectOpened);
    connect(files_, &ProjectFiles::saved, this, &MainWindow::refreshTitle);  // a save changes no result's inputs
    buildActions();
    buildDocks();

    // The status bar follows the runs itself (started, progress, finished); the window says the rest.
    statusBar_ = new RunStatusBar(statusBar(), runs_, this);
    summary_ = statusBar_->summary();
    for (const auto& r : robots_)
        if (auto* view = qobject_cast<widgets::CanvasView*>(r->canvas()))
        {
            connect(view, &widgets::CanvasView::cursorAt, statusBar_, &RunStatusBar::showCursor);
            connect(view, &widgets::CanvasView::cursorLeft, statusBar_, &RunStatusBar::clearCursor);
        }

    connect(&doc_, &ProjectDocument::changed, this, &MainWindow::refreshFromDocument);
    // Another project: every canvas shows its robot whole again (the last project's zoom stayed).
    connect(&doc_, &ProjectDocument::replaced, this, [this] {
        QTimer::singleShot(0, this, [this] {
            for (const auto& r : robots_)
                if (auto* view = qobject_cast<widgets::CanvasView*>(r->canvas())) view->fitAll();
        });
    });
    // Autosave after every step (the stack's index has moved by then, so "modified" is current).
    // (Not while a drag goes on: its moves merge into one step, saved when the drag ends.)
    connect(doc_.undoStack(), &QUndoStack::indexChanged, this, &MainWindow::autosave);
    // ... and after every plan and study: a crash three minutes after the last edit lost the plan
    // and the study made since.
    connect(&doc_, &ProjectDocument::resultsChanged, this, &MainWindow::autosave);
    // Saved, nothing is left to recover; replaced (Open, New), the work left must not come back
    // after a crash under the file's name, Save then writing it over that file (a recovery's own
    // autosave is moved in after this, Autosave::begin).
    connect(files_, &ProjectFiles::saved, this, [this] {
        if (autosave_) autosave_->discard();
    });
    connect(&doc_, &ProjectDocument::replaced, this, [this] {
        if (autosave_) autosave_->discard();
    });
    connect(&doc_, &ProjectDocument::modifiedChanged, this, [this] { setWindowModified(doc_.isModified()); });

    // The robots' edits that change the IK path -> a re-solve; their messages -> the status line.
    for (const auto& r : robots_) {
        // (The document's change has mostly started it already: the follower starts none twice.)
        connect(r.get(), &RobotWorkbench::pathEdited, this, [this] { ikFollower_.keepCurrent(true); });
        connect(r.get(), &RobotWorkbench::pathDragged, this, &MainWindow::liveResolve);
        connect(r.get(), &RobotWorkbench::pathPointPicked, this, [this](int i) { player_->setPosition(i); player_->showAt(i); });
        connect(r.get(), &RobotWorkbench::status, this, [this](const QString& m) { summary_->setText(m); });
        connect(r.get(), &RobotWorkbench::refused, this, [this](const QString& m) {
            summary_->setText(m);
            refusedLine_ = m;  // it goes with the next edit (refreshValidation)
        });
        connect(r.get(), &RobotWorkbench::playing, this, [this](bool active) {
            workbenchPlaying_ = active;
            actions_["cancel"]->setEnabled(active || runs_.isRunning());
        });
    }

    // Runs -> plots and canvas (the status bar follows them itself).
    connect(&runs_, &RunController::started, this, [this](RunController::Kind kind) {
        actions_["cancel"]->setEnabled(true);
        statusBar_->setRunRobot(QString::fromStdString(doc_.project().active().title()));
        ikFollower_.runStarted(kind);
    });
    connect(&runs_, &RunController::ikPoints, this, [this](const LiveIkBatch& b) {
        const ArmScenario* ik = doc_.project().active().ikScenario();
        if (!ik) return;  // the project switched robots since the run started
        if (!plots_.ikRunMatches(static_cast<int>(b.total), b.dof)) plots_.beginIk(static_cast<int>(b.total), b.dof, ik->trajectory.resolvedThreads());
        plots_.addIkBatch(b);
        activeRobot().ikBatch(b);
    });
    connect(&runs_, &RunController::ikFinished, this, &MainWindow::onIkFinished);
    connect(&runs_, &RunController::planProgress, this, [this](const std::vector<PlanProgress>& r) { plots_.addPlanProgress(r); });
    connect(&runs_, &RunController::planFinished, this, &MainWindow::onPlanFinished);
    connect(&runs_, &RunController::speedUpCells, this, [this](const std::vector<SpeedUpCell>& c) { plots_.addSpeedUpCells(c); });
    connect(&runs_, &RunController::finished, this, [this](RunController::Kind kind, bool cancelled, const QString& error) {
        actions_["cancel"]->setEnabled(workbenchPlaying_);
        // The status bar said "partial results shown" of a cancelled Compare: not where a finished plan stayed.
        if (cancelled && !cancelledNote_.isEmpty()) summary_->setText(cancelledNote_);
        cancelledNote_.clear();
        const QString line = summary_->text();
        ikFollower_.runFinished(kind, cancelled, error);
        // The IK owed after this run started: the run's own line ("... planned: shown when ...",
        // a study's summary) is said again after the IK's.
        if (kind != RunController::Kind::Ik && runs_.isRunning() && runs_.kind() == RunController::Kind::Ik && restoredNote_.isEmpty())
            restoredNote_ = line;
    });

    if (!autosaveDir.isEmpty()) autosave_ = std::make_unique<Autosave>(autosaveDir);

    // The layout as built is the one View > Reset layout brings back; the user's is restored over it.
    defaultState_ = saveState();
    QSettings settings;
    if (!restoreGeometry(settings.value("window/geometry").toByteArray())) {
        // A first start: most of the screen (Qt's default from the size hints is ~1140 x 700, where
        // the plot tabs and the editors' labels are cut), up to 1600 x 1000.
        const QScreen* screen = QGuiApplication::primaryScreen();
        const QSize room = screen ? screen->availableGeometry().size() : QSize();
        if (room.width() >= 1280 && room.height() >= 720)
            resize(std::min(1600, room.width() * 9 / 10), std::min(1000, room.height() * 9 / 10));
    }
    proportionOnShow_ = !restoreState(settings.value("window/state").toByteArray());  // none saved: sized on show
    refreshFromDocument();
    inputGuard_ = new InputGuard(this, actions_.values());
    for (widgets::FieldForm* form : findChildren<widgets::FieldForm*>())
        connect(form, &widgets::FieldForm::textThatIsNoNumberChanged, this, &MainWindow::refreshValidation);
    ikFollower_.enable();
}

MainWindow::~MainWindow()
{
    // The editors go first, while the document they edit still exists (the widgets they feed are
    // torn down after this body, and a field losing focus then would send a last edit).
    delete editors_;
    editors_ = nullptr;
    runs_.cancel();
    runs_.waitForIdle();
    // The undo stack clears itself as it goes (indexChanged): no autosave then, of members gone.
    disconnect(doc_.undoStack(), nullptr, this, nullptr);
    disconnect(&doc_, nullptr, this, nullptr);
}

widgets::FieldForm* MainWindow::form(const QString& name) const { return findChild<widgets::FieldForm*>(name); }

RobotWorkbench& MainWindow::activeRobot() const
{
    const std::string kind = doc_.project().activeKind();
    for (const auto& r : robots_)
        if (r->kind() == kind) return *r;
    return *robots_.front();  // not reached: makeRobotWorkbenches has one per registered robot
}
QAction* MainWindow::action(const QString& name) const { return actions_.value(name); }
QString MainWindow::statusSummary() const { return summary_->text(); }

void MainWindow::autosave()
{
    if (!autosave_ || doc_.dragInProgress() || !doc_.isModified()) return;
    // With the plans and studies, as Save writes them, and the file it is the work on.
    Project withResults = doc_.project();
    storeResults(withResults);
    autosave_->save(projectJsonText(withResults), doc_.fileName());
}

void MainWindow::storeResults(Project& p) const
{
    storePlans(p, plans_.toSave());
    studies_->store(p);
}

void MainWindow::buildDocks()
{
    for (const ProjectEditors::Panel& panel : editors_->panels()) {
        auto* d = new QDockWidget(panel.title, this);
        d->setObjectName(panel.title + " dock");
        auto* scroll = new QScrollArea;
        scroll->setWidgetResizable(true);
        scroll->setWidget(panel.widget);
        fitToNarrowDock(panel.widget);
        d->setWidget(scroll);
        d->setMinimumWidth(kMinimumEditorWidth);  // squeezed below this an editor is unusable
        addDockWidget(panel.left ? Qt::LeftDockWidgetArea : Qt::RightDockWidgetArea, d);
        editorDocks_[panel.title] = d;
    }

    // Plots, one dock each, tabbed at the bottom; the comparison table (Compare, F7) beside them.
    QDockWidget* first = nullptr;
    // Before Help (made with the actions), which comes last as everywhere.
    auto* view = new QMenu(tr("&View"), this);
    menuBar()->insertMenu(helpMenu_->menuAction(), view);
    auto* fit = view->addAction(tr("&Fit canvas"));
    fit->setObjectName("fitCanvas");
    fit->setShortcut(QKeySequence(tr("Ctrl+0")));
    connect(fit, &QAction::triggered, this, [this] {
        if (auto* c = qobject_cast<widgets::CanvasView*>(canvas())) c->fitAll();
    });
    actions_["fitCanvas"] = fit;
    auto* reset = view->addAction(tr("&Reset layout"));
    reset->setObjectName("resetLayout");
    connect(reset, &QAction::triggered, this, &MainWindow::resetLayout);
    actions_["resetLayout"] = reset;
    view->addSeparator();
    for (QDockWidget* d : findChildren<QDockWidget*>()) view->addAction(d->toggleViewAction());
    view->addSeparator();
    for (widgets::PlotPanel* p : plots_.panels()) {
        auto* d = new QDockWidget(p->title(), this);
        d->setObjectName(p->title() + " dock");
        d->setWidget(p);
        d->setMinimumHeight(kMinimumPlotHeight);
        addDockWidget(Qt::BottomDockWidgetArea, d);
        if (first) tabifyDockWidget(first, d);
        else first = d;
        view->addAction(d->toggleViewAction());
        plotDocks_[p->title()] = d;
    }
    comparison_ = new ComparisonTable;
    auto* table = new QDockWidget(tr("Comparison"), this);
    table->setObjectName("Comparison dock");
    table->setWidget(comparison_);
    table->setMinimumHeight(kMinimumPlotHeight);
    addDockWidget(Qt::BottomDockWidgetArea, table);
    if (first) tabifyDockWidget(first, table);
    view->addAction(table->toggleViewAction());
    if (first) first->raise();
}

void MainWindow::showComparison(bool compared)
{
    if (!compared) {
        comparison_->clearRuns();
        return;
    }
    const auto al = lastPlan(PlannerKind::AugmentedLagrangian), ipm = lastPlan(PlannerKind::InteriorPoint), ipopt = lastPlan(PlannerKind::Ipopt);
    // The arm timed along its path has two solvers, not three (the barrier method takes the AL's and
    // the interior point's place): each once.
    std::vector<const PlanRun*> runs{al.get(), ipm.get(), ipopt.get()};
    if (al->alongPath()) runs = {al.get(), ipopt.get()};
    comparison_->showRuns(runs, QString::fromStdString(doc_.project().active().forceUnit()));
}

void MainWindow::resetLayout()
{
    restoreState(defaultState_);
    shownRobot_.clear();  // the active robot's docks and tabs again, over the default
    showActiveRobot();
    proportionDocks();
    summary_->setText(tr("Layout reset"));
}

void MainWindow::proportionDocks()
{
    // The canvas is the workspace: each side's editors take a fifth of the width (not below their
    // minimum), the plots under a third of the height, whatever the window's size (1280 x 720 too).
    QList<QDockWidget*> sides, bottom;
    QList<int> widths, heights;
    for (QDockWidget* d : std::as_const(editorDocks_))
        if (d->isVisible() && !d->isFloating()) {
            sides << d;
            widths << std::max(kMinimumEditorWidth, width() / 5);
        }
    for (QDockWidget* d : std::as_const(plotDocks_))
        if (d->isVisible() && !d->isFloating()) {
            bottom << d;
            heights << std::max(kMinimumPlotHeight, height() * 3 / 10);
        }
    resizeDocks(sides, widths, Qt::Horizontal);
    resizeDocks(bottom, heights, Qt::Vertical);
}

bool MainWindow::event(QEvent* event)
{
    // The tabs of tabified docks (the plots: a dozen tabs under the canvas) are QTabBars the layout
    // makes as docks are tabified, eliding their titles to fit ("Power and e..."): whole titles with
    // scroll buttons instead, set as each bar is polished (after the layout configured it).
    if (event->type() == QEvent::ChildPolished)
        if (auto* bar = qobject_cast<QTabBar*>(static_cast<QChildEvent*>(event)->child())) {
            bar->setElideMode(Qt::ElideNone);
            bar->setUsesScrollButtons(true);
        }
    return QMainWindow::event(event);
}

void MainWindow::showEvent(QShowEvent* event)
{
    QMainWindow::showEvent(event);
    if (proportionOnShow_) {
        proportionOnShow_ = false;
        QTimer::singleShot(0, this, [this] { proportionDocks(); });  // once laid out at its size
    }
    if (!shownOnce_) {
        // The robot whole in its canvas once the restored layout has given the canvas its size.
        shownOnce_ = true;
        QTimer::singleShot(0, this, [this] {
            if (auto* c = qobject_cast<widgets::CanvasView*>(canvas())) c->fitAll();
        });
    }
}

bool MainWindow::showActiveRobot()
{
    RobotWorkbench& robot = activeRobot();
    const std::string kind = robot.kind();
    if (shownRobot_ == kind) return false;
    shownRobot_ = kind;
    ikFollower_.forget(false);  // a plan waiting for the last robot's IK is not this robot's
    canvasStack_->setCurrentWidget(robot.canvas());
    robot.activated();
    // Its docks and plot tabs only (the others keep their contents for a switch back). Shown on
    // every switch, at start-up too: a state saved while another robot was active hid them.
    for (auto it = editorDocks_.cbegin(); it != editorDocks_.cend(); ++it) {
        const bool applies = editors_->panelApplies(it.key(), kind);
        it.value()->toggleViewAction()->setVisible(applies);
        it.value()->setVisible(applies);
    }
    const QStringList tabs = robot.plotTabs();
    QDockWidget* raised = nullptr;
    for (auto it = plotDocks_.cbegin(); it != plotDocks_.cend(); ++it) {
        const bool applies = tabs.contains(it.key());
        it.value()->toggleViewAction()->setVisible(applies);
        it.value()->setVisible(applies);
        if (applies && !raised && it.key() == tabs.front()) raised = it.value();
    }
    if (raised) raised->raise();
    // The force plot says whose forces it shows (a slider's are no torques).
    plots_.panel("Torques")->setShownTitle(robot.forcesTitle());
    plotDocks_["Torques"]->setWindowTitle(robot.forcesTitle());
    plots_.panel("Manipulability")->setShownTitle(robot.manipulabilityTitle());
    plotDocks_["Manipulability"]->setWindowTitle(robot.manipulabilityTitle());
    showResultsOfActiveRobot();
    const QString robotKind = QString::fromStdString(kind);
    for (QAction* a : actions_)
        if (a->property("robotKind").isValid()) a->setVisible(a->property("robotKind").toString() == robotKind);
    for (QWidget* w : player_->findChildren<QWidget*>())
        if (w->property("robotKind").isValid()) w->setVisible(w->property("robotKind").toString() == robotKind);
    const bool ikPath = hasIkPath(doc_.project());
    for (QAction* a : ikPathActions_) a->setVisible(ikPath);
    return true;
}

void MainWindow::refreshFromDocument()
{
    const Project& p = doc_.project();
    const bool switched = showActiveRobot();
    editors_->show(p, activeRobot());
    refreshTitle();
    refreshValidation();
    // A result is stale while the inputs differ from those it was computed from (an undo back to
    // them makes it current again); one of another robot is never shown (shownRun, the studies').
    const std::string fingerprint = inputsFingerprint(p, p.activeKind());  // the active robot's sections and the planner
    // An undo back over a re-plan: the plans of these inputs are the ones shown again (they were gone
    // for good, and the newer plan showed stale over the older inputs). showPlans refreshes again.
    if (plans_.recall(p.activeKind(), fingerprint) && plans_.shownFor(p.activeKind())) {
        showPlans();
        return;
    }
    if (const bool stale = plans_.staleAgainst(p.activeKind(), fingerprint); stale != planStale_) markPlanStale(stale);
    studies_->show();
    refreshPlayer();  // its read-out is of what is current (an IK point of other inputs stayed)
    if (!speedUpInputs_.empty()) plots_.setSpeedUpStale(speedUpFingerprint(p) != speedUpInputs_);
    // The IK's plots are of the inputs on screen, or say they are not (a link length the validation
    // refuses left the last IK's error and joints drawn unmarked). Before the IK follows: its new run
    // takes the mark off.
    plots_.setIkStale(hasIkPath(p) && ik_ && !doc_.dragInProgress() && !ikMatchesProject(*ik_, p));
    ikFollower_.keepCurrent(switched);
    // "Saved proj.json" said of the project before this edit ends with it.
    if (!fileStatusLine_.isEmpty() && summary_->text() == fileStatusLine_) summary_->setText(QString());
}

bool MainWindow::deferUntilIkSolved(std::function<void()> run)
{
    // A plan asked for while the IK of its path solves (an edit or a switch started it a moment
    // before) starts once the IK is in.
    if (!ikFollower_.deferUntilSolved(std::move(run))) return false;
    summary_->setText(tr("Solving the IK of the path first: the plan starts when it is in"));
    return true;
}

void MainWindow::refreshTitle()
{
    setWindowTitle(QStringLiteral("%1[*] - VariPlan").arg(doc_.fileName().isEmpty() ? tr("untitled") : QFileInfo(doc_.fileName()).fileName()));
}

void MainWindow::setPlanStale(bool stale)
{
    markPlanStale(stale);
    // The player scrubs what it plays: a stale plan is not played, so the IK's points are (the
    // slider kept the plan's 31 samples over a 1000-point path), and a plan current again is.
    refreshPlayer();
}

void MainWindow::markPlanStale(bool stale)
{
    // The active robot's plan: its plots, its canvas and the Compare table; the other robots'
    // canvases show no plan of theirs while they are not on screen.
    planStale_ = stale;
    plots_.setPlanStale(stale);
    const std::string active = doc_.project().activeKind();
    for (const auto& r : robots_) r->setPlanStale(stale && r->kind() == active);
    comparison_->setStale(stale && plans_.compared(active));
    // The status line too, while it is the plan's line: an undo back to the plan's inputs takes the
    // mark off again.
    summary_->setPlanStale(stale && plans_.shownFor(active));
}

void MainWindow::refreshPlayer()
{
    const auto plan = planStale_ ? nullptr : shownRun();
    // The IK of the inputs on screen only: an edit the IK has not followed yet (or cannot: a link
    // length the validation refuses) leaves no read-out of the last IK's points ("point 0: error
    // 1.6e-13 mm" stayed beside "Cannot run: link 1 length must be > 0 m").
    const auto ik = ikForPlayer();
    // A drag's first move before its live solve, or its end before the full solve: the slider stays
    // where it is for the solve to read.
    if (!plan && !ik && (doc_.dragInProgress() || liveIk_)) return;
    const int count = plan ? static_cast<int>(plan->samples.size()) : ik ? static_cast<int>(ik->result.size()) : 0;
    player_->setCount(count);  // (the slider keeps its position within the new range)
    player_->showAt(player_->position());  // the read-out of what it now scrubs ("point 0 ..." stayed under a new plan)
}

void MainWindow::showResultsOfActiveRobot()
{
    // A switch of robot: no plot, table, canvas or status line keeps another robot's result; the
    // robot's own (its IK, its plans) are drawn again as they were.
    const Project& p = doc_.project();
    const std::string kind = p.activeKind();
    plots_.clearResults(activeRobot().planPlots(), hasIkPath(p), activeRobot().forceAxis());
    statusBar_->clearReadouts();  // the cursor position and the last run's time, of another robot's
    comparison_->clearRuns();
    planStale_ = false;
    if (ik_ && hasIkPath(p) && ikMatchesProject(*ik_, p)) {
        plots_.showIk(*ik_, p.active().ikScenario()->arm, ik_->result.cancelled, false);
        activeRobot().ikFinished(ik_);
    }
    if (plans_.shownFor(kind)) {
        showPlans();
        return;
    }
    activeRobot().drawPlan(nullptr, p);
    // The player from its start, over this robot's IK points when they are of its inputs (refreshPlayer
    // says which), its read-out of this robot (setPosition alone keeps 0 and says nothing).
    player_->setPosition(0);
    refreshPlayer();
    showRestingSummary();
}

void MainWindow::refreshValidation()
{
    const ValidationReport r = validateProject(doc_.project());
    editors_->showIssues(r, activeRobot());
    // A field marked for text that is no number ("abc" entered) stops the runs as a value out of
    // range does: the document keeps its last value, and a run would plan with it unwarned.
    QString typedNoNumber;
    for (const widgets::FieldForm* form : findChildren<widgets::FieldForm*>())
        if (form->isVisible() && typedNoNumber.isEmpty()) typedNoNumber = form->textThatIsNoNumber();
    const bool ok = r.ok() && typedNoNumber.isEmpty(), ikPath = hasIkPath(doc_.project());
    for (const char* n : {"plan", "planAl", "planInteriorPoint", "planIpopt", "compare", "study"}) actions_[n]->setEnabled(ok);
    refreshPlannerActionTexts();
    // The IK is stopped by its own inputs' problems only (an N out of range greyed Solve IK, which
    // does not use it).
    const bool ikOk = typedNoNumber.isEmpty() && validateIkInputs(doc_.project()).ok();
    for (const char* n : {"solveIk", "speedUp"}) actions_[n]->setEnabled(ikOk && ikPath);
    statusBar_->setValidation(!typedNoNumber.isEmpty() ? typedNoNumber : r.ok() ? QString() : shownIssue(r.issues().front()));
    // A cell's refused text ("'abc' is not a number; it stays 500") goes with the next refresh (an
    // edit, an undo, a plan shown): it stayed beside "Cannot run: link 2 length must be > 0 m" and
    // every later message.
    if (!refusedLine_.isEmpty() && summary_->text() == refusedLine_) {
        refusedLine_.clear();
        showRestingSummary();
    }
    // "Cannot run: ... is not a number" goes once no field holds such text (it stayed after the fix).
    if (!cannotRunLine_.isEmpty() && summary_->text() == cannotRunLine_ && typedNoNumber.isEmpty()) {
        // What else stops a run, the validation read-out says.
        summary_->setText(ok ? tr("Ready: every field holds a number") : QString());
        cannotRunLine_.clear();
    }
    // ... and "Ready" goes once an edit makes the project invalid again (it stayed beside "Cannot run"):
    // the robot's own line comes back (the line stayed blank, also after an undo made the plan current).
    if (!ok && summary_->text() == tr("Ready: every field holds a number")) showRestingSummary();
}

QString MainWindow::shownIssue(const FieldIssue& issue) const
{
    // As the editors show the field ("link 1 length", "Torque limit"), the message with its key beside.
    QString key = QString::fromStdString(issue.key);
    const QString message = QString::fromStdString(issue.message);
    // A coordinate's issue ("start[0]": the cell the editors mark) whose message names the point
    // ("...start lies outside the workspace (x = ...)") reads as the point's.
    static const QRegularExpression coordinate(R"re(\[\d+\]$)re");
    bool ofPoint = false;
    if (const QString point = QString(key).remove(coordinate); point != key && message.startsWith(point + " ")) {
        key = point;
        ofPoint = true;
    }
    static const QRegularExpression row(R"re(\b(links|passages)\[(\d+)\](?:\.(\w+))?)re");
    if (const auto m = row.match(key); m.hasMatch()) {
        const QString what = m.captured(1) == "links" ? tr("link %1") : tr("passage %1");
        const QString label = what.arg(m.captured(2).toInt() + 1) + (m.captured(3).isEmpty() ? QString() : " " + m.captured(3).replace('_', ' '));
        if (message.startsWith(key + " ")) return label + message.mid(key.size()) + " (" + key + ")";
        // A message that names the row ("...passages[0] lies outside ...", keyed at its coordinate
        // "...passages[0].position[1]") reads as the row's: it read "passage 1 position (...passages[0] lies ...".
        const QString rowKey = key.left(m.capturedStart(0)) + m.captured(1) + "[" + m.captured(2) + "]";
        if (message.startsWith(rowKey + " ")) return what.arg(m.captured(2).toInt() + 1) + message.mid(rowKey.size()) + " (" + key + ")";
        return label + " (" + message + ")";
    }
    for (const widgets::FieldForm* form : findChildren<widgets::FieldForm*>())
        if (const QString label = ofPoint ? QString() : form->labelOf(key); !label.isEmpty()) {
            // A message that names its field by key first ("five-bar.planning.start is out of ...")
            // reads with the label in the key's place, the key at the end (the file's name for it).
            if (message.startsWith(key + " ")) return label + message.mid(key.size()) + " (" + key + ")";
            return label + " (" + message + ")";
        }
    // A field no form shows (a pose table's start, a case's target): its last name, as a word.
    if (message.startsWith(key + " ")) {
        QString word = key.section('.', -1).replace('_', ' ');
        if (!word.isEmpty()) word[0] = word[0].toUpper();
        return word + message.mid(key.size()) + " (" + key + ")";
    }
    return message;
}

void MainWindow::solveIk()
{
    if (!hasIkPath(doc_.project()) || !validateIkInputs(doc_.project()).ok()) return;
    // The path is built on the run thread (10^5 points take a few ms); the plots and the robot's
    // point colours are reset here for the path the canvas shows and resized by the first batch if
    // the run's path differs.
    const Project& p = doc_.project();
    const ArmScenario& ik = *p.active().ikScenario();
    const int points = activeRobot().ikStarted();
    plots_.beginIk(points, ik.arm.dof(), ik.trajectory.resolvedThreads());
    statusBar_->expectIkPoints(points);
    ikFollower_.started(p);
    runs_.startIk(p);
}

void MainWindow::onIkFinished(std::shared_ptr<const IkRun> run)
{
    ikFollower_.delivered();
    ik_ = run;
    liveIk_ = false;
    const ArmScenario* scenario = doc_.project().active().ikScenario();
    if (scenario) plots_.showIk(*run, scenario->arm, run->result.cancelled, true);
    // An IK that ran on while an edit it cannot follow came (a refused link length) is of the inputs
    // before it: drawn, and marked so.
    plots_.setIkStale(scenario && !ikMatchesProject(*run, doc_.project()));
    activeRobot().ikFinished(run);
    // The player scrubs the plan shown when it is current (the arm's plan stays on screen while its
    // IK is solved again), else the IK's points.
    refreshPlayer();
    const QString line = QString::fromStdString(ikStatusLine(*run)) + (restoredNote_.isEmpty() ? QString() : "; " + restoredNote_);
    // A restored plan's line, after the IK that follows an open: its stale mark follows the inputs.
    if (restoredPlanNote_) {
        summary_->setPlanText(line);
        summary_->setPlanStale(planStale_ && shownRun());
    } else {
        summary_->setText(line);
    }
    restoredNote_.clear();  // said once, after the IK that follows an open
    restoredPlanNote_ = false;
}

void MainWindow::liveResolve()
{
    // While the path is dragged: the Newton solver in this thread on every move (about a
    // millisecond for 1000 points), the latest move wins; the full solve follows on release.
    Project p = doc_.project();
    if (!hasIkPath(p) || !validateIkInputs(p).ok()) return;
    ArmScenario& s = *p.active().ikScenario();
    s.method = IkMethod::Newton;
    s.trajectory.serial = true;
    s.warmStartAuto = true;
    try {
        ik_ = std::make_shared<IkRun>(runIk(p));
        liveIk_ = true;
    } catch (const std::exception&) {
        return;
    }
    activeRobot().ikFinished(ik_);
    plots_.showIk(*ik_, s.arm, false, false);
    player_->showAt(std::min(player_->position(), static_cast<int>(ik_->result.size()) - 1));
    // The line says what the points show while the drag goes on (it kept the last full solve's).
    summary_->setText(tr("Live while dragging (Newton, one thread; the full solve follows on release): %1")
                          .arg(QString::fromStdString(ikStatusLine(*ik_))));
    activeRobot().canvas()->repaint();
}

std::shared_ptr<const IkRun> MainWindow::ikForPlayer() const
{
    // The live IK of a drag is of the path on screen, solved by Newton where the project may name
    // another method: scrubbed as it goes (the read-out went blank and the slider back to 0).
    return liveIk_ && doc_.dragInProgress() && hasIkPath(doc_.project()) ? ik_ : ikOnScreen();
}

std::shared_ptr<const IkRun> MainWindow::ikOnScreen() const
{
    const Project& p = doc_.project();
    return hasIkPath(p) && ik_ && ikMatchesProject(*ik_, p) ? ik_ : nullptr;
}

std::string MainWindow::speedUpFingerprint(const Project& project)
{
    // What the measurement depends on: the IK's inputs (the arm's kinematics, its path and the IK
    // set-up), not the thread count (the measurement sweeps the workers itself).
    const ArmScenario* ik = project.active().ikScenario();
    return ik ? ikInputsFingerprint(*ik) : "none";
}

bool MainWindow::runStudy(const StudySettings& settings) { return studies_->run(settings, ikOnScreen()); }

bool MainWindow::armIkReady()
{
    const Project& p = doc_.project();
    if (!hasIkPath(p)) return true;
    if (!ik_) {
        summary_->setText(tr("Solve the IK of the whole path first (%1 is planned along it)").arg(QString::fromStdString(p.active().title())));
        return false;
    }
    // An IK kept from before an undo, a redo or an edit of the robot belongs to another set-up.
    if (std::string why; !ikMatchesProject(*ik_, p, &why)) {
        summary_->setText(tr("The IK on screen is not of this path and robot (%1): solve it again (F5)").arg(QString::fromStdString(why)));
        return false;
    }
    if (ik_->result.solvedCount() != ik_->result.size()) {
        // Why, in the IK's own words: "690/1000 solved ... (iteration budget spent: partial)".
        summary_->setText(tr("Not planned: the plan needs every point of the path, and the IK left %1 of %2 unsolved (%3)")
                              .arg(ik_->result.size() - ik_->result.solvedCount())
                              .arg(ik_->result.size())
                              .arg(QString::fromStdString(ikStatusLine(*ik_))));
        return false;
    }
    if (const std::size_t off = ik_->result.countOffThePath(); off > 0) {
        summary_->setText(tr("Not planned: %1 of the IK's %2 points stopped off the path (error up to %3 m against a tolerance of %4 m); the plan would follow another path (%5)")
                              .arg(off).arg(ik_->result.size()).arg(ik_->result.worstError(), 0, 'g', 3).arg(ik_->result.tolerance, 0, 'g', 3)
                              .arg(QString::fromStdString(ikStatusLine(*ik_))));
        return false;
    }
    return true;
}

bool MainWindow::commitTypedValues()
{
    QList<widgets::FieldForm*> forms;
    for (widgets::FieldForm* form : findChildren<widgets::FieldForm*>())
        if (form->isVisible()) forms << form;  // another robot's editors: nothing of theirs is on screen
    // Every field checked before any is entered: an edit refreshes the other fields, and would put the
    // document's value over a field's text that is no number, so the run would start unwarned.
    for (widgets::FieldForm* form : forms)
        if (const QString notANumber = form->checkTyped(); !notANumber.isEmpty()) {
            cannotRunLine_ = tr("Cannot run: %1").arg(notANumber);
            summary_->setText(cannotRunLine_);
            return false;
        }
    for (widgets::FieldForm* form : forms) form->commitTyped();
    return true;
}

void MainWindow::plan(PlannerKind solver)
{
    if (!commitTypedValues()) return;
    const Project& p = doc_.project();
    if (!validateProject(p).ok()) return;
    if (deferUntilIkSolved([this, solver] { plan(solver); })) return;
    if (!armIkReady()) return;
    plots_.beginPlan(false);
    plans_.begin(p);
    std::shared_ptr<const Eigen::VectorXd> warm;
    const auto al = lastPlan(PlannerKind::AugmentedLagrangian);
    if (solver == PlannerKind::AugmentedLagrangian && actions_["warmStartReplans"]->isChecked() && al && al->robot == p.activeKind() &&
        al->succeeded())
        warm = std::make_shared<const Eigen::VectorXd>(al->result.z);  // used only when N (the size) is the same
    runs_.startPlan(p, solver, hasIkPath(p) ? ik_ : nullptr, warm);
}

void MainWindow::compare()
{
    if (!commitTypedValues()) return;
    const Project& p = doc_.project();
    if (!validateProject(p).ok()) return;
    if (deferUntilIkSolved([this] { compare(); })) return;
    if (!armIkReady()) return;
    plots_.beginPlan(false);
    plans_.begin(p);
    runs_.startCompare(p, hasIkPath(p) ? ik_ : nullptr);
}

void MainWindow::onPlanFinished(std::shared_ptr<const PlanRun> run)
{
    const std::shared_ptr<const PlanRun> planned = run;
    const PlanResults::Arrival arrival = plans_.add(std::move(run), runs_.kind() == RunController::Kind::Compare);
    if (arrival == PlanResults::Arrival::Refused) return;  // of the project before an Open
    if (arrival == PlanResults::Arrival::FinishedKept) {
        // The cancelled run's reports were drawn live over the kept plan's convergence: drawn again.
        if (planned->robot == doc_.project().activeKind()) showPlans();
        // Named by the plan that stays on screen (of the same solver, or, planned from other inputs, stale).
        const auto kept = plans_.shownFor(planned->robot);
        cancelledNote_ = tr("Cancelled: %1's finished plan is kept%2 (the cancelled run's last iterate is not shown)")
                             .arg(QString::fromStdString(solverDisplayName(kept ? *kept : *planned)),
                                  plans_.staleAgainst(planned->robot, inputsFingerprint(doc_.project(), planned->robot)) ? tr(", stale") : QString());
        summary_->setText(cancelledNote_);
        return;
    }
    doc_.markResultsChanged();  // the file keeps plans: Quit and Open now ask before losing this one
    if (planned->robot != doc_.project().activeKind()) {
        // Planned while the user put another robot on screen: that one's view stays its own, the
        // line says where the plan went (it kept the run's last progress line, of the other robot).
        summary_->setText(tr("%1 planned (%2): shown when it is the robot on screen")
                              .arg(QString::fromStdString(doc_.project().robotCase(planned->robot).title()),
                                   QString::fromStdString(planStatusLine(*planned))));
        return;
    }
    showPlans();
    // Planned from inputs an undo has left while it ran: the plans of the inputs on screen came back
    // (showPlans' refresh recalled them), and the line says where this one went.
    if (plans_.last(planned->robot, planned->solver) != planned)
        summary_->setText(tr("%1 (planned for inputs an undo has left: kept, shown when they are on screen again)")
                              .arg(QString::fromStdString(planStatusLine(*planned))));
}

QString MainWindow::planLine() const
{
    // The shown plan's line; a Compare's with the objectives and the gaps to Ipopt.
    const auto al = lastPlan(PlannerKind::AugmentedLagrangian), ipm = lastPlan(PlannerKind::InteriorPoint),
               ipopt = lastPlan(PlannerKind::Ipopt);
    const std::string kind = doc_.project().activeKind();
    const std::shared_ptr<const PlanRun> latest = plans_.shownFor(kind);
    if (!latest) return {};
    const bool compared = plans_.compared(kind);
    const bool two = compared && al->alongPath();
    QString text = QString::fromStdString(planStatusLine(*latest));
    if (compared) {
        // A gap that rounds to zero reads 0.000, not -0.000; none between solves that did not
        // both succeed (the last iterates of failed solves were compared as if optima).
        const auto gap = [&](const PlanRun& r) {
            if (!r.result.usable() || !ipopt->result.usable())
                return tr("none: %1").arg(QString::fromStdString(toString(!r.result.usable() ? r.result.status : ipopt->result.status)));
            const double g = 100.0 * (r.result.objective - ipopt->result.objective) / std::abs(ipopt->result.objective);
            return QString::number(std::abs(g) < 5e-4 ? 0.0 : g, 'f', 3) + " %";
        };
        // A solve that did not succeed: its last iterate's objective, said so (a cancelled Ipopt's read
        // as an optimum beside the others).
        const auto objective = [&](const PlanRun& r) {
            const QString value = QString::number(r.result.objective, 'g', 9);
            return r.result.usable() ? value : tr("%1 (%2)").arg(value, QString::fromStdString(toString(r.result.status)));
        };
        if (two)
            text += tr("; objective %1 %2, Ipopt %3 (gap %4)")
                        .arg(QString::fromStdString(solverDisplayName(*al)), objective(*al), objective(*ipopt), gap(*al));
        else
            text += tr("; objective AL %1, interior point %2, Ipopt %3 (gaps %4, %5)")
                        .arg(objective(*al), objective(*ipm), objective(*ipopt), gap(*al), gap(*ipm));
    }
    return text;
}

void MainWindow::showRestingSummary()
{
    // What the status line says of the active robot when no run or message has the floor: its plan's
    // line (stale-marked while it is), else its IK's, else that it is not planned yet.
    const Project& p = doc_.project();
    if (plans_.shownFor(p.activeKind())) {
        summary_->setPlanText(planLine());
        summary_->setPlanStale(planStale_);
        return;
    }
    summary_->setText(hasIkPath(p) && ik_ && ikMatchesProject(*ik_, p) ? QString::fromStdString(ikStatusLine(*ik_))
                                                                       : tr("%1: not planned yet (F6 plans it)").arg(QString::fromStdString(p.active().title())));
}

void MainWindow::showPlans()
{
    const auto al = lastPlan(PlannerKind::AugmentedLagrangian), ipm = lastPlan(PlannerKind::InteriorPoint),
               ipopt = lastPlan(PlannerKind::Ipopt);
    const std::string kind = doc_.project().activeKind();
    const bool compared = plans_.compared(kind);
    const std::shared_ptr<const PlanRun> latest = plans_.shownFor(kind);
    if (!latest) return;
    plots_.showPlan(*latest, doc_.project(), activeRobot());
    // A Compare draws all three: the AL solid, the interior point dash-dotted, Ipopt dashed.
    // (Along the arm's path the AL's and the interior point's run are one barrier solve: drawn once.)
    const bool two = compared && al->alongPath();
    if (compared) {
        if (!two) plots_.overlayPlan(*ipm, activeRobot(), Qt::DashDotLine);
        plots_.overlayPlan(*ipopt, activeRobot(), Qt::DashLine);
    }
    // Its convergence from the reports it keeps (a Compare's three), as they were drawn live.
    plots_.showConvergence(two        ? std::vector<const PlanRun*>{al.get(), ipopt.get()}
                           : compared ? std::vector<const PlanRun*>{al.get(), ipm.get(), ipopt.get()}
                                      : std::vector<const PlanRun*>{latest.get()});
    showComparison(compared);
    const auto shown = shownRun();
    activeRobot().drawPlan(shown.get(), doc_.project());
    player_->setCount(static_cast<int>(latest->samples.size()));
    player_->setPosition(0);
    player_->showAt(0);  // the read-out is of this plan (the arm's IK point stayed under other robots' plans)
    summary_->setPlanText(planLine());
    refreshFromDocument();  // the passages the planner placed, on the canvas
    setPlanStale(plans_.staleAgainst(kind, inputsFingerprint(doc_.project(), kind)));  // an edit made while it ran: stale at once
}

void MainWindow::restoreSavedPlans(const QString& studiesNote)
{
    const auto withStudies = [&](const QString& line) { return studiesNote.isEmpty() ? line : line.isEmpty() ? studiesNote : line + "; " + studiesNote; };
    restoredNote_.clear();  // a note of the project before (opened, its IK not finished) is not this one's
    restoredPlanNote_ = false;
    std::vector<SavedPlans> saved;
    try {
        saved = savedPlans(doc_.project());
    } catch (const std::exception& e) {
        summary_->setText(withStudies(tr("The plans saved in the project could not be read: %1").arg(QString::fromUtf8(e.what()))));
        return;
    }
    QStringList failed;
    const int restored =
        saved.empty() ? 0 : plans_.restore(saved, doc_.fileName().isEmpty() ? std::string() : QFileInfo(doc_.fileName()).absolutePath().toStdString(), failed);
    if (restored == 0) {
        if (!saved.empty()) summary_->setText(withStudies(tr("The plans saved in the project could not be rebuilt: %1").arg(failed.join("; "))));
        else {
            // After the "Opened" line where it is on screen; a robot whose IK follows the open has its
            // IK's line carry it (that line replaced it).
            const bool opened = !fileStatusLine_.isEmpty() && summary_->text() == fileStatusLine_;
            const QString note = withStudies(opened ? summary_->text() : QString());
            if (!studiesNote.isEmpty()) summary_->setText(note);
            if (hasIkPath(doc_.project())) restoredNote_ = note;
        }
        return;
    }
    const std::string kind = doc_.project().activeKind();
    if (plans_.shownFor(kind)) showPlans();
    // Per robot ("1 plan of the planar five-bar and 3 of the serial arm": "2 plan(s) of the five-bar,
    // the hexapod" read as two plans of the five-bar).
    QStringList robots;
    for (const auto& robot : registeredRobots())
        if (const int n = plans_.planCount(robot.kind); n > 0)
            robots << (robots.isEmpty() ? (n == 1 ? tr("1 plan of %1") : tr("%1 plans of %2").arg(n)) : tr("%1 of %2").arg(n))
                          .arg(QString::fromStdString(doc_.project().robotCase(robot.kind).title()));
    const QString of = robots.size() > 1 ? robots.mid(0, robots.size() - 1).join(", ") + tr(" and ") + robots.back() : robots.join("");
    const auto shown = plans_.shownFor(kind);
    restoredNote_ = withStudies(tr("Restored from the project without solving: %1%2%3")
                                    .arg(of)
                                    .arg(failed.isEmpty() ? QString() : tr("; not restored: ") + failed.join("; "))
                                    .arg(!shown ? QString()
                                         : robots.size() == 1
                                             ? ": " + QString::fromStdString(planStatusLine(*shown))
                                             : tr("; shown, %1's: %2").arg(QString::fromStdString(doc_.project().active().title()),
                                                                            QString::fromStdString(planStatusLine(*shown))))) +
                    ProjectFiles::otherRobotsNote(doc_.project());
    // The line of the plan shown: its stale mark follows the inputs (it said "stale" on after an
    // edit had brought the plan's inputs back).
    summary_->setPlanText(restoredNote_);
    summary_->setPlanStale(planStale_ && shown);
    restoredPlanNote_ = true;
    if (!hasIkPath(doc_.project())) {
        restoredNote_.clear();
        restoredPlanNote_ = false;
    }
}

std::shared_ptr<const PlanRun> MainWindow::shownRun() const
{
    // A plan of another robot (the project switched robots since) is never drawn on this one.
    return plans_.shownFor(doc_.project().activeKind());
}

void MainWindow::showAt(int index)
{
    // The slider where the read-out is (a screenshot showed "sample 12" over a slider at 0).
    player_->setPosition(index);
    player_->showAt(index);
}
void MainWindow::showAtTime(double t) { player_->showAtTime(t); }

bool MainWindow::openProject(const QString& file) { return files_->open(file); }

void MainWindow::start(const QString& file)
{
    // A failed open left the arm undrawn and unsolved ("Solve the IK (F5) to see it here").
    if (file.isEmpty() || !openProject(file)) QTimer::singleShot(0, this, [this] { actions_["solveIk"]->trigger(); });
}
bool MainWindow::saveProjectAs(const QString& file) { return files_->saveAs(file); }

void MainWindow::onProjectOpened()
{
    // Results of the previous project are gone with it (a plan or Compare still running for it is
    // cancelled; what it sends is refused); an arm path is solved at once.
    if (runs_.isRunning() && (runs_.kind() == RunController::Kind::Plan || runs_.kind() == RunController::Kind::Compare)) runs_.cancel();
    ikFollower_.forget(true);  // a plan asked for in the last project is not this one's
    ik_.reset();
    plans_.clear();
    setPlanStale(false);  // the canvases' and the Compare table's marks too (set for the old plans on reset)
    for (const auto& r : robots_) {
        r->clearIk();  // the arm's points kept the last project's IK colours
        r->drawPlan(nullptr, doc_.project());
    }
    // The plots, the Compare table and the read-outs too: on the same robot as before (File > New on
    // the arm) nothing switched them, and the last project's plan stayed plotted.
    const QString openedLine = summary_->text();
    showResultsOfActiveRobot();
    // "Opened F; the other robots' problems" stays (the robot's resting line replaced it at once:
    // "the planar five-bar: not planned yet" said nothing of the PKM's N out of range).
    if (!openedLine.isEmpty() && openedLine == fileStatusLine_) summary_->setText(openedLine);
    speedUpInputs_.clear();
    plots_.beginSpeedUp(QString());
    restoreSavedPlans(studies_->restore(doc_.project()));
    studies_->show();
    // A robot planned along an IK path: its path at once (the document's reset may have started it).
    if (!ikFollower_.underway(doc_.project())) solveIk();
}

void MainWindow::offerRecovery()
{
    if (autosave_) files_->offerRecovery(*autosave_);
}

void MainWindow::closeEvent(QCloseEvent* event)
{
    if (!files_->maybeSave()) {
        event->ignore();
        return;
    }
    runs_.cancel();
    runs_.waitForIdle();
    QSettings s;
    s.setValue("window/geometry", saveGeometry());
    s.setValue("window/state", saveState());
    if (autosave_) autosave_->end();
    event->accept();
}

}  // namespace variplan::gui
