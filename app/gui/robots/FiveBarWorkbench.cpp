#include "robots/FiveBarWorkbench.h"

#include "FiveBarCanvas.h"
#include "PassageEditor.h"
#include "PlotBoard.h"
#include "robots/FiveBarFields.h"

#include <QLabel>
#include <QVBoxLayout>
#include <qcustomplot.h>

namespace variplan::gui {

FiveBarWorkbench::FiveBarWorkbench(ProjectDocument& document, QObject* parent) : RobotWorkbench(document, parent), kit_(document, this)
{
    canvas_ = new widgets::FiveBarCanvas;
    sections_ = {{Panel::Robot, buildRobotEditors()}, {Panel::Planning, buildPlanningEditors()}};
    connect(canvas_, &widgets::TaskPointCanvas::pointEdited, this, [this](widgets::TaskPointCanvas::Handle h, int index, QPointF w, bool dragging) {
        doc_.dragEdit(tr("Move five-bar point"), [&](Project& p) { moveTaskPoint(fiveBarOf(p).settings, h, index, w); }, dragging);
    });
}

FiveBarWorkbench::~FiveBarWorkbench() { kit_.silence(); }

std::string FiveBarWorkbench::kind() const { return FiveBarCase::kKind; }
QWidget* FiveBarWorkbench::canvas() const { return canvas_; }

QStringList FiveBarWorkbench::plotTabs() const
{
    return {"Torques", "Power and energy", "Timing", "Manipulability", "Joint angles", "Convergence", "Pareto front", "Sensitivity"};
}

QWidget* FiveBarWorkbench::buildRobotEditors()
{
    QWidget* box = nullptr;
    QBoxLayout* layout = editorBox(box);
    layout->addWidget(new QLabel(tr("<b>Planar five-bar</b> (lengths in mm; uniform links)")));
    layout->addWidget(kit_.makeForm("fiveBarRobot", fiveBarRobotFields()));
    kit_.addChoice(layout, "fiveBarWorkingMode", tr("Working mode (each leg's elbow, + counter-clockwise of the joint-to-tool line)"),
                   {tr("+- both elbows out"), tr("-+ both elbows in"), tr("++"), tr("--")},
                   [](const Project& p) {
                       const std::string m = workingModeString(fiveBarOf(p).bar.elbows);
                       return m == "+-" ? 0 : m == "-+" ? 1 : m == "++" ? 2 : 3;
                   },
                   [](Project& p, int i) { fiveBarOf(p).bar.elbows = workingModeFromString(i == 0 ? "+-" : i == 1 ? "-+" : i == 2 ? "++" : "--"); });
    kit_.addChoice(layout, "fiveBarAssemblyMode", tr("Assembly mode (the side of the elbows' line the tool stays on)"),
                   {tr("+ tool beyond the elbows"), tr("- tool between the elbows and the base")},
                   [](const Project& p) { return fiveBarOf(p).bar.assembly > 0 ? 0 : 1; },
                   [](Project& p, int i) { fiveBarOf(p).bar.assembly = i == 0 ? 1 : -1; });
    return box;
}

QWidget* FiveBarWorkbench::buildPlanningEditors()
{
    QWidget* box = nullptr;
    QBoxLayout* layout = editorBox(box);
    layout->addWidget(new QLabel(tr("<b>Planar five-bar</b>")));
    layout->addWidget(kit_.makeForm("fiveBarPlanning", fiveBarPlanningFields()));
    using Form = TimeEnergyWeights::SingularityForm;
    kit_.addChoice(layout, "fiveBarDeltaForm", tr("Singularity cost δ"),
                   {tr("integrated: δ h_k ϖ in the time integral (eq. 83-84)"), tr("per sample: δ ϖ at each sample")},
                   [](const Project& p) { return fiveBarOf(p).settings.weights.deltaForm == Form::Integrated ? 0 : 1; },
                   [](Project& p, int i) { fiveBarOf(p).settings.weights.deltaForm = i == 0 ? Form::Integrated : Form::PerSample; });
    passages_ = new PassageEditor(doc_, [](Project& p) -> TimeEnergySettings& { return fiveBarOf(p).settings; }, this);
    connect(passages_, &PassageEditor::refused, this, &RobotWorkbench::refused);
    layout->addWidget(passages_->widget());
    return box;
}

void FiveBarWorkbench::activated() { canvas_->fitAll(); }

void FiveBarWorkbench::show(const Project& p)
{
    kit_.show(p);
    const FiveBarCase& c = fiveBarOf(p);
    passages_->show(c.settings.passages);
    ValidationReport r;
    c.bar.collectIssues(r);
    if (r.ok()) canvas_->setFiveBar(c.bar, c.settings.type1Margin, c.settings.type2Margin);
    canvas_->setRefusedMachine(refusedMachineIssue(r));
    QVector<QPointF> passages;
    for (const PassagePoint& pp : c.settings.passages) passages << QPointF(pp.position[0], pp.position[1]);
    canvas_->setPoints(QPointF(c.settings.start[0], c.settings.start[1]), QPointF(c.settings.target[0], c.settings.target[1]), passages);
}

void FiveBarWorkbench::showIssues(const ValidationReport& r)
{
    kit_.showIssues(r);
    passages_->showIssues(issuesUnder(r, "five-bar.planning."));
}

void FiveBarWorkbench::drawPlan(const PlanRun* run, const Project&) { canvas_->setPlannedPath(plannedPositions(run)); }

void FiveBarWorkbench::setPlanStale(bool stale) { canvas_->setStale(stale); }

void FiveBarWorkbench::showPlannedState(const Project&, const PlannedSample& state, bool) { canvas_->setPose(QPointF(state.p[0], state.p[1])); }

void FiveBarWorkbench::plotPlan(PlotBoard& board, const PlanRun& run, const Project& project, const QString& solver)
{
    // Its singularity margins against their bounds, and the actuated joints' angles, along the plan.
    const FiveBarCase& c = fiveBarOf(project);
    QVector<double> t, m1, m2, m3, q1, q2;
    for (const PlannedSample& s : run.samples) {
        const Point2 p(s.p[0], s.p[1]);
        const FiveBarMargins m = fiveBarMargins(c.bar, p);
        const auto theta = fiveBarInverseKinematics(c.bar, p);
        t << s.t;
        m1 << m.type1[0];
        m2 << m.type1[1];
        m3 << m.type2;
        q1 << (theta ? (*theta)[0] * kShownDeg : qQNaN());
        q2 << (theta ? (*theta)[1] * kShownDeg : qQNaN());
    }
    const double tEnd = t.isEmpty() ? 1.0 : t.back();
    auto* mp = board.panel("Manipulability");
    mp->clearAll();
    mp->plot()->xAxis->setLabel("time [s]");
    mp->plot()->yAxis->setLabel("singularity margin (sine)");
    mp->graph(0, "type-1 margin, leg 1", PlotBoard::seriesColour(3));
    mp->graph(1, "type-1 margin, leg 2", PlotBoard::seriesColour(1));
    mp->graph(2, "type-2 margin", PlotBoard::seriesColour(0));
    mp->setData(0, t, m1);
    mp->setData(1, t, m2);
    mp->setData(2, t, m3);
    mp->graph(3, "type-1 bound", PlotBoard::seriesColour(3))->setPen(QPen(PlotBoard::seriesColour(3), 1, Qt::DashLine));
    mp->setData(3, {0.0, tEnd}, {c.settings.type1Margin, c.settings.type1Margin});
    mp->graph(4, "type-2 bound", PlotBoard::seriesColour(0))->setPen(QPen(PlotBoard::seriesColour(0), 1, Qt::DashLine));
    mp->setData(4, {0.0, tEnd}, {c.settings.type2Margin, c.settings.type2Margin});
    mp->refresh();
    auto* jp = board.panel("Joint angles");
    jp->clearAll();
    jp->plot()->xAxis->setLabel("time [s]");
    jp->plot()->yAxis->setLabel("actuated joint angle [deg]");
    jp->graph(0, QString("θ1 (%1)").arg(solver), PlotBoard::seriesColour(0));
    jp->graph(1, QString("θ2 (%1)").arg(solver), PlotBoard::seriesColour(1));
    jp->setData(0, t, q1);
    jp->setData(1, t, q2);
    jp->refresh();
}

}  // namespace variplan::gui
