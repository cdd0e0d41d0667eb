#pragma once
// The editor panels of the window: project (robot kind, path, canvas tool, colouring), robot (link
// table and fields), IK and trajectory, planning and weights, solver options. They show the
// document, send every change to it as an undoable edit, and mark the fields the core's
// validation names. The window docks the panels and listens for what needs a re-solve.

#include "ArmCanvas.h"
#include "ProjectDocument.h"
#include "ProjectFields.h"

#include <QMap>
#include <QObject>
#include <QString>
#include <functional>
#include <utility>
#include <vector>

class QBoxLayout;
class QCheckBox;
class QComboBox;
class QTableView;
class QWidget;

namespace variplan::widgets {
class FieldForm;
class LinkTableModel;
class PassageTableModel;
class PoseTableModel;
}

namespace variplan::gui {

class ProjectEditors : public QObject {
    Q_OBJECT
public:
    enum class ColourBy { Worker, Error, Status };
    explicit ProjectEditors(ProjectDocument& document, QObject* parent = nullptr);
    ~ProjectEditors() override;

    /// The panels, titled, in the order they are docked (left side first).
    struct Panel {
        QString title;
        QWidget* widget;
        bool left;
    };
    const std::vector<Panel>& panels() const { return panels_; }
    /// Shows the project in every editor (the field being typed in keeps its text).
    void show(const Project& project);
    /// Marks every field an issue names, or belongs to ("weights.U" marks U11 and U22).
    void showIssues(const ValidationReport& report);

    widgets::FieldForm* form(const QString& name) const { return forms_.value(name); }
    QTableView* linkTable() const { return linkTable_; }
    QTableView* passageTable() const { return passageTable_; }
    /// The hexapod's start, target and passage poses.
    QTableView* poseTable() const { return poseTable_; }
    QComboBox* pathChooser() const { return pathCombo_; }
    ColourBy colourBy() const;

signals:
    /// An edit that changes the IK path (path, links): the window re-solves.
    void pathChanged();
    void toolChosen(variplan::widgets::ArmCanvas::Tool tool);
    void colouringChanged();

private:
    QWidget* buildProjectPanel();
    QWidget* buildRobotPanel();
    QWidget* buildIkPanel();
    QWidget* buildPlanningPanel();
    widgets::FieldForm* makeForm(const QString& name, const std::vector<ProjectField>& fields);
    /// A labelled combo box whose index is read from and written to the project (one undo step).
    QComboBox* addChoice(QBoxLayout* layout, const char* objectName, const QString& label, const QStringList& items,
                         std::function<int(const Project&)> get, std::function<void(Project&, int)> set,
                         bool changesPath = false);
    /// A check box read from and written to the project (one undo step).
    QCheckBox* addSwitch(QBoxLayout* layout, const char* objectName, const QString& text,
                         std::function<bool(const Project&)> get, std::function<void(Project&, bool)> set);
    QWidget* buildPassageEditor();
    QWidget* buildPoseEditor();
    /// A block of editors that applies to one robot kind, shown only while that robot is active.
    QBoxLayout* robotSection(QBoxLayout* parent, const std::string& kind);
    QWidget* buildSolverPanel();

    ProjectDocument& doc_;
    std::vector<Panel> panels_;
    QMap<QString, widgets::FieldForm*> forms_;
    QMap<QString, const std::vector<ProjectField>*> formFields_;
    widgets::LinkTableModel* linkModel_ = nullptr;
    QTableView* linkTable_ = nullptr;
    QComboBox* robotCombo_ = nullptr;
    QComboBox* preconditionerCombo_ = nullptr;  ///< greyed out unless the inner loop is L-BFGS
    QComboBox* pathObjectiveCombo_ = nullptr;    ///< greyed out unless the arm is planned along its path
    QCheckBox* reachabilityBox_ = nullptr;       ///< greyed out unless along the path and time-optimal
    QComboBox* pathCombo_ = nullptr;
    QComboBox* colourCombo_ = nullptr;
    widgets::PassageTableModel* passageModel_ = nullptr;
    QTableView* passageTable_ = nullptr;
    widgets::PoseTableModel* poseModel_ = nullptr;
    QTableView* poseTable_ = nullptr;
    /// Combo boxes and check boxes with how to show the project in them.
    std::vector<std::pair<QComboBox*, std::function<int(const Project&)>>> choices_;
    std::vector<std::pair<QCheckBox*, std::function<bool(const Project&)>>> switches_;
    std::vector<std::pair<QWidget*, std::string>> sections_;  ///< each robot's editors, by kind
};

}  // namespace variplan::gui
