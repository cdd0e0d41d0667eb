#pragma once
// Crash recovery: each window's session holds a lock file of its own (QLockFile: it names the
// process holding it, so a lock whose process is gone is told from a live one) and writes the
// project (atomically, QSaveFile) to an autosave file of its own whenever it changed. A clean exit
// removes both. At start-up an autosave whose session is not alive -- its lock stale or gone --
// is a crash's: it is offered back. Another window open at the same time holds its lock: its
// autosave is not offered (one lock and one autosave shared by every window offered a running
// window's work as a crash's, and the second window overwrote the first one's autosave).

#include <QLockFile>
#include <QString>
#include <memory>

namespace variplan::gui {

class Autosave {
public:
    /// Files in `directory` (created when missing).
    explicit Autosave(const QString& directory);
    ~Autosave();
    /// True when a session that is not alive left an autosave behind (a crash).
    bool hasRecovery() const { return !recoveryFile_.isEmpty(); }
    /// The newest such autosave, and when it was written.
    QString recoveryFile() const { return recoveryFile_; }
    QString recoveryTime() const;
    /// The autosave offered was recovered before and that session ended without a clean exit and
    /// without an edit saved since: its recovery may be what closed VariPlan (a path that crashed it
    /// was offered back, and crashed it, at every start). It is set aside then, not offered (a power
    /// cut in such a session sets it aside too: kept, never deleted).
    bool recoveryFailedBefore() const;
    /// The project file the crashed session had open (empty: untitled, or it is gone): recovered,
    /// the work goes on under its name (it came back "untitled", its file forgotten).
    QString recoverySource() const;
    /// Takes this session's lock; the autosave offered becomes this session's when it was recovered,
    /// else it goes.
    void begin(bool recovered);
    /// The autosave offered could not be read back: renamed beside it so that it is neither offered
    /// again nor removed by begin() (a failed recovery deleted the unsaved work). Returns where it
    /// is kept (its old name when the rename failed; empty when none was offered).
    QString setAsideRecovery();
    /// Writes the project text, and beside it the name of the file it is the work on (empty:
    /// untitled); a failed write leaves the previous autosave as it was.
    bool save(const std::string& projectJson, const QString& sourceFile = {});
    /// Removes this session's autosave, keeping its lock: the work is saved (nothing to recover), or
    /// another project took its place (a crash then must not bring back the one left, under its name).
    void discard();
    /// Clean exit: removes this session's lock and autosave.
    void end();

private:
    void lockSession();
    QString directory_, session_, dataFile_, recoveryFile_;
    bool recoveredUnedited_ = false;  ///< this session's autosave is a recovered one, no edit saved since
    std::unique_ptr<QLockFile> lock_;
};

}  // namespace variplan::gui
