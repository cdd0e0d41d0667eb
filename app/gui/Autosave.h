#pragma once
// Crash recovery: while the window runs, a lock file says a session is alive and the project is
// written (atomically, QSaveFile) to an autosave file whenever it changed. A lock left behind at
// start-up means the last session crashed: its autosave is offered back. A clean exit removes both.

#include <QString>

namespace variplan::gui {

class Autosave {
public:
    /// Files in `directory` (created when missing).
    explicit Autosave(const QString& directory);
    /// True when a previous session left its lock and an autosave behind (a crash).
    bool hasRecovery() const;
    QString recoveryFile() const { return dataFile_; }
    QString recoveryTime() const;
    /// Takes the lock for this session.
    void begin();
    /// Writes the project text; a failed write leaves the previous autosave as it was.
    bool save(const std::string& projectJson);
    /// Clean exit: removes the lock and the autosave.
    void end();

private:
    QString lockFile_, dataFile_;
};

}  // namespace variplan::gui
