#pragma once
// Run > Replay last IK batches: the IK run's batches are recorded as they arrive (which points, in
// which order, in batches of what size) and replayed on the canvas at a chosen pace, coloured by
// worker, so the dynamic work sharing can be watched although the solve took milliseconds. A replay
// of what was recorded, not a solve.

#include "RunController.h"

#include <QObject>
#include <QTimer>
#include <memory>
#include <vector>

class QSpinBox;

namespace variplan::widgets {
class ArmCanvas;
}

namespace variplan::gui {

class BatchReplay : public QObject {
    Q_OBJECT
public:
    explicit BatchReplay(widgets::ArmCanvas* canvas, QObject* parent = nullptr);

    /// The pace control (batches per second), for the window to place.
    QSpinBox* paceBox() const { return pace_; }
    /// A new IK run starts: forget the last one's batches.
    void clear();
    /// The batches that arrived in one tick of a run, in arrival order.
    void record(const LiveIkBatch& batch);
    /// Greys every point and replays the recorded batches of `run` (the run they came from: its
    /// records say which worker solved each point). Does nothing without a recording.
    void start(std::shared_ptr<const IkRun> run);
    void stop();
    bool isPlaying() const { return timer_.isActive(); }

signals:
    /// "Replay of the recorded batches (not a solve): k of n" while it plays, "Replay done: ..." at its
    /// end, "Replay stopped at ..." when stopped: for the status bar.
    void status(const QString& text);
    /// The replay began painting (every point grey, then by worker).
    void started();
    /// It stopped painting: its last batch painted, or stop() while it played.
    void finished();

private:
    void tick();

    /// Every index in arrival order, and where each batch ends.
    struct Log {
        std::vector<int> indices;
        std::vector<std::size_t> ends;
        std::size_t batches() const { return ends.size(); }
        std::size_t begin(std::size_t b) const { return b == 0 ? 0 : ends[b - 1]; }
        void clear() { indices.clear(); ends.clear(); }
    };

    widgets::ArmCanvas* canvas_;
    QSpinBox* pace_ = nullptr;
    QTimer timer_;
    Log log_, playing_;  ///< the recording, and the copy being replayed (a new run may record meanwhile)
    std::shared_ptr<const IkRun> run_;
    double due_ = 0.0;  ///< batches owed to the replay at its pace
    std::size_t next_ = 0;
};

}  // namespace variplan::gui
