#include "ProjectFiles.h"

#include "io/FileIo.h"

#include <QDir>
#include <QFileInfo>
#include <QRegularExpression>
#include <QMenu>
#include <QSettings>

namespace variplan::gui {

namespace {
const char* kProjectFilter = "VariPlan projects (*.json);;All files (*)";
constexpr int kRecentFiles = 8;
}  // namespace

ProjectFiles::ProjectFiles(ProjectDocument& document, Dialogs& dialogs, QWidget* window)
    : QObject(window), doc_(document), dialogs_(dialogs), window_(window)
{
}

QString ProjectFiles::lastDirectory() const { return QSettings().value("lastDir").toString(); }

bool ProjectFiles::attempt(const QString& title, const std::function<void()>& work)
{
    try {
        work();
        return true;
    } catch (const std::exception& e) {
        dialogs_.showError(window_, title, QString::fromUtf8(e.what()));
        return false;
    }
}

QString ProjectFiles::openedLine(const QString& what, const Project& p)
{
    const ValidationReport r = validateProject(p);
    if (r.ok()) return what + otherRobotsNote(p);
    const auto count = static_cast<int>(r.issues().size());
    return tr("%1; %2 value%3 to mend before it can run, the first: %4")
               .arg(what)
               .arg(count)
               .arg(count == 1 ? QString() : tr("s"))
               .arg(QString::fromStdString(r.issues().front().message)) +
           otherRobotsNote(p);
}

QString ProjectFiles::otherRobotsNote(const Project& p)
{
    const std::string problems = otherRobotsProblems(p);
    return problems.empty() ? QString() : tr("; not checked until it is chosen: %1").arg(QString::fromStdString(problems));
}

bool ProjectFiles::open(const QString& file)
{
    return attempt(tr("Open project"), [&] {
        // Read as saved: a value out of range (saved while its field was marked) opens marked, to be
        // mended (it refused to open at all, and every plan and study in the file was lost with it).
        Project p = readProject(file.toStdString());
        // By its absolute name: the autosave records it, and a session recovered from another folder
        // found a relative one nowhere (or another file of that name).
        doc_.reset(p, isProjectFile(file.toStdString()) ? QFileInfo(file).absoluteFilePath() : QString());
        remember(file);
        emit status(openedLine(tr("Opened %1").arg(file), p));
        emit opened();
    });
}

void ProjectFiles::askAndOpen()
{
    if (!maybeSave()) return;
    const QString f = askOpenFile(tr("Open project"), kProjectFilter);
    if (!f.isEmpty()) open(f);
}

bool ProjectFiles::saveAs(const QString& file)
{
    // A project still named as it started (untitled, or the built-in it came from) takes the file's
    // name, and so does one named after the file it was saved as (Save As proj2.json kept "proj1",
    // the name the first save gave it, which the CLI then printed as the project of proj2.json).
    const Project& p = doc_.project();
    const QString base = QFileInfo(file).completeBaseName();
    const bool namedAfterItsFile = !doc_.fileName().isEmpty() && QFileInfo(doc_.fileName()).completeBaseName().toStdString() == p.name;
    if ((!namesItself(p) || namedAfterItsFile) && !base.isEmpty() && base.toStdString() != p.name)
        doc_.nameAcrossHistory(base.toStdString());
    return attempt(tr("Save project"), [&] {
        Project withResults = doc_.project();
        if (resultsWriter_) resultsWriter_(withResults);
        saveProjectFile(withResults, file.toStdString());
        doc_.setFileName(QFileInfo(file).absoluteFilePath());
        doc_.markSaved();
        remember(file);
        emit status(tr("Saved %1").arg(file));
        emit saved();
    });
}

bool ProjectFiles::save() { return doc_.fileName().isEmpty() ? askAndSaveAs() : saveAs(doc_.fileName()); }

QString ProjectFiles::fileStem(const QString& name)
{
    QString stem = name;
    stem.replace(QRegularExpression(R"([^\w.-]+)"), "-");
    return stem.isEmpty() ? QStringLiteral("untitled") : stem;
}

bool ProjectFiles::askAndSaveAs()
{
    // Proposed: the file it has, else the project's name in the last folder; a name typed without
    // an extension gets .json (the filter shows only those).
    QString proposal = doc_.fileName();
    if (proposal.isEmpty()) {
        proposal = QDir(lastDirectory()).filePath(fileStem(QString::fromStdString(doc_.project().name).trimmed()) + ".json");
    }
    QString f = dialogs_.saveFile(window_, tr("Save project"), proposal, kProjectFilter);
    if (f.isEmpty()) return false;
    if (QFileInfo(f).suffix().isEmpty()) f += ".json";
    return saveAs(f);
}

bool ProjectFiles::maybeSave()
{
    if (!doc_.isModified()) return true;
    switch (dialogs_.askUnsaved(window_, doc_.fileName().isEmpty() ? tr("The project") : QFileInfo(doc_.fileName()).fileName())) {
    case Dialogs::Unsaved::Save: return save();
    case Dialogs::Unsaved::Discard: return true;
    case Dialogs::Unsaved::Cancel: return false;
    }
    return false;
}

bool ProjectFiles::writeExport(const QString& file, const QString& what, const std::function<std::string()>& text)
{
    return attempt(tr("Export %1").arg(what), [&] {
        writeFileAtomically(file.toStdString(), text());
        emit status(tr("%1 written: %2").arg(what, file));
    });
}

QString ProjectFiles::askSaveFile(const QString& title, const QString& filter, const QString& proposedName)
{
    QString f = dialogs_.saveFile(window_, title, proposedName.isEmpty() ? lastDirectory() : QDir(lastDirectory()).filePath(proposedName), filter);
    const QString extension = QFileInfo(proposedName).suffix();
    if (!f.isEmpty() && !extension.isEmpty() && QFileInfo(f).suffix().isEmpty()) f += "." + extension;
    return f;
}

QString ProjectFiles::askDirectory(const QString& title) { return dialogs_.chooseDirectory(window_, title, lastDirectory()); }

QString ProjectFiles::askOpenFile(const QString& title, const QString& filter)
{
    return dialogs_.openFile(window_, title, lastDirectory(), filter);
}

void ProjectFiles::offerRecovery(Autosave& autosave)
{
    // Recovered before, and that session closed without a clean exit before any edit: the recovery may
    // be what closes VariPlan (an imported path that crashed it, offered and crashing at every start).
    // Kept, not offered; File > Open reads it.
    if (autosave.recoveryFailedBefore()) {
        if (const QString kept = autosave.setAsideRecovery(); !kept.isEmpty())
            emit status(tr("The autosave recovered last time may have closed VariPlan (it ended before any edit): it is kept as %1, "
                           "not recovered again (File > Open reads it)").arg(QDir::toNativeSeparators(kept)));
        autosave.begin(false);
        return;
    }
    bool recovered = false;
    const bool asked = autosave.hasRecovery() && dialogs_.askRecover(window_, autosave.recoveryTime());
    if (asked)
        recovered = attempt(tr("Recover"), [&] {
            Project p = readProject(autosave.recoveryFile().toStdString());
            // The work on a file goes on under its name, its relative paths (a path CSV) read from the
            // file's folder as its saved plans are, not from the autosave's.
            const QString source = autosave.recoverySource();
            if (!source.isEmpty())
                for (auto& c : p.cases()) c->setBaseDirectory(QFileInfo(source).absolutePath().toStdString());
            doc_.reset(p, source);
            doc_.undoStack()->resetClean();  // recovered work is unsaved work until saved
            emit status(openedLine(tr("Recovered the autosaved project"), p));
            emit opened();
        });
    // What could not be read back is kept, and said where (it was removed with the work in it).
    if (asked && !recovered)
        if (const QString kept = autosave.setAsideRecovery(); !kept.isEmpty())
            emit status(tr("The autosave that could not be recovered is kept as %1").arg(QDir::toNativeSeparators(kept)));
    autosave.begin(recovered);
}

void ProjectFiles::attachRecentMenu(QMenu* menu)
{
    recentMenu_ = menu;
    rebuildRecentMenu();
}

void ProjectFiles::remember(const QString& given)
{
    // A file by its canonical name: `variplan proj.json` and the same file opened from the menu were
    // two entries, the relative one wrong once started from another folder. A built-in's name as it is.
    const QFileInfo info(given);
    const QString file = info.isFile() ? info.canonicalFilePath() : given;
    QSettings s;
    QStringList recent = s.value("recentFiles").toStringList();
    recent.removeAll(file);
    recent.prepend(file);
    while (recent.size() > kRecentFiles) recent.removeLast();
    s.setValue("recentFiles", recent);
    s.setValue("lastDir", QFileInfo(file).absolutePath());
    rebuildRecentMenu();
}

void ProjectFiles::rebuildRecentMenu()
{
    if (!recentMenu_) return;
    recentMenu_->clear();
    for (const QString& f : QSettings().value("recentFiles").toStringList())
        recentMenu_->addAction(f, this, [this, f] { if (maybeSave()) open(f); });
    recentMenu_->setEnabled(!recentMenu_->isEmpty());
}

}  // namespace variplan::gui
