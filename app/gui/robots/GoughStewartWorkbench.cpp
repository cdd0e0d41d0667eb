#include "robots/GoughStewartWorkbench.h"

#include "GoughStewartCanvas.h"
#include "PlotBoard.h"
#include "PoseTableModel.h"
#include "dynamics/GoughStewartDynamics.h"
#include "model/GoughStewart.h"
#include "robots/GoughStewartFields.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QTableView>
#include <QToolButton>
#include <QVBoxLayout>
#include <qcustomplot.h>

namespace variplan::gui {

GoughStewartWorkbench::GoughStewartWorkbench(ProjectDocument& document, QObject* parent)
    : RobotWorkbench(document, parent), kit_(document, this)
{
    canvas_ = new widgets::GoughStewartCanvas;
    sections_ = {{Panel::Robot, buildRobotEditors()}, {Panel::Planning, buildPlanningEditors()}};
}

GoughStewartWorkbench::~GoughStewartWorkbench()
{
    kit_.silence();
    poseModel_->blockSignals(true);
}

std::string GoughStewartWorkbench::kind() const { return GoughStewartCase::kKind; }
QWidget* GoughStewartWorkbench::canvas() const { return canvas_; }

QStringList GoughStewartWorkbench::plotTabs() const
{
    return {"Torques", "Power and energy", "Timing", "Leg lengths", "Manipulability", "Convergence", "Pareto front", "Sensitivity"};
}

QWidget* GoughStewartWorkbench::buildRobotEditors()
{
    QWidget* box = nullptr;
    QBoxLayout* layout = editorBox(box);
    layout->addWidget(new QLabel(tr("<b>Gough-Stewart platform</b> (lengths in mm; joint points in the scenario file)")));
    layout->addWidget(kit_.makeForm("hexapodRobot", hexapodRobotFields()));
    kit_.addSwitch(layout, "hexapodActuator", tr("Actuator model: ballscrew inertia and damping on each leg (eq. 34-39)"),
                   [](const Project& p) { return goughStewartOf(p).hexapod.actuator.enabled; },
                   [](Project& p, bool on) { goughStewartOf(p).hexapod.actuator.enabled = on; });
    kit_.addSwitch(layout, "hexapodFriction", tr("Leg friction: viscous and Coulomb (eq. 42-44)"),
                   [](const Project& p) { return goughStewartOf(p).hexapod.friction.enabled; },
                   [](Project& p, bool on) { goughStewartOf(p).hexapod.friction.enabled = on; });
    return box;
}

QWidget* GoughStewartWorkbench::buildPlanningEditors()
{
    QWidget* box = nullptr;
    QBoxLayout* layout = editorBox(box);
    layout->addWidget(new QLabel(tr("<b>Gough-Stewart platform</b>")));
    layout->addWidget(kit_.makeForm("hexapodPlanning", hexapodPlanningFields()));
    using Form = TimeEnergyWeights::SingularityForm;
    kit_.addChoice(layout, "hexapodDeltaForm", tr("Singularity cost δ"),
                   {tr("integrated: δ h_k ϖ in the time integral (eq. 83-84)"), tr("per sample: δ ϖ at each sample")},
                   [](const Project& p) { return goughStewartOf(p).settings.weights.deltaForm == Form::Integrated ? 0 : 1; },
                   [](Project& p, int i) { goughStewartOf(p).settings.weights.deltaForm = i == 0 ? Form::Integrated : Form::PerSample; });
    layout->addWidget(buildPoseEditor());
    return box;
}

QWidget* GoughStewartWorkbench::buildPoseEditor()
{
    QWidget* box = nullptr;
    QBoxLayout* layout = editorBox(box);
    poseModel_ = new widgets::PoseTableModel(this);
    connect(poseModel_, &widgets::PoseTableModel::refused, this, &RobotWorkbench::refused);
    poseTable_ = new QTableView;
    poseTable_->setObjectName("poseTable");
    poseTable_->setModel(poseModel_);
    poseTable_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    poseTable_->setMinimumHeight(120);
    using Column = widgets::PoseTableModel::Column;
    connect(poseModel_, &widgets::PoseTableModel::poseEdited, this, [this](int row, int column, double si) {
        const QString what = row == 0 ? tr("start pose") : row == 1 ? tr("target pose") : tr("passage pose %1").arg(row - 1);
        doc_.edit(tr("Edit %1").arg(what), [=](Project& p) {
            TimeEnergySettings& s = goughStewartOf(p).settings;
            if (row < widgets::PoseTableModel::kFirstPassageRow) {
                (row == 0 ? s.start : s.target)[column] = si;
                return;
            }
            PassagePoint& pp = s.passages[static_cast<std::size_t>(row - widgets::PoseTableModel::kFirstPassageRow)];
            if (column < Column::PositionTolerance) {
                pp.position[column] = si;
                return;
            }
            pp.tolerances = pp.tolerancesFor(6);
            for (int c = column == Column::PositionTolerance ? 0 : 3, e = c + 3; c < e; ++c) pp.tolerances[c] = si;
        });
    });
    auto* buttons = new QHBoxLayout;
    auto* add = new QToolButton;
    add->setText(tr("Add passage"));  // short: the two share a dock's width
    add->setToolTip(tr("Add a passage pose before the target (the platform passes through it)"));
    add->setObjectName("addPassagePose");
    auto* remove = new QToolButton;
    remove->setText(tr("Remove passage"));
    remove->setToolTip(tr("Remove the selected passage pose (or the last one)"));
    remove->setObjectName("removePassagePose");
    connect(add, &QToolButton::clicked, this, [this] {
        // Halfway (in every coordinate) between the last pose passed and the target, 1 mm / 2 mrad.
        doc_.edit(tr("Add passage pose"), [](Project& p) {
            TimeEnergySettings& s = goughStewartOf(p).settings;
            const Eigen::VectorXd from = s.passages.empty() ? s.start : s.passages.back().position;
            PassagePoint pp(0.5 * (from + s.target), 1e-3, -1);
            pp.tolerances = (Vector6d() << 1e-3, 1e-3, 1e-3, 2e-3, 2e-3, 2e-3).finished();
            s.passages.push_back(pp);
        });
    });
    connect(remove, &QToolButton::clicked, this, [this] {
        const auto& passages = goughStewartOf(doc_.project()).settings.passages;
        if (passages.empty()) return;
        const QModelIndex current = poseTable_->currentIndex();
        int j = current.isValid() ? current.row() - widgets::PoseTableModel::kFirstPassageRow : -1;
        if (j < 0) j = static_cast<int>(passages.size()) - 1;
        doc_.edit(tr("Remove passage pose %1").arg(j + 1), [j](Project& p) {
            auto& list = goughStewartOf(p).settings.passages;
            if (j >= 0 && j < static_cast<int>(list.size())) list.erase(list.begin() + j);
        });
    });
    buttons->addWidget(add);
    buttons->addWidget(remove);
    buttons->addStretch();
    layout->addWidget(new QLabel(tr("Poses: x, y, z in mm, roll, pitch, yaw in degrees (R = Rz(yaw) Ry(pitch) Rx(roll))")));
    layout->addWidget(poseTable_);
    layout->addLayout(buttons);
    return box;
}

void GoughStewartWorkbench::show(const Project& p)
{
    kit_.show(p);
    const GoughStewartCase& c = goughStewartOf(p);
    const TimeEnergySettings& s = c.settings;
    poseModel_->setPoses(s.start, s.target, s.passages);
    ValidationReport r;
    c.hexapod.collectIssues(r);
    if (r.ok()) canvas_->setHexapod(c.hexapod);
    canvas_->setRefusedMachine(refusedMachineIssue(r));
    std::vector<Vector6d> passages;
    for (const PassagePoint& pp : s.passages)
        if (pp.position.size() == 6) passages.push_back(pp.position);
    if (s.start.size() == 6 && s.target.size() == 6) canvas_->setPoses(s.start, s.target, passages);
}

void GoughStewartWorkbench::showIssues(const ValidationReport& r)
{
    kit_.showIssues(r);
    poseModel_->setIssues(issuesUnder(r, "gough-stewart.planning."));
}

void GoughStewartWorkbench::drawPlan(const PlanRun* run, const Project&)
{
    std::vector<Vector6d> poses;
    if (run)
        for (const PlannedSample& s : run->samples) poses.push_back(s.p);
    canvas_->setPlannedPath(poses);
    if (!run) canvas_->setPose(std::nullopt);  // at the start, its legs by stroke: no plan's forces stay
}

void GoughStewartWorkbench::setPlanStale(bool stale)
{
    // A stale plan is not played: the platform stands at the start (as the planar machines do).
    canvas_->setStale(stale);
    if (stale) canvas_->setPose(std::nullopt);
}

void GoughStewartWorkbench::showPlannedState(const Project& p, const PlannedSample& state, bool atSample)
{
    // Between samples the forces are the inverse dynamics at the interpolated state.
    const Vector6d pose(state.p);
    if (atSample) canvas_->setPose(pose, Vector6d(state.tau));
    else canvas_->setPose(pose, hexapodLegForces(goughStewartOf(p).hexapod, pose, Vector6d(state.w), Vector6d(state.v)));
}

void GoughStewartWorkbench::plotPlan(PlotBoard& board, const PlanRun& run, const Project& project, const QString& solver)
{
    // The six legs against their strokes, and the distance to the singularity, along the plan.
    const GoughStewartCase& c = goughStewartOf(project);
    const GoughStewart& g = c.hexapod;
    auto* lp = board.panel("Leg lengths");
    lp->clearAll();
    lp->plot()->xAxis->setLabel("time [s]");  // a switch of robot clears a robot's own plots' titles
    lp->plot()->yAxis->setLabel("leg length [mm]");
    std::vector<QVector<double>> legs(6);
    QVector<double> t, det;
    for (const PlannedSample& smp : run.samples) {
        const Vector6d l = legLengths(g, Vector6d(smp.p));
        t << smp.t;
        for (int i = 0; i < 6; ++i) legs[static_cast<std::size_t>(i)] << l[i] * 1e3;
        det << singularityMeasures(g, Vector6d(smp.p)).relativeDeterminant;
    }
    const double tEnd = t.isEmpty() ? 1.0 : t.back();
    for (int i = 0; i < 6; ++i) {
        lp->graph(i, QString("l%1 (%2)").arg(i + 1).arg(solver), PlotBoard::seriesColour(i));
        lp->setData(i, t, legs[static_cast<std::size_t>(i)]);
    }
    for (int side = 0; side < 2; ++side) {
        auto* gr = lp->graph(6 + side, side == 0 ? QString("stroke") : QString(), Qt::gray);
        gr->setPen(QPen(Qt::gray, 1, Qt::DashLine));
        const double v = (side == 0 ? g.legMin : g.legMax) * 1e3;
        lp->setData(6 + side, {0.0, tEnd}, {v, v});
        if (side == 1) gr->removeFromLegend();
    }
    lp->setNote(run.result.status == PlanStatus::Cancelled ? tr("partial: cancelled (last iterate)") : QString());
    lp->refresh();
    auto* mp = board.panel("Manipulability");
    mp->clearAll();
    mp->plot()->xAxis->setLabel("time [s]");
    mp->plot()->yAxis->setLabel("det J⁻¹ / det J⁻¹(home)");
    mp->graph(0, "det J⁻¹ ratio", PlotBoard::seriesColour(0));
    mp->setData(0, t, det);
    mp->graph(1, "singularity margin", PlotBoard::seriesColour(0))->setPen(QPen(PlotBoard::seriesColour(0), 1, Qt::DashLine));
    mp->setData(1, {0.0, tEnd}, {c.singularityMargin, c.singularityMargin});
    mp->refresh();
}

}  // namespace variplan::gui
