#include "Autosave.h"

#include "io/FileIo.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QUuid>
#include <set>

namespace variplan::gui {

namespace {
QString lockFileOf(const QDir& dir, const QString& session) { return dir.filePath("session-" + session + ".lock"); }
QString autosaveFileOf(const QDir& dir, const QString& session) { return dir.filePath("autosave-" + session + ".variplan.json"); }

/// The sessions of this process's windows that are open: a lock naming this process's id and none of
/// them is a previous process's with the same id (a container's relaunch gets the same one).
std::set<QString>& liveSessions()
{
    static std::set<QString> sessions;
    return sessions;
}

/// Whether the session that wrote `session`'s autosave is still running: its lock is held by a
/// live process (QLockFile's stale test: the process named in the file is gone).
bool sessionAlive(const QDir& dir, const QString& session)
{
    const QString path = lockFileOf(dir, session);
    if (!QFile::exists(path)) return false;
    QLockFile probe(path);
    probe.setStaleLockTime(0);  // stale by its process alone (by default also by age: 30 s, a window open longer)
    if (probe.tryLock(0)) {
        probe.unlock();  // it was stale: taken over and let go (removed)
        return false;
    }
    if (probe.error() != QLockFile::LockFailedError) return false;
    qint64 pid = 0;
    QString host, app;
    if (probe.getLockInfo(&pid, &host, &app) && pid == QCoreApplication::applicationPid() && !liveSessions().count(session)) {
        probe.removeStaleLockFile();
        return false;
    }
    return true;
}
}  // namespace

Autosave::Autosave(const QString& directory) : directory_(directory)
{
    QDir().mkpath(directory);
    // One session per window: the process, a count (the tests open several windows in one process)
    // and a random part (a relaunch in a container may get a crashed process's id).
    static int sessions = 0;
    session_ = QString("%1-%2-%3").arg(QCoreApplication::applicationPid()).arg(++sessions).arg(QUuid::createUuid().toString(QUuid::Id128).left(8));
    const QDir dir(directory_);
    dataFile_ = autosaveFileOf(dir, session_);
    QDateTime newest;
    for (const QFileInfo& f : dir.entryInfoList({"autosave-*.variplan.json"}, QDir::Files)) {
        const QString name = f.fileName(), prefix = "autosave-", suffix = ".variplan.json";
        const QString session = name.mid(prefix.size(), name.size() - prefix.size() - suffix.size());
        if (session == session_ || sessionAlive(dir, session)) continue;
        if (recoveryFile_.isEmpty() || f.lastModified() > newest) {
            recoveryFile_ = f.filePath();
            newest = f.lastModified();
        }
    }
}

// QLockFile's destructor removes the lock: a window destroyed without a clean exit leaves its
// autosave without a lock, offered as a crash's (a real crash leaves the lock, stale).
Autosave::~Autosave() { liveSessions().erase(session_); }

QString Autosave::recoveryTime() const
{
    return QFileInfo(recoveryFile_).lastModified().toString("yyyy-MM-dd hh:mm:ss");
}

namespace {
/// The file naming the project file an autosave is the work on, beside it.
QString sourceFileOf(const QString& autosave) { return autosave + ".source"; }
/// Beside an autosave that was recovered and not edited since.
QString recoveredMarkOf(const QString& autosave) { return autosave + ".recovered"; }
}  // namespace

bool Autosave::recoveryFailedBefore() const { return !recoveryFile_.isEmpty() && QFile::exists(recoveredMarkOf(recoveryFile_)); }

QString Autosave::recoverySource() const
{
    if (recoveryFile_.isEmpty()) return {};
    try {
        const QString source = QString::fromStdString(readFileText(sourceFileOf(recoveryFile_).toStdString())).trimmed();
        return QFileInfo(source).isFile() ? source : QString();
    } catch (const std::exception&) {
        return {};  // none written (untitled), or unreadable: recovered as untitled
    }
}

void Autosave::lockSession()
{
    if (lock_) return;
    liveSessions().insert(session_);
    lock_ = std::make_unique<QLockFile>(lockFileOf(QDir(directory_), session_));
    lock_->setStaleLockTime(0);
    lock_->tryLock(0);
}

void Autosave::begin(bool recovered)
{
    if (!recoveryFile_.isEmpty()) {
        // Offered once. Recovered, it becomes this session's autosave (a second crash before the
        // next edit would lose it otherwise); declined, it goes.
        QFile::remove(sourceFileOf(dataFile_));
        if (recovered) {
            QFile::remove(dataFile_);
            const bool moved = QFile::rename(recoveryFile_, dataFile_);
            QFile::rename(sourceFileOf(recoveryFile_), sourceFileOf(dataFile_));
            // Until the next edit is saved: a crash before it is not offered back as it was.
            QFile mark(recoveredMarkOf(dataFile_));
            recoveredUnedited_ = moved && mark.open(QIODevice::WriteOnly);
        } else {
            QFile::remove(recoveryFile_);
        }
        QFile::remove(sourceFileOf(recoveryFile_));
        QFile::remove(recoveredMarkOf(recoveryFile_));
        recoveryFile_.clear();
    }
    lockSession();
}

QString Autosave::setAsideRecovery()
{
    if (recoveryFile_.isEmpty()) return {};
    // Not matching autosave-*.variplan.json: never offered again, never removed by a later session;
    // the name of the file it was the work on beside it. Where the rename fails it stays as it is
    // (offered again next time), never removed by begin().
    const QFileInfo info(recoveryFile_);
    QString name = info.fileName();
    name.replace(".variplan.json", ".not-recovered.json");
    const QString kept = info.dir().filePath(name), offered = recoveryFile_;
    recoveryFile_.clear();
    if (!QFile::rename(offered, kept)) return offered;  // (its mark kept: not offered next time either)
    QFile::remove(recoveredMarkOf(offered));
    QFile::rename(sourceFileOf(offered), sourceFileOf(kept));
    return kept;
}

bool Autosave::save(const std::string& projectJson, const QString& sourceFile)
{
    lockSession();  // never an autosave without its session's lock: another window would offer it
    try {
        writeFileAtomically(dataFile_.toStdString(), projectJson);
        if (sourceFile.isEmpty()) QFile::remove(sourceFileOf(dataFile_));
        else writeFileAtomically(sourceFileOf(dataFile_).toStdString(), sourceFile.toStdString() + "\n");
        if (recoveredUnedited_) recoveredUnedited_ = !QFile::remove(recoveredMarkOf(dataFile_));
        return true;
    } catch (const std::exception&) {
        return false;
    }
}

void Autosave::discard()
{
    QFile::remove(dataFile_);
    QFile::remove(sourceFileOf(dataFile_));
    QFile::remove(recoveredMarkOf(dataFile_));
    recoveredUnedited_ = false;
}

void Autosave::end()
{
    QFile::remove(dataFile_);
    QFile::remove(sourceFileOf(dataFile_));
    QFile::remove(recoveredMarkOf(dataFile_));
    if (lock_) lock_->unlock();
    lock_.reset();
    liveSessions().erase(session_);
}

}  // namespace variplan::gui
