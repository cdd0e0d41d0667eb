#include "robots/PlanarPkmWorkbench.h"

#include "PassageEditor.h"
#include "PlanarPkmCanvas.h"
#include "PlotBoard.h"
#include "robots/PlanarPkmFields.h"

#include <QLabel>
#include <QVBoxLayout>
#include <qcustomplot.h>

namespace variplan::gui {

PlanarPkmWorkbench::PlanarPkmWorkbench(ProjectDocument& document, QObject* parent)
    : RobotWorkbench(document, parent), kit_(document, this)
{
    canvas_ = new widgets::PlanarPkmCanvas;
    sections_ = {{Panel::Robot, buildRobotEditors()}, {Panel::Planning, buildPlanningEditors()}};
    connect(canvas_, &widgets::TaskPointCanvas::pointEdited, this, [this](widgets::TaskPointCanvas::Handle h, int index, QPointF w, bool dragging) {
        doc_.dragEdit(tr("Move PKM point"), [&](Project& p) { moveTaskPoint(pkmCase(p).settings, h, index, w); }, dragging);
    });
}

PlanarPkmWorkbench::~PlanarPkmWorkbench()
{
    kit_.silence();
}

std::string PlanarPkmWorkbench::kind() const { return PlanarPkmCase::kKind; }
QWidget* PlanarPkmWorkbench::canvas() const { return canvas_; }

QStringList PlanarPkmWorkbench::plotTabs() const
{
    return {"Torques", "Power and energy", "Timing", "Manipulability", "Convergence", "Pareto front", "Sensitivity"};
}

QWidget* PlanarPkmWorkbench::buildRobotEditors()
{
    QWidget* box = nullptr;
    QBoxLayout* layout = editorBox(box);
    layout->addWidget(new QLabel(tr("<b>Planar PKM</b> (lengths in mm)")));
    layout->addWidget(kit_.makeForm("pkmRobot", pkmRobotFields()));
    kit_.addSwitch(layout, "pkmActuator", tr("Actuator model: ballscrew and motor inertia and damping (eq. 34-35)"),
                   [](const Project& p) { return pkmCase(p).pkm.actuator.enabled; }, [](Project& p, bool on) { pkmCase(p).pkm.actuator.enabled = on; });
    layout->addWidget(kit_.makeForm("pkmActuator", pkmActuatorFields()));
    kit_.addSwitch(layout, "pkmFriction", tr("Slider friction: viscous and Coulomb (eq. 42-44)"),
                   [](const Project& p) { return pkmCase(p).pkm.friction.enabled; }, [](Project& p, bool on) { pkmCase(p).pkm.friction.enabled = on; });
    layout->addWidget(kit_.makeForm("pkmFriction", pkmFrictionFields()));
    return box;
}

QWidget* PlanarPkmWorkbench::buildPlanningEditors()
{
    QWidget* box = nullptr;
    QBoxLayout* layout = editorBox(box);
    layout->addWidget(new QLabel(tr("<b>Planar PKM</b>")));
    using Form = TimeEnergyWeights::SingularityForm;
    layout->addWidget(kit_.makeForm("pkmPlanning", pkmPlanningFields()));
    kit_.addChoice(layout, "pkmType2Condition", tr("Type-2 row keeps away from"),
                   {tr("legs parallel (det J⁻¹ = 0: the geometric condition)"), tr("a leg vertical (x + r = R: the paper's eq. 112)")},
                   [](const Project& p) { return pkmCase(p).settings.type2Condition == Type2Condition::LegsParallel ? 0 : 1; },
                   [](Project& p, int i) { pkmCase(p).settings.type2Condition = i == 0 ? Type2Condition::LegsParallel : Type2Condition::LegVertical; });
    kit_.addChoice(layout, "pkmDeltaForm", tr("Singularity cost δ"),
                   {tr("integrated: δ h_k ϖ in the time integral (eq. 83-84)"), tr("per sample: δ ϖ at each sample")},
                   [](const Project& p) { return pkmCase(p).settings.weights.deltaForm == Form::Integrated ? 0 : 1; },
                   [](Project& p, int i) { pkmCase(p).settings.weights.deltaForm = i == 0 ? Form::Integrated : Form::PerSample; });
    passages_ = new PassageEditor(doc_, [](Project& p) -> TimeEnergySettings& { return pkmCase(p).settings; }, this);
    connect(passages_, &PassageEditor::refused, this, &RobotWorkbench::refused);
    layout->addWidget(passages_->widget());
    return box;
}

void PlanarPkmWorkbench::activated() { canvas_->fitAll(); }

void PlanarPkmWorkbench::show(const Project& p)
{
    kit_.show(p);
    const PlanarPkmCase& c = pkmCase(p);
    passages_->show(c.settings.passages);
    ValidationReport r;
    c.pkm.collectIssues(r);
    if (r.ok()) canvas_->setPkm(c.pkm, c.settings.type1Margin, c.settings.type2Margin, c.settings.type2Condition);
    canvas_->setRefusedMachine(refusedMachineIssue(r));
    QVector<QPointF> passages;
    for (const PassagePoint& pp : c.settings.passages) passages << QPointF(pp.position[0], pp.position[1]);
    canvas_->setPoints(QPointF(c.settings.start[0], c.settings.start[1]), QPointF(c.settings.target[0], c.settings.target[1]), passages);
}

void PlanarPkmWorkbench::showIssues(const ValidationReport& r)
{
    kit_.showIssues(r);
    passages_->showIssues(issuesUnder(r, "planar-pkm.planning."));
}

void PlanarPkmWorkbench::drawPlan(const PlanRun* run, const Project&) { canvas_->setPlannedPath(plannedPositions(run)); }

void PlanarPkmWorkbench::setPlanStale(bool stale) { canvas_->setStale(stale); }

void PlanarPkmWorkbench::showPlannedState(const Project&, const PlannedSample& state, bool)
{
    canvas_->setPose(QPointF(state.p[0], state.p[1]));
}

void PlanarPkmWorkbench::plotPlan(PlotBoard& board, const PlanRun& run, const Project& project, const QString&)
{
    // The singularity margins along the planned samples, against their bounds.
    const PlanarPkmCase& c = pkmCase(project);
    auto* mp = board.panel("Manipulability");
    mp->clearAll();
    mp->plot()->xAxis->setLabel("time [s]");
    mp->plot()->yAxis->setLabel("singularity margin (sine)");
    QVector<double> t, m1, m2;
    for (const PlannedSample& smp : run.samples) {
        const SingularityMargins m = singularityMargins(c.pkm, Point2(smp.p[0], smp.p[1]));
        t << smp.t;
        m1 << m.type1;
        m2 << (c.settings.type2Condition == Type2Condition::LegsParallel ? m.type2 : m.paperType2);
    }
    const double tEnd = t.isEmpty() ? 1.0 : t.back();
    mp->graph(0, "type-1 margin", PlotBoard::seriesColour(3));
    mp->graph(1, "type-2 margin", PlotBoard::seriesColour(0));
    mp->setData(0, t, m1);
    mp->setData(1, t, m2);
    mp->graph(2, "type-1 bound", PlotBoard::seriesColour(3))->setPen(QPen(PlotBoard::seriesColour(3), 1, Qt::DashLine));
    mp->setData(2, {0.0, tEnd}, {c.settings.type1Margin, c.settings.type1Margin});
    mp->graph(3, "type-2 bound", PlotBoard::seriesColour(0))->setPen(QPen(PlotBoard::seriesColour(0), 1, Qt::DashLine));
    mp->setData(3, {0.0, tEnd}, {c.settings.type2Margin, c.settings.type2Margin});
    mp->refresh();
}

}  // namespace variplan::gui
