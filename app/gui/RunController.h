#pragma once
// Runs the core's blocking solves off the GUI thread, one at a time. Progress from the workers is
// buffered in a coalescing feed and drained by a ~30 ms timer into one batch per tick, so the
// window repaints at its own pace whatever the solver's rate. The first tick comes after 100 ms
// (as a progress dialog waits before it shows): a run shorter than that is drawn once, at its
// end, and its drawing takes no core from the workers while they solve (measured: a 10^5-point
// solve on two workers ran much longer when a tick fell inside it; docs/design.md "The window's live runs"). Every run has a generation id: a new
// run cancels the previous one, and anything the old one still delivers is dropped. Cancel stops
// any run within one solver iteration; its partial result is delivered, marked cancelled.
// A run's job reaches the run thread only after the window has laid out and painted what
// `started` changed (a posted event below the repaint's priority): that drawing then takes no core
// from the workers (measured: docs/design.md "The window's live runs").

#include "run/ProjectRuns.h"
#include "studies/PlanningStudies.h"
#include "studies/SpeedUpMeasurement.h"

#include "RunThread.h"

#include <QObject>
#include <QTimer>
#include <QVector>
#include <atomic>
#include <memory>
#include <mutex>
#include <vector>

namespace variplan::gui {

/// IK points finished since the last tick.
struct LiveIkBatch {
    std::vector<int> indices;
    /// The run's result being filled: the records and joint columns of `indices` are final (the
    /// workers wrote them before reporting them through the feed's lock); other slots are still
    /// being written and must not be read. The workers copy only indices into the feed: copying
    /// the records too cost them a fifth of a 10^5-point solve (docs/design.md "The window's live runs").
    const PathIkResult* result = nullptr;
    /// Sizes of the solver's own batches in this tick, in arrival order (a 1000-point solve fits
    /// in one tick; the replay shows its batches one by one).
    std::vector<int> batchSizes;
    int dof = 0;
    std::size_t solved = 0, total = 0;

    const PointRecord& record(std::size_t k) const { return result->points[static_cast<std::size_t>(indices[k])]; }
    const double* joints(std::size_t k) const { return result->joints.col(indices[k]).data(); }
};

/// One finished point of a planning study: its value's place in StudySettings::values.
struct StudySample {
    int index = 0;
    StudyPoint point;
};

class RunController : public QObject {
    Q_OBJECT
public:
    enum class Kind { None, Ik, Plan, Compare, SpeedUp, Study, Replay };
    explicit RunController(QObject* parent = nullptr);
    ~RunController() override;

    void startIk(const Project& project);
    /// warmStart: the z of the previous AL plan to start from (runPlan's warmStart), or null.
    void startPlan(const Project& project, PlannerKind solver, std::shared_ptr<const IkRun> ik,
                   std::shared_ptr<const Eigen::VectorXd> warmStart = nullptr);
    /// The AL, then Ipopt, on the same problem.
    void startCompare(const Project& project, std::shared_ptr<const IkRun> ik);
    /// The parallel variational-IK paper's Table III on the project's path: serial, then 1..maxThreads workers, `repeats` times each.
    void startSpeedUp(const Project& project, int maxThreads, int repeats);
    /// One study of the project's active robot (runProjectStudy): its points arrive through
    /// studySamples as they finish. ik: the arm's IK of this path (null: the study solves its own).
    /// parameterName: how the dialog names it ("payload mass [kg]"), for the status line.
    void startStudy(const Project& project, const StudySettings& settings, const QString& parameterName, std::shared_ptr<const IkRun> ik);
    void cancel();
    bool isRunning() const { return running_; }
    Kind kind() const { return kind_; }
    int generation() const { return generation_; }
    /// Waits for every run thread to end (tests, quitting).
    void waitForIdle();

signals:
    void started(variplan::gui::RunController::Kind kind, const QString& what);
    void ikPoints(const variplan::gui::LiveIkBatch& batch);
    void ikFinished(std::shared_ptr<const variplan::IkRun> run);
    void planProgress(const std::vector<variplan::PlanProgress>& reports);
    void planFinished(std::shared_ptr<const variplan::PlanRun> run);
    void speedUpCells(const std::vector<variplan::SpeedUpCell>& cells);
    void studySamples(const std::vector<variplan::gui::StudySample>& samples);
    /// The run ended (cancelled: stopped by the user; error: its message, empty when none).
    void finished(variplan::gui::RunController::Kind kind, bool cancelled, const QString& error);

private:
    /// Starts `body` on the run thread as generation `gen`; it posts its end through finish().
    void launch(Kind kind, const QString& what, std::function<void(int gen, const CancelToken& cancel)> body);
    void drain();
    /// Cancels the current run and waits for it to end.
    void supersede();
    /// A result buffer for the next IK run: a recycled one nobody else holds, or a new one.
    std::shared_ptr<IkRun> takeIkBuffer();
    static void clearIk(LiveIkBatch& b);
    /// Runs `f` in the GUI thread if `gen` is still the current generation. `f` travels through
    /// posted_ (a std::mutex, which ThreadSanitizer sees) and Qt's event carries no payload: a
    /// queued lambda's captures are built inside Qt's template, past any point where the hand-over
    /// could be stated to TSan, and it reported every one of them.
    void post(int gen, std::function<void()> f);
    /// The GUI thread's side of post(): runs what the run thread posted, in order.
    Q_INVOKABLE void runPosted();
    /// Delivers the deferred start (pendingJob_) once the window's posted repaint has run.
    bool event(QEvent* e) override;
    /// Hands pendingJob_ to the run thread if it is still the current generation's.
    void startPendingJob();
    /// A planning progress callback (run thread) that appends to the feed while `gen` is current.
    PlanProgressCallback planFeed(int gen);

    struct Feed {
        std::mutex mutex;
        LiveIkBatch ik;
        std::vector<PlanProgress> plan;  ///< without their iterates (valid only during the callback)
        std::vector<SpeedUpCell> cells;
        std::vector<StudySample> study;
        int generation = 0;
    };
    Feed feed_;
    struct Posted {
        int generation;
        std::function<void()> f;
    };
    std::mutex postedMutex_;
    std::vector<Posted> posted_;  ///< guarded by postedMutex_
    LiveIkBatch spareIk_;  ///< the GUI side of the IK double buffer
    std::vector<std::shared_ptr<IkRun>> ikBuffers_;  ///< IK results, recycled once nobody else holds them
    static constexpr int kTickMs = 30;        ///< the feed's pace
    static constexpr int kFirstTickMs = 100;  ///< before the first tick of a run
    QTimer drainTimer_;
    /// The IK solver's pool, kept warm between runs; used only by jobs on runThread_.
    PathIkSolver ikSolver_;
    RunThread runThread_;  ///< the destructor waits for its job before any member goes
    std::function<void()> pendingJob_;  ///< launched, waiting for the window's repaint (GUI thread only)
    int pendingGeneration_ = 0;
    std::shared_ptr<CancelToken> cancel_;
    std::atomic<int> generationCounter_{0};
    int generation_ = 0;
    bool running_ = false;
    Kind kind_ = Kind::None;
};

}  // namespace variplan::gui
