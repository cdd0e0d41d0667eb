#pragma once
// The editor panels of the window: project (the robot chooser, then the active robot's own), robot,
// IK and trajectory, planning and weights (each filled by the robots' workbenches, only the active
// robot's shown), and the planner's solver options. They show the document, send every change to
// it as an undoable edit, and mark the fields the core's validation names.

#include "EditorKit.h"
#include "robots/RobotWorkbench.h"

#include <QObject>
#include <QString>
#include <memory>
#include <vector>

class QComboBox;
class QLabel;
class QWidget;

namespace variplan::gui {

class ProjectEditors : public QObject {
    Q_OBJECT
public:
    /// `robots`: every robot's workbench, in the registry's order (their editors go into the panels).
    ProjectEditors(ProjectDocument& document, const std::vector<std::unique_ptr<RobotWorkbench>>& robots, QObject* parent = nullptr);
    ~ProjectEditors() override;

    /// The panels, titled, in the order they are docked (left side first).
    struct Panel {
        QString title;
        QWidget* widget;
        bool left;
    };
    const std::vector<Panel>& panels() const { return panels_; }
    /// True when the panel shows something for the robot of that kind (its dock is hidden otherwise).
    bool panelApplies(const QString& title, const std::string& kind) const;
    /// Shows the project in the planner's editors and the active robot's.
    void show(const Project& project, RobotWorkbench& active);
    void showIssues(const ValidationReport& report, RobotWorkbench& active);

private:
    QWidget* buildSolverPanel();

    ProjectDocument& doc_;
    EditorKit kit_;  ///< the robot chooser's panel and the solver options
    std::vector<Panel> panels_;
    QComboBox* robotCombo_ = nullptr;
    QComboBox* preconditionerCombo_ = nullptr;  ///< greyed out unless the inner loop is L-BFGS
    /// Under the planner's choice: what F6 runs for the active robot where that is not the choice
    /// (along the arm's path, the barrier method; the choice said "interior point").
    QLabel* plannerNote_ = nullptr;
    /// Each robot's editors: the panel they are in, their widget, the robot's kind.
    struct Section {
        QString panel;
        QWidget* widget;
        std::string kind;
    };
    std::vector<Section> sections_;
};

}  // namespace variplan::gui
