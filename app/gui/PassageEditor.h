#pragma once
// The passage points of a planar robot's task in a table (positions and tolerances in mm, the
// stage), with Add (halfway between the last point passed and the target) and Remove (the selected
// row, else the last): the planar PKM's and the five-bar's editors share it. Every change is one
// undoable edit of the settings `settingsOf` picks from the project.

#include "ProjectDocument.h"
#include "TaskPointCanvas.h"
#include "planning/TimeEnergyProblem.h"

#include <QObject>
#include <QString>
#include <functional>

class QTableView;
class QWidget;

namespace variplan::widgets {
class PassageTableModel;
}

namespace variplan::gui {

class PassageEditor : public QObject {
    Q_OBJECT
public:
    PassageEditor(ProjectDocument& document, std::function<TimeEnergySettings&(Project&)> settingsOf, QObject* parent = nullptr);
    ~PassageEditor() override;

    /// The table and its buttons (built once; the panel that shows it owns it).
    QWidget* widget() const { return box_; }
    void show(const std::vector<PassagePoint>& passages);
    /// Marks its cells: issues keyed relative to the settings ("passages[0].tolerance").
    void showIssues(const QMap<QString, QString>& issues);

signals:
    /// A cell's text that is no number, refused (PassageTableModel::refused): for the status line.
    void refused(const QString& message);

private:
    ProjectDocument& doc_;
    std::function<TimeEnergySettings&(Project&)> settingsOf_;
    QWidget* box_ = nullptr;
    widgets::PassageTableModel* model_ = nullptr;
    QTableView* table_ = nullptr;
};

/// A start, target or passage point the user dragged on a planar robot's canvas, into its settings.
void moveTaskPoint(TimeEnergySettings& settings, widgets::TaskPointCanvas::Handle handle, int index, QPointF position);

}  // namespace variplan::gui
