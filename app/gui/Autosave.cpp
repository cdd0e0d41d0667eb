#include "Autosave.h"

#include "io/FileIo.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>

namespace variplan::gui {

namespace {
QString lockFileOf(const QDir& dir, const QString& session) { return dir.filePath("session-" + session + ".lock"); }
QString autosaveFileOf(const QDir& dir, const QString& session) { return dir.filePath("autosave-" + session + ".variplan.json"); }

/// Whether the session that wrote `session`'s autosave is still running: its lock is held by a
/// live process (QLockFile's stale test: the process named in the file is gone).
bool sessionAlive(const QDir& dir, const QString& session)
{
    const QString path = lockFileOf(dir, session);
    if (!QFile::exists(path)) return false;
    QLockFile probe(path);
    probe.setStaleLockTime(0);  // stale by its process alone (by default also by age: 30 s, a window open longer)
    if (!probe.tryLock(0)) return probe.error() == QLockFile::LockFailedError;
    probe.unlock();  // it was stale: taken over and let go (removed)
    return false;
}
}  // namespace

Autosave::Autosave(const QString& directory) : directory_(directory)
{
    QDir().mkpath(directory);
    // One session per window: the process and a count (the tests open several windows in one process).
    static int sessions = 0;
    session_ = QString("%1-%2").arg(QCoreApplication::applicationPid()).arg(++sessions);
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
Autosave::~Autosave() = default;

QString Autosave::recoveryTime() const
{
    return QFileInfo(recoveryFile_).lastModified().toString("yyyy-MM-dd hh:mm:ss");
}

void Autosave::begin()
{
    if (!recoveryFile_.isEmpty()) {
        // Offered once, recovered or declined; its stale lock went with the probe.
        QFile::remove(recoveryFile_);
        recoveryFile_.clear();
    }
    lock_ = std::make_unique<QLockFile>(lockFileOf(QDir(directory_), session_));
    lock_->setStaleLockTime(0);
    lock_->tryLock(0);
}

bool Autosave::save(const std::string& projectJson)
{
    try {
        writeFileAtomically(dataFile_.toStdString(), projectJson);
        return true;
    } catch (const std::exception&) {
        return false;
    }
}

void Autosave::end()
{
    QFile::remove(dataFile_);
    if (lock_) lock_->unlock();
    lock_.reset();
}

}  // namespace variplan::gui
