#pragma once
// The window's file handling, apart from its runs and drawing: open, save, save as, the
// unsaved-changes question, the recent-files menu and the last directory (QSettings), the offer of
// an autosave after a crash, and atomic exports. Questions and errors go through the Dialogs seam
// (no test blocks on a modal); what succeeded is reported through `status`.

#include "Autosave.h"
#include "Dialogs.h"
#include "ProjectDocument.h"

#include <QObject>
#include <functional>
#include <string>

class QMenu;
class QWidget;

namespace variplan::gui {

class ProjectFiles : public QObject {
    Q_OBJECT
public:
    ProjectFiles(ProjectDocument& document, Dialogs& dialogs, QWidget* window);

    /// Loads a project or scenario file into the document (a scenario gets no file name: saving
    /// asks for one); errors in a dialog, the document untouched.
    bool open(const QString& file);
    /// Asks whether to save unsaved changes, then for a file, and opens it.
    void askAndOpen();
    bool saveAs(const QString& file);
    /// Saves to the document's file, asking for a name when it has none.
    bool save();
    /// Asks for a file and saves to it (false when cancelled or failed).
    bool askAndSaveAs();
    /// True when the document may be replaced: nothing unsaved, or saved / discarded on request.
    bool maybeSave();
    /// Writes `text()` to `file` atomically (QSaveFile: a failure keeps the previous file).
    bool writeExport(const QString& file, const QString& what, const std::function<std::string()>& text);
    /// `name` as a file name's stem: runs of characters other than letters, digits, '.', '-' and
    /// '_' become '-'; "untitled" when nothing is left (Save As, the exports' proposals).
    static QString fileStem(const QString& name);
    /// Asks for a file to save to (empty when cancelled); `proposedName` ("p1-planar-pkm-plan.csv") is
    /// offered in the last folder, and a name typed without an extension gets the proposal's.
    QString askSaveFile(const QString& title, const QString& filter, const QString& proposedName = {});
    QString askDirectory(const QString& title);
    QString askOpenFile(const QString& title, const QString& filter);
    /// What the window adds to the file it saves besides the document (its plans, in the project's
    /// "results"); the document itself stays as edited.
    void setResultsWriter(std::function<void(Project&)> writer) { resultsWriter_ = std::move(writer); }
    /// Offers the autosave of a crashed session back, then starts autosaving.
    void offerRecovery(Autosave& autosave);
    /// Fills `menu` with the recent files now and after every open and save.
    void attachRecentMenu(QMenu* menu);
    QString lastDirectory() const;
    /// "; not checked until it is chosen: the serial arm: ... must be > 0 m": the other robots'
    /// problems (validateOtherRobots), or empty. They opened unsaid until the robot was chosen.
    static QString otherRobotsNote(const Project& p);

signals:
    /// The document holds a project from a file (or a recovered autosave).
    void opened();
    void saved();
    void status(const QString& message);

private:
    /// Runs `work`; an exception it throws is shown in an error dialog titled `title` (false).
    bool attempt(const QString& title, const std::function<void()>& work);
    void remember(const QString& file);  ///< recent list and last directory
    /// "Opened F", and where a value of the project is out of range how many and the first.
    static QString openedLine(const QString& what, const Project& p);
    void rebuildRecentMenu();

    ProjectDocument& doc_;
    Dialogs& dialogs_;
    QWidget* window_;
    QMenu* recentMenu_ = nullptr;
    std::function<void(Project&)> resultsWriter_;
};

}  // namespace variplan::gui
