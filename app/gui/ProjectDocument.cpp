#include "ProjectDocument.h"

#include <QUndoCommand>

namespace variplan::gui {

/// One edit as the project before and after; merges with the next edit of the same drag.
class SnapshotCommand : public QUndoCommand {
public:
    SnapshotCommand(ProjectDocument* doc, const QString& text, Project before, Project after, int dragId)
        : QUndoCommand(text), doc_(doc), before_(std::move(before)), after_(std::move(after)), dragId_(dragId)
    {
    }
    void undo() override { doc_->set(before_); }
    void redo() override { doc_->set(after_); }
    int id() const override { return dragId_ > 0 ? 1 : -1; }
    void rename(const std::string& name)
    {
        before_.name = name;
        after_.name = name;
    }
    bool mergeWith(const QUndoCommand* other) override
    {
        const auto* o = static_cast<const SnapshotCommand*>(other);
        if (o->dragId_ != dragId_) return false;
        after_ = o->after_;
        return true;
    }

private:
    ProjectDocument* doc_;
    Project before_, after_;
    int dragId_;
};

ProjectDocument::ProjectDocument(QObject* parent) : QObject(parent), project_(Project::defaults())
{
    connect(&undo_, &QUndoStack::cleanChanged, this, &ProjectDocument::modifiedChanged);
}

void ProjectDocument::markSaved()
{
    resultsUnsaved_ = false;
    undo_.setClean();
    emit modifiedChanged();
}

void ProjectDocument::markResultsChanged()
{
    const bool was = resultsUnsaved_;
    resultsUnsaved_ = true;
    if (!was) emit modifiedChanged();
    emit resultsChanged();
}

void ProjectDocument::set(const Project& p)
{
    project_ = p;
    emit changed();
}

void ProjectDocument::edit(const QString& text, const std::function<void(Project&)>& change, int dragId)
{
    Project after = project_;
    change(after);
    if (dragId == 0 && projectJsonText(after) == projectJsonText(project_)) return;  // nothing changed
    undo_.push(new SnapshotCommand(this, text, project_, std::move(after), dragId));
}

void ProjectDocument::dragEdit(const QString& text, const std::function<void(Project&)>& change, bool dragging)
{
    if (dragging && dragId_ == 0) dragId_ = beginDrag();
    const int id = dragId_;
    if (!dragging) dragId_ = 0;
    edit(text, change, id);
}

void ProjectDocument::nameAcrossHistory(const std::string& name)
{
    if (project_.name == name) return;
    // The stack owns its commands, all of them SnapshotCommands (edit() pushes nothing else).
    for (int i = 0; i < undo_.count(); ++i)
        static_cast<SnapshotCommand*>(const_cast<QUndoCommand*>(undo_.command(i)))->rename(name);
    Project named = project_;
    named.name = name;
    set(named);
}

void ProjectDocument::reset(const Project& project, const QString& fileName)
{
    undo_.clear();
    fileName_ = fileName;
    resultsUnsaved_ = false;  // the new project's results are the file's (or none)
    set(project);
    emit modifiedChanged();
    emit replaced();
}

}  // namespace variplan::gui
