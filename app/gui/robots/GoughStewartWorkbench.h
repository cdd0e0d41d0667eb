#pragma once
// The Gough-Stewart platform in the window: its masses, strokes, limits, actuator and friction
// switches, its poses (start, target, passages) in the pose table; its canvas in three views with
// the legs coloured by force, and its leg lengths and distance to the singularity along a plan.

#include "EditorKit.h"
#include "robots/RobotWorkbench.h"

namespace variplan::widgets {
class GoughStewartCanvas;
class PoseTableModel;
}

class QTableView;

namespace variplan::gui {

class GoughStewartWorkbench : public RobotWorkbench {
    Q_OBJECT
public:
    explicit GoughStewartWorkbench(ProjectDocument& document, QObject* parent = nullptr);
    ~GoughStewartWorkbench() override;

    std::string kind() const override;
    QString title() const override { return tr("Gough-Stewart platform (seed 001, 6-DOF)"); }
    QString shortName() const override { return "hexapod"; }
    QWidget* canvas() const override;
    /// Planned with Ipopt on 12 intervals, drawn mid-motion with its legs coloured by force.
    Showcase showcase() const override { return {12, "planIpopt", false, 6, {1000, 760}, {"Leg lengths", "Torques", "Manipulability"}, {}}; }
    std::vector<EditorSection> editors() override { return sections_; }
    QStringList plotTabs() const override;

    void show(const Project& project) override;
    void showIssues(const ValidationReport& report) override;
    void drawPlan(const PlanRun* run, const Project& project) override;
    void setPlanStale(bool stale) override;
    void showPlannedState(const Project& project, const PlannedSample& state, bool atSample) override;
    QString forceAxis() const override { return tr("leg force [N]"); }
    QString forceSymbol() const override { return "F"; }
    QString forcesTitle() const override { return tr("Leg forces"); }
    QString manipulabilityTitle() const override { return tr("Singularity margin"); }
    void plotPlan(PlotBoard& board, const PlanRun& run, const Project& project, const QString& solver) override;
    QStringList planPlots() const override { return {"Leg lengths", "Manipulability"}; }

private:
    QWidget* buildRobotEditors();
    QWidget* buildPlanningEditors();
    QWidget* buildPoseEditor();

    EditorKit kit_;
    widgets::GoughStewartCanvas* canvas_ = nullptr;
    std::vector<EditorSection> sections_;
    widgets::PoseTableModel* poseModel_ = nullptr;
    QTableView* poseTable_ = nullptr;
};

}  // namespace variplan::gui
