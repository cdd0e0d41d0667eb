#pragma once
// The serial arm in the window: its path (chosen, clicked, drawn free-hand or imported), the link
// table, the IK solvers' and the trajectory's settings, its planning; its canvas with the path
// coloured as the IK workers solve it, the replay of the IK batches, and the arm drawn at a path
// point or on its plan.

#include "EditorKit.h"
#include "robots/RobotWorkbench.h"

#include <optional>

class QComboBox;
class QCheckBox;
class QTableView;

namespace variplan::widgets {
class ArmCanvas;
class LinkTableModel;
}

namespace variplan::gui {

class BatchReplay;

class SerialArmWorkbench : public RobotWorkbench {
    Q_OBJECT
public:
    explicit SerialArmWorkbench(ProjectDocument& document, QObject* parent = nullptr);
    ~SerialArmWorkbench() override;

    std::string kind() const override;
    QString title() const override { return tr("Serial arm (seed 000)"); }
    QString shortName() const override { return "arm"; }
    QWidget* canvas() const override;
    Showcase showcase() const override
    {
        // The circle solved, AL and Ipopt compared, every study; then timed along its path.
        return {0, "compare", true, 12, {900, 700}, {},
                {{"along-path", {{"timing", "path"}}, "planAl", {"Timing", "Torques", "Power and energy", "Pareto front", "Sensitivity"}}}};
    }
    std::vector<EditorSection> editors() override;
    QStringList plotTabs() const override;
    QList<QAction*> actions() override;
    QList<QWidget*> playerWidgets() override;

    void show(const Project& project) override;
    void showIssues(const ValidationReport& report) override;
    void drawPlan(const PlanRun* run, const Project& project) override;
    void setPlanStale(bool stale) override;
    void showPlannedState(const Project& project, const PlannedSample& state, bool atSample) override;
    QString forceAxis() const override { return tr("joint torque [N m]"); }
    QString forceSymbol() const override { return "tau"; }

    int ikStarted() override;
    void ikBatch(const LiveIkBatch& batch) override;
    void ikFinished(std::shared_ptr<const IkRun> run) override;
    void clearIk() override;
    QString showIkPoint(const Project& project, const IkRun& ik, int index) override;
    void cancel() override;

private:
    enum class ColourBy { Worker, Error, Status };
    QWidget* buildPathEditors();
    QWidget* buildLinkEditors();
    QWidget* buildIkEditors();
    QWidget* buildPlanningEditors();
    void colourPoints();

    EditorKit kit_;
    widgets::ArmCanvas* canvas_ = nullptr;
    BatchReplay* replay_ = nullptr;
    QAction* replayAction_ = nullptr;
    std::vector<EditorSection> sections_;
    widgets::LinkTableModel* linkModel_ = nullptr;
    QComboBox* pathCombo_ = nullptr;
    QComboBox* colourCombo_ = nullptr;
    QComboBox* pathObjectiveCombo_ = nullptr;  ///< greyed out unless planned along its path
    QCheckBox* reachabilityBox_ = nullptr;     ///< greyed out unless along the path and time-optimal
    std::shared_ptr<const IkRun> ik_;          ///< the IK its points are coloured by
    int liveWorkers_ = 0;                      ///< workers seen so far in a live run (its colour key)
    std::vector<std::size_t> plannedPassages_;  ///< where the shown plan placed its passages (path points)
    /// The joint angles the arm is drawn at (an IK point's or a planned state's), kept to draw it
    /// again with the links of an edit that starts no run (a refused length).
    Eigen::VectorXd shownJoints_;
    /// Draws the arm at q with the project's links (none when q is not the arm's size).
    void drawArmAt(const SerialArm& arm, const Eigen::VectorXd& q);
    /// The plan's joint samples, drawn through the project's links on every refresh (an edit of the
    /// links moves its end effector; mended back to the plan's own, the plan is drawn as planned).
    std::vector<Eigen::VectorXd> plannedJoints_;
    /// The arm the plan shown was planned with (its problem's): its end-effector path is drawn with
    /// it, not with the arm as edited since (a stale plan's trace bent with a new link length). None
    /// for a plan timed along the path (no problem of its own): the arm on screen then.
    std::optional<SerialArm> plannedArm_;
    void drawPlannedPath(const SerialArm& current);
};

}  // namespace variplan::gui
