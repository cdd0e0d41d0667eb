#pragma once
// The editors' building blocks: field forms built from a ProjectField table, combo boxes and check
// boxes bound to the project, each change sent to the document as one undoable edit. A kit shows
// the project in everything it built and marks the fields the core's validation names; the
// window's panels and each robot's editors build theirs with one.

#include "ProjectDocument.h"
#include "ProjectFields.h"

#include <QMap>
#include <QObject>
#include <QStringList>
#include <functional>
#include <utility>
#include <vector>

class QBoxLayout;
class QCheckBox;
class QComboBox;
class QWidget;

namespace variplan::gui {

class EditorKit : public QObject {
    Q_OBJECT
public:
    explicit EditorKit(ProjectDocument& document, QObject* parent = nullptr);
    ~EditorKit() override;

    ProjectDocument& document() { return doc_; }
    /// A form of the table's fields, named `name` (the widget's object name).
    widgets::FieldForm* makeForm(const QString& name, const std::vector<ProjectField>& fields);
    /// A labelled combo box whose index is read from and written to the project (one undo step);
    /// `edited` runs after the edit (a re-solve).
    QComboBox* addChoice(QBoxLayout* layout, const char* objectName, const QString& label, const QStringList& items,
                         std::function<int(const Project&)> get, std::function<void(Project&, int)> set,
                         std::function<void()> edited = {});
    /// A check box read from and written to the project (one undo step).
    QCheckBox* addSwitch(QBoxLayout* layout, const char* objectName, const QString& text,
                         std::function<bool(const Project&)> get, std::function<void(Project&, bool)> set);
    /// Shows the project in every form, combo and check box (the field being typed in keeps its text).
    void show(const Project& project);
    /// Marks every form field an issue names or belongs to ("weights.U" marks U11 and U22).
    void showIssues(const ValidationReport& report);
    widgets::FieldForm* form(const QString& name) const { return forms_.value(name); }
    const QMap<QString, widgets::FieldForm*>& forms() const { return forms_; }
    /// No more edits from its editors (the window is torn down: a field losing focus would send one).
    void silence();

private:
    ProjectDocument& doc_;
    QMap<QString, widgets::FieldForm*> forms_;
    QMap<QString, const std::vector<ProjectField>*> formFields_;
    std::vector<std::pair<QComboBox*, std::function<int(const Project&)>>> choices_;
    std::vector<std::pair<QCheckBox*, std::function<bool(const Project&)>>> switches_;
};

/// Greys a control out without handing its focus on: Qt moves the focus of a widget being disabled
/// to the next one, and a text field that gets it takes the window's Ctrl+Z for its own undo.
void enableControl(QWidget* control, bool on);

/// The issues whose key starts with `prefix`, keyed by the rest ("links[1].length" under
/// "serial-arm.robot."): how a table marks its cells.
QMap<QString, QString> issuesUnder(const ValidationReport& report, const std::string& prefix);

/// What a canvas says while the machine it draws is refused: the report's first message (the
/// machine's own report, keys relative to it), empty when the machine is valid.
QString refusedMachineIssue(const ValidationReport& machineReport);

/// A new widget `box` for a block of editors (no margins) and its vertical layout.
QBoxLayout* editorBox(QWidget*& box);

}  // namespace variplan::gui
