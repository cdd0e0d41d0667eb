#include "robots/SerialArmWorkbench.h"

#include "ArmCanvas.h"
#include "BatchReplay.h"
#include "FieldForm.h"
#include "LinkTableModel.h"
#include "QtPoints.h"
#include "IkPointColours.h"
#include "WorkerColours.h"
#include "io/ArmScenarioNaming.h"
#include "model/Kinematics.h"
#include "path/Path.h"
#include "planning/SerialArmPlanningRobot.h"
#include "planning/TimeEnergyProblem.h"
#include "robots/SerialArmFields.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QSpinBox>
#include <QTableView>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <tuple>

namespace variplan::gui {

namespace {
const QString kCsvPathEntry = QStringLiteral("CSV file");
}  // namespace

SerialArmWorkbench::SerialArmWorkbench(ProjectDocument& document, QObject* parent)
    : RobotWorkbench(document, parent), kit_(document, this)
{
    canvas_ = new widgets::ArmCanvas;
    replay_ = new BatchReplay(canvas_, this);
    connect(replay_, &BatchReplay::status, this, &RobotWorkbench::status);
    // A replay paints by worker; when it ends or is stopped the points show what the colour box says again.
    connect(replay_, &BatchReplay::started, this, [this] {
        ColourKey key = workerKey(ik_ ? ik_->result.threads : 1);
        key.append({kNotSolvedColour, tr("not replayed yet")});
        canvas_->setColourKey(tr("Replay: IK worker"), key);
        emit playing(true);
    });
    connect(replay_, &BatchReplay::finished, this, [this] {
        colourPoints();
        emit playing(false);
    });
    replayAction_ = new QAction(tr("&Replay last IK batches"), this);
    replayAction_->setObjectName("replay");
    replayAction_->setShortcut(QKeySequence(tr("Ctrl+R")));
    connect(replayAction_, &QAction::triggered, this, [this] { replay_->start(ik_); });
    sections_ = {{Panel::Project, buildPathEditors()},
                 {Panel::Robot, buildLinkEditors()},
                 {Panel::IkAndTrajectory, buildIkEditors()},
                 {Panel::Planning, buildPlanningEditors()}};

    // Canvas edits -> document.
    connect(canvas_, &widgets::ArmCanvas::waypointsEdited, this, [this](const QVector<QPointF>& w, bool dragging) {
        doc_.dragEdit(tr("Edit waypoints"), [&w](Project& p) {
            PathSpec& s = armCase(p).scenario.pathSpec;
            s.type = "polyline";
            s.vertices.clear();
            for (const QPointF& q : w) s.vertices.emplace_back(q.x(), q.y());
            nameAfterItsPath(armCase(p).scenario, &p.name);
        }, dragging);
        if (dragging) emit pathDragged();
        else emit pathEdited();
    });
    connect(canvas_, &widgets::ArmCanvas::freeHandDrawn, this, [this](const QVector<QPointF>& stroke) {
        doc_.edit(tr("Draw free-hand"), [&stroke](Project& p) {
            PathSpec& s = armCase(p).scenario.pathSpec;
            s.type = "polyline";
            s.closed = false;
            s.vertices.clear();
            // Keep every stroke sample 2 mm or more from the last kept one; resampling does the rest.
            for (const QPointF& q : stroke)
                if (s.vertices.empty() || (s.vertices.back() - Point2(q.x(), q.y())).norm() >= 2e-3) s.vertices.emplace_back(q.x(), q.y());
            nameAfterItsPath(armCase(p).scenario, &p.name);
        });
        emit pathEdited();
    });
    connect(canvas_, &widgets::ArmCanvas::passagesEdited, this, [this](const QVector<int>& idx, bool dragging) {
        doc_.dragEdit(tr("Move passage point"), [&idx](Project& p) { armCase(p).planning.passageIndices.assign(idx.begin(), idx.end()); },
                      dragging);
    });
    connect(canvas_, &widgets::ArmCanvas::pathPointPicked, this, &RobotWorkbench::pathPointPicked);
}

SerialArmWorkbench::~SerialArmWorkbench()
{
    kit_.silence();
    linkModel_->blockSignals(true);
}

std::string SerialArmWorkbench::kind() const { return SerialArmCase::kKind; }
QWidget* SerialArmWorkbench::canvas() const { return canvas_; }
std::vector<RobotWorkbench::EditorSection> SerialArmWorkbench::editors() { return sections_; }

QStringList SerialArmWorkbench::plotTabs() const
{
    return {"Error and iterations", "Joint angles", "Torques", "Power and energy", "Timing", "Manipulability",
            "Convergence", "Speed-up", "Workers", "Pareto front", "Sensitivity"};
}

QList<QAction*> SerialArmWorkbench::actions() { return {replayAction_}; }

QList<QWidget*> SerialArmWorkbench::playerWidgets() { return {new QLabel(tr("replay")), replay_->paceBox()}; }

QWidget* SerialArmWorkbench::buildPathEditors()
{
    QWidget* box = nullptr;
    QBoxLayout* layout = editorBox(box);
    pathCombo_ = new QComboBox;
    pathCombo_->setObjectName("pathChooser");
    pathCombo_->addItems({"square", "lozenge", "circle", "line", "drawn"});
    colourCombo_ = new QComboBox;
    colourCombo_->setObjectName("colourBy");
    colourCombo_->addItems({tr("colour by worker"), tr("colour by error"), tr("colour by status")});
    layout->addWidget(new QLabel(tr("Path")));
    layout->addWidget(pathCombo_);
    auto* tools = new QHBoxLayout;
    using Tool = widgets::ArmCanvas::Tool;
    // Short names (the three share a dock's width, ~240 px at 1280 x 720), what they do in the tooltips.
    for (auto [name, text, tip, tool] :
         {std::tuple{"toolSelect", "Select", "Click a path point to see the arm there; drag a waypoint to move it", Tool::Select},
          std::tuple{"toolWaypoints", "Waypoints", "Click on the canvas to add waypoints (the path becomes a drawn polyline)", Tool::AddWaypoints},
          std::tuple{"toolFreeHand", "Free-hand", "Draw the path with the mouse", Tool::FreeHand}}) {
        auto* b = new QToolButton;
        b->setObjectName(name);
        b->setText(tr(text));
        b->setToolTip(tr(tip));
        b->setCheckable(true);
        b->setAutoExclusive(true);
        b->setChecked(tool == Tool::Select);
        connect(b, &QToolButton::clicked, this, [this, t = tool] { canvas_->setTool(t); });
        tools->addWidget(b);
    }
    layout->addLayout(tools);
    layout->addWidget(colourCombo_);
    layout->addWidget(new QLabel(tr("Wheel: zoom; right drag: pan; Delete: remove the selected waypoint; "
                                    "drag the diamonds to move passage points.")));
    connect(pathCombo_, &QComboBox::activated, this, [this](int i) {
        if (pathCombo_->itemText(i) == kCsvPathEntry) return;  // the file in use, chosen again
        const std::string type = pathCombo_->itemText(i).toStdString();
        doc_.edit(tr("Choose path %1").arg(pathCombo_->itemText(i)), [&type](Project& p) {
            PathSpec& s = armCase(p).scenario.pathSpec;
            if (type == "drawn") {
                s.type = "polyline";
                if (s.vertices.size() < 2) s.vertices = {Point2(0.2, 0.6), Point2(0.5, 0.7), Point2(0.7, 0.4)};
            } else if (type == "line") {
                s.type = type;
                s.from = Point2(0.2, 0.8);
                s.to = Point2(0.8, 0.2);
                if (s.count < 2) s.count = 1000;
            } else {
                // The seed's shape (arm-square, arm-lozenge, arm-circle): its square was centred on the
                // circle's centre (0.3, 0.5), not the paper's (0.375, 0.5), and its IK was another's.
                // The number of points stays the user's.
                const auto& builtIns = builtInArmScenarios();
                const auto builtIn = std::find_if(builtIns.begin(), builtIns.end(),
                                                  [&](const ArmScenario& a) { return a.name == "arm-" + type; });
                if (builtIn == builtIns.end()) return;  // (the chooser offers the built-ins' shapes only)
                const PathSpec& seed = builtIn->pathSpec;
                const std::size_t count = s.count;
                s.type = seed.type;
                s.centre = seed.centre;
                s.size = seed.size;
                s.startAngle = seed.startAngle;
                s.count = count < 2 ? seed.count : count;
            }
            nameAfterItsPath(armCase(p).scenario, &p.name);
        });
        emit pathEdited();
    });
    connect(colourCombo_, &QComboBox::activated, this, [this] { colourPoints(); });
    return box;
}

QWidget* SerialArmWorkbench::buildLinkEditors()
{
    QWidget* box = nullptr;
    QBoxLayout* layout = editorBox(box);
    linkModel_ = new widgets::LinkTableModel(this);
    connect(linkModel_, &widgets::LinkTableModel::refused, this, &RobotWorkbench::refused);
    auto* table = new QTableView;
    table->setObjectName("linkTable");
    table->setModel(linkModel_);
    table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table->setMinimumHeight(130);
    using Column = widgets::LinkTableModel::Column;
    connect(linkModel_, &widgets::LinkTableModel::linkEdited, this, [this](int row, int column, double si) {
        doc_.edit(tr("Edit link %1 %2").arg(row + 1).arg(widgets::LinkTableModel::fieldName(column)), [=](Project& p) {
            SerialArm& arm = armCase(p).scenario.arm;
            ArmLink& l = arm.links[static_cast<std::size_t>(row)];
            // A link whose inertia is the uniform rod's (m l^2 / 12, the default) stays a uniform rod
            // when its length or mass changes; an inertia set by hand is kept. (Equal first: a length
            // of 1e308 gave the rod inf, and inf - inf is no number, so the rod was lost for good.)
            const double rod = l.mass * l.length * l.length / 12.0;
            const bool uniformRod = l.inertia == rod || std::abs(l.inertia - rod) <= 1e-12 * std::max(1.0, l.inertia);
            switch (column) {
            case Column::Length:
                l.length = si;
                if (uniformRod) l.inertia = l.mass * si * si / 12.0;
                break;
            case Column::Mass:
                l.mass = si;
                if (uniformRod) l.inertia = si * l.length * l.length / 12.0;
                break;
            case Column::Com: l.comDistance = si; break;
            case Column::Inertia: l.inertia = si; break;
            case Column::JointMin: l.jointMin = si; break;
            case Column::JointMax: l.jointMax = si; break;
            case Column::Initial: arm.initialConfiguration[row] = si; break;
            }
        });
        emit pathEdited();
    });
    auto* buttons = new QHBoxLayout;
    auto* addLink = new QToolButton;
    addLink->setText(tr("Add link"));
    addLink->setObjectName("addLink");
    auto* removeLink = new QToolButton;
    removeLink->setText(tr("Remove last link"));
    removeLink->setObjectName("removeLink");
    connect(addLink, &QToolButton::clicked, this, [this] {
        doc_.edit(tr("Add link"), [](Project& p) {
            SerialArm& arm = armCase(p).scenario.arm;
            arm.links.push_back(arm.links.back());
            Eigen::VectorXd& q = arm.initialConfiguration;
            q.conservativeResize(q.size() + 1);
            q[q.size() - 1] = 0.0;
        });
        emit pathEdited();
    });
    connect(removeLink, &QToolButton::clicked, this, [this] {
        if (armCase(doc_.project()).scenario.arm.dof() <= 2) return;
        doc_.edit(tr("Remove link"), [](Project& p) {
            SerialArm& arm = armCase(p).scenario.arm;
            arm.links.pop_back();
            arm.initialConfiguration.conservativeResize(arm.dof());
        });
        emit pathEdited();
    });
    buttons->addWidget(addLink);
    buttons->addWidget(removeLink);
    buttons->addStretch();
    layout->addWidget(new QLabel(tr("<b>Serial arm</b> (links: lengths and COM in mm, angles in degrees)")));
    layout->addWidget(table);
    layout->addLayout(buttons);
    layout->addWidget(kit_.makeForm("armRobot", armRobotFields()));
    return box;
}

QWidget* SerialArmWorkbench::buildIkEditors()
{
    QWidget* box = nullptr;
    QBoxLayout* layout = editorBox(box);
    auto resolve = [this] { emit pathEdited(); };
    kit_.addChoice(layout, "ikMethod", tr("Method (adaptive-gain: the paper's steepest descent with an adaptive gain K; newton: damped Gauss-Newton)"),
                   {"adaptive-gain", "newton"},
                   [](const Project& p) { return armCase(p).scenario.method == IkMethod::AdaptiveGain ? 0 : 1; },
                   [](Project& p, int i) { armCase(p).scenario.method = i == 0 ? IkMethod::AdaptiveGain : IkMethod::Newton; });
    kit_.addChoice(layout, "scheme", tr("Work sharing"), {"chunked", "point-by-point"},
                   [](const Project& p) { return armCase(p).scenario.trajectory.scheme == WorkSharing::Chunked ? 0 : 1; },
                   [](Project& p, int i) { armCase(p).scenario.trajectory.scheme = i == 0 ? WorkSharing::Chunked : WorkSharing::PointByPoint; });
    kit_.addChoice(layout, "seedObjective", tr("Adaptive gain: descent objective (List 1: the distance; eq. 5: the squared error)"),
                   {"distance", "squared-error"},
                   [](const Project& p) { return armCase(p).scenario.adaptiveGain.objective == DescentObjective::Distance ? 0 : 1; },
                   [](Project& p, int i) { armCase(p).scenario.adaptiveGain.objective = i == 0 ? DescentObjective::Distance : DescentObjective::SquaredError; });
    kit_.addChoice(layout, "seedGainPolicy", tr("Adaptive gain: gain K at each new point"), {"reset to K0", "carry over"},
                   [](const Project& p) { return armCase(p).scenario.adaptiveGain.gainPolicy == GainPolicy::ResetPerPoint ? 0 : 1; },
                   [](Project& p, int i) { armCase(p).scenario.adaptiveGain.gainPolicy = i == 0 ? GainPolicy::ResetPerPoint : GainPolicy::CarryOver; });
    kit_.addChoice(layout, "seedOvershoot", tr("Adaptive gain: a step that increases the distance is"), {"kept (List 1)", "rejected and retried"},
                   [](const Project& p) { return armCase(p).scenario.adaptiveGain.overshootPolicy == OvershootPolicy::Keep ? 0 : 1; },
                   [](Project& p, int i) { armCase(p).scenario.adaptiveGain.overshootPolicy = i == 0 ? OvershootPolicy::Keep : OvershootPolicy::Reject; });
    static const QStringList criteria{"none", "joint-centre", "manipulability", "potential-energy"};
    kit_.addChoice(layout, "seedCriterion", tr("Adaptive gain: secondary criterion g inside the descent, E + λg (eq. 3-4)"), criteria,
                   [](const Project& p) { return static_cast<int>(criteria.indexOf(QString::fromStdString(toString(armCase(p).scenario.adaptiveGain.criterion)))); },
                   [](Project& p, int i) { armCase(p).scenario.adaptiveGain.criterion = secondaryCriterionFromString(criteria[i].toStdString()); },
                   resolve);
    kit_.addChoice(layout, "criterion", tr("Newton: secondary criterion in the null space"), criteria,
                   [](const Project& p) { return static_cast<int>(criteria.indexOf(QString::fromStdString(toString(armCase(p).scenario.newton.criterion)))); },
                   [](Project& p, int i) { armCase(p).scenario.newton.criterion = secondaryCriterionFromString(criteria[i].toStdString()); });
    layout->addWidget(kit_.makeForm("ik", ikFields()));
    return box;
}

QWidget* SerialArmWorkbench::buildPlanningEditors()
{
    QWidget* box = nullptr;
    QBoxLayout* layout = editorBox(box);
    layout->addWidget(new QLabel(tr("<b>Serial arm</b> (planned from its IK path)")));
    // Short items, the whole sentence in each item's tooltip: the combo cut "through passages (joint
    // space: the en" in the dock. Named "Plan mode": its undo step read "Undo Plan", as if a run.
    QComboBox* timing = kit_.addChoice(layout, "armTiming", tr("Plan mode"), {tr("through passages (joint space)"), tr("along the path (timed on it)")},
                                       [](const Project& p) { return armCase(p).planning.timing == ArmTiming::AlongPath ? 1 : 0; },
                                       [](Project& p, int i) { armCase(p).planning.timing = i == 1 ? ArmTiming::AlongPath : ArmTiming::ThroughPassages; });
    timing->setItemData(0, tr("In joint space through passage configurations from the IK: the end effector may leave the path between them"), Qt::ToolTipRole);
    timing->setItemData(1, tr("Timed along the IK path: the end effector stays on it"), Qt::ToolTipRole);
    pathObjectiveCombo_ = kit_.addChoice(layout, "armPathObjective", tr("Along the path: objective"),
                                         {tr("time-energy: min Σ h (ι + τᵀUτ)"), tr("time-optimal: min T")},
                                         [](const Project& p) { return armCase(p).planning.pathObjective == PathObjective::TimeOptimal ? 1 : 0; },
                                         [](Project& p, int i) {
                                             ArmPlanningOptions& s = armCase(p).planning;
                                             s.pathObjective = i == 1 ? PathObjective::TimeOptimal : PathObjective::TimeEnergy;
                                             if (i == 0) s.reachabilityOnly = false;  // the fast mode is time-optimal only
                                         });
    reachabilityBox_ = kit_.addSwitch(layout, "armReachabilityOnly", tr("Time-optimal by TOPP-RA alone (instant; no optimisation)"),
                                      [](const Project& p) { return armCase(p).planning.reachabilityOnly; },
                                      [](Project& p, bool on) { armCase(p).planning.reachabilityOnly = on; });
    layout->addWidget(kit_.makeForm("armPlanning", armPlanningFields()));
    return box;
}

void SerialArmWorkbench::show(const Project& p)
{
    const SerialArmCase& arm = armCase(p);
    const QString type = QString::fromStdString(arm.scenario.pathSpec.type);
    // A path read from a CSV file is named so while it is the one used (it read "drawn"); the entry
    // is there only then: choosing a file is File > Import path CSV.
    const int fileEntry = pathCombo_->findText(kCsvPathEntry);
    if (type == "csv" && fileEntry < 0) pathCombo_->addItem(kCsvPathEntry);
    if (type != "csv" && fileEntry >= 0) pathCombo_->removeItem(fileEntry);
    pathCombo_->setCurrentText(type == "csv" ? kCsvPathEntry : type == "polyline" ? QStringLiteral("drawn") : type);
    // K0 is shown in the paper's millimetre units, whose factor depends on the objective.
    kit_.form("ik")->setScale("serial-arm.solver.adaptive_gain.initial_gain", 1.0 / millimetreGainFactor(arm.scenario.adaptiveGain.objective));
    kit_.show(p);
    // The path timing's choices mean something only along the path (the fast mode: time-optimal only).
    const bool alongPath = arm.planning.timing == ArmTiming::AlongPath;
    enableControl(pathObjectiveCombo_, alongPath);
    // ... and the joint-space plan's settings nothing along it (the path points are its grid).
    for (const char* key : {"serial-arm-planning.intervals", "serial-arm-planning.h_min", "serial-arm-planning.h_max", "serial-arm-planning.max_time",
                            "serial-arm-planning.passages", "serial-arm-planning.passage_tolerance", "serial-arm-planning.q",
                            "serial-arm-planning.initial_speed", "serial-arm-planning.initial_acceleration"})
        enableControl(kit_.form("armPlanning")->editor(key), !alongPath);
    enableControl(reachabilityBox_, alongPath && arm.planning.pathObjective == PathObjective::TimeOptimal);
    linkModel_->setArm(arm.scenario.arm);

    // Canvas: the path as the project describes it now.
    // Not beyond the validation's count (a count typed up to 2^31 would be built here, ~34 GB).
    try {
        if (arm.scenario.pathSpec.count > static_cast<std::size_t>(kMaxPathPoints)) throw std::invalid_argument("too many points");
        const Path path = arm.scenario.buildPath();
        canvas_->setPath(toQt(path.points), path.closed);
    } catch (const std::exception&) {
        canvas_->setPath({}, false);
    }
    canvas_->setWaypoints(arm.scenario.pathSpec.type == "polyline" ? toQt(arm.scenario.pathSpec.vertices) : QVector<QPointF>());
    canvas_->setWorkspace(arm.scenario.arm.innerRadius(), arm.scenario.arm.reach());
    // The arm with the links its reach disc is drawn for: a refused link length starts no IK, and the
    // arm stayed drawn with its old links inside the new length's disc.
    drawArmAt(arm.scenario.arm, shownJoints_);
    // ... and the plan's end-effector path, with the arm it was planned with (drawPlannedPath).
    drawPlannedPath(arm.scenario.arm);
    // The passages placed by hand, else where the plan on screen placed them.
    const std::vector<std::size_t>& passages = !arm.planning.passageIndices.empty() ? arm.planning.passageIndices : plannedPassages_;
    QVector<int> shown;
    for (const std::size_t i : passages) shown << static_cast<int>(i);
    canvas_->setPassages(shown);
}

void SerialArmWorkbench::showIssues(const ValidationReport& r)
{
    kit_.showIssues(r);
    linkModel_->setIssues(issuesUnder(r, "serial-arm.robot."));  // its cells are keyed relative to the robot ("links[1].length")
}

void SerialArmWorkbench::drawPlan(const PlanRun* run, const Project& p)
{
    plannedPassages_.clear();
    plannedJoints_.clear();
    plannedArm_.reset();
    if (run) {
        for (const PlannedSample& s : run->samples) plannedJoints_.push_back(s.p);
        plannedPassages_ = run->passagePathIndices;
        if (run->problem)
            if (const auto* robot = dynamic_cast<const SerialArmPlanningRobot*>(&run->problem->robot())) plannedArm_ = robot->arm();
    }
    drawPlannedPath(armCase(p).scenario.arm);
}

void SerialArmWorkbench::drawPlannedPath(const SerialArm& current)
{
    const SerialArm& arm = plannedArm_ ? *plannedArm_ : current;
    QVector<QPointF> samples;
    for (const Eigen::VectorXd& q : plannedJoints_) {
        if (q.size() != arm.dof()) return canvas_->setPlannedPath({});  // planned for another number of links
        const Point2 x = forwardKinematics(arm, q);
        samples << QPointF(x.x(), x.y());
    }
    canvas_->setPlannedPath(samples);
}

void SerialArmWorkbench::setPlanStale(bool stale) { canvas_->setStale(stale); }

void SerialArmWorkbench::showPlannedState(const Project& p, const PlannedSample& state, bool /*atSample*/)
{
    drawArmAt(armCase(p).scenario.arm, state.p);
}

void SerialArmWorkbench::drawArmAt(const SerialArm& arm, const Eigen::VectorXd& q)
{
    shownJoints_ = q;
    canvas_->setRobot(q.size() == arm.dof() ? toQt(jointPositions(arm, q)) : QVector<QPointF>());
}

int SerialArmWorkbench::ikStarted()
{
    // The colours are reset here for the path the canvas shows (resized by the first batch if the
    // run's path differs).
    ik_.reset();       // a replay started during the run would replay its batches with the last run's workers
    replay_->stop();   // one going on would paint the last run's workers over this one's points
    canvas_->clearPointColours();
    replay_->clear();
    liveWorkers_ = 0;
    canvas_->setColourKey({}, {});
    return static_cast<int>(canvas_->pathPoints().size());
}

void SerialArmWorkbench::ikBatch(const LiveIkBatch& b)
{
    QVector<QRgb>& colours = canvas_->pointColours();
    if (colours.size() != static_cast<qsizetype>(b.total)) colours = QVector<QRgb>(static_cast<qsizetype>(b.total), 0);
    int workers = liveWorkers_;
    for (std::size_t k = 0; k < b.indices.size(); ++k) {
        const PointRecord& r = b.record(k);
        colours[b.indices[k]] = r.status == IkStatus::Unreachable ? kUnreachableColour : workerColour(r.worker);
        workers = std::max(workers, r.worker + 1);
    }
    // A live run paints by worker whatever the colour box says (the errors come with the result).
    if (workers != liveWorkers_) {
        liveWorkers_ = workers;
        canvas_->setColourKey(tr("IK worker (solving)"), workerKey(workers));
    }
    canvas_->pointsRecoloured(b.indices, 0, b.indices.size());
    replay_->record(b);
}

void SerialArmWorkbench::ikFinished(std::shared_ptr<const IkRun> run)
{
    ik_ = std::move(run);
    colourPoints();
}

void SerialArmWorkbench::clearIk()
{
    ik_.reset();
    replay_->stop();  // a replay going on would paint the last project's colours on
    replay_->clear();
    canvas_->clearPointColours();
    canvas_->setColourKey({}, {});
    // No arm drawn at the last project's joint angles (show() draws it at shownJoints_ on every refresh).
    shownJoints_.resize(0);
    canvas_->setRobot({});
}

void SerialArmWorkbench::colourPoints()
{
    // A replay going on would paint workers over these colours under their key: it stops (and
    // comes back here).
    if (replay_->isPlaying()) {
        replay_->stop();  // its finished() comes back here
        return;
    }
    if (!ik_) return;
    const PathIkResult& r = ik_->result;
    QVector<QRgb> colours(static_cast<qsizetype>(r.size()), 0);
    // The tolerance the points were solved to (a result that does not know it: its worst error).
    const double tolerance = r.tolerance > 0.0 ? r.tolerance : std::max(1e-12, r.worstError());
    const auto by = static_cast<ColourBy>(colourCombo_->currentIndex());
    for (std::size_t i = 0; i < r.size(); ++i) {
        const PointRecord& rec = r.points[i];
        QRgb c = 0;
        if (rec.status == IkStatus::NotSolved) c = 0;
        else if (rec.status == IkStatus::Unreachable) c = kUnreachableColour;
        else if (by == ColourBy::Worker) c = workerColour(rec.worker);
        else if (by == ColourBy::Error) c = ikErrorColour(rec.error, tolerance);
        else c = rec.status == IkStatus::Converged ? kConvergedColour : kNotConvergedColour;
        colours[static_cast<qsizetype>(i)] = c;
    }
    canvas_->setPointColours(colours);
    const QString solver = QString::fromStdString(ik_->solverName);
    if (by == ColourBy::Worker) canvas_->setColourKey(tr("IK worker (%1)").arg(solver), workerKey(r.threads));
    else if (by == ColourBy::Error) canvas_->setColourKey(tr("Position error (%1)").arg(solver), errorKey(tolerance));
    else canvas_->setColourKey(tr("IK status (%1)").arg(solver), statusKey());
}

QString SerialArmWorkbench::showIkPoint(const Project& p, const IkRun& ik, int index)
{
    if (index < 0 || index >= static_cast<int>(ik.result.size()) || !ik.result.joints.col(index).allFinite()) return {};
    drawArmAt(armCase(p).scenario.arm, ik.result.joints.col(index));
    const PointRecord& r = ik.result.points[static_cast<std::size_t>(index)];
    return tr("point %1: error %2 mm, %3 it., worker %4").arg(index).arg(r.error * 1e3, 0, 'g', 3).arg(r.iterations).arg(r.worker);
}

void SerialArmWorkbench::cancel() { replay_->stop(); }

}  // namespace variplan::gui
