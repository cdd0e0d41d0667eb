#pragma once
// The open project: the document model every editor and the canvas change only through undoable
// commands (whole-project snapshots: a project is small, and a snapshot cannot get out of step
// with the fields). A drag sends many edits with the same drag id; they merge into one step.

#include "project/Project.h"

#include <QObject>
#include <QString>
#include <QUndoStack>
#include <functional>

namespace variplan::gui {

class ProjectDocument : public QObject {
    Q_OBJECT
public:
    explicit ProjectDocument(QObject* parent = nullptr);

    const Project& project() const { return project_; }
    QUndoStack* undoStack() { return &undo_; }
    /// Applies `change` to a copy of the project as one undo step named `text`. Edits with the same
    /// non-zero `dragId` merge into the step before them (a whole mouse drag is one step).
    void edit(const QString& text, const std::function<void(Project&)>& change, int dragId = 0);
    /// A new id for the next drag.
    int beginDrag() { return ++dragCounter_; }
    /// One move of a mouse drag (`dragging`), or its end / a click (false): the moves and the end
    /// of one drag merge into one undo step.
    void dragEdit(const QString& text, const std::function<void(Project&)>& change, bool dragging);
    /// True between a drag's first move and its end (the window autosaves when it ends).
    bool dragInProgress() const { return dragId_ != 0; }
    /// Gives the project a name without an undo step (a save names an untitled project after its
    /// file): every step of the history takes the name too, so an undo does not take it back and
    /// the steps undone before the save can still be redone (a step pushed for it dropped them).
    void nameAcrossHistory(const std::string& name);
    /// Replaces the whole project (New, Open, recovery): clears the undo history.
    void reset(const Project& project, const QString& fileName);
    QString fileName() const { return fileName_; }
    void setFileName(const QString& f) { fileName_ = f; }
    /// Unsaved work: an edit since the last save, or a result the file keeps (a plan, a study)
    /// computed since (a quit or an open would lose it without asking otherwise).
    bool isModified() const { return !undo_.isClean() || resultsUnsaved_; }
    void markSaved();
    /// A plan or a study was computed: the file on disk lacks it until the next save.
    void markResultsChanged();

signals:
    /// isModified() may have changed (an edit or its undo, a result computed, a save).
    void modifiedChanged();
    /// The project changed (an edit, undo, redo or reset).
    void changed();
    /// Another project took this one's place (New, Open, a recovery), after changed().
    void replaced();
    /// A result the file keeps was computed (every time: the autosave keeps it too).
    void resultsChanged();

private:
    friend class SnapshotCommand;
    void set(const Project& p);
    Project project_;
    QUndoStack undo_;
    QString fileName_;
    int dragCounter_ = 0;
    int dragId_ = 0;  ///< the drag going on (0: none)
    bool resultsUnsaved_ = false;
};

}  // namespace variplan::gui
