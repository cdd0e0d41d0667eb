#pragma once
// The window's run thread: one long-lived thread that runs one job at a time. The core's solves
// block their caller, so the window hands them to this thread; it stays alive between runs
// because a fresh thread per run was measured starting on the GUI thread's core and sharing it
// with the first pool worker for ~10 ms of a 20 ms solve (docs/design.md "The window's live runs"). Plain
// std:: synchronisation, so ThreadSanitizer sees every hand-over.

#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>

namespace variplan::gui {

class RunThread {
public:
    RunThread();
    /// Waits for the running job (the caller cancels it first), then stops the thread.
    ~RunThread();
    RunThread(const RunThread&) = delete;
    RunThread& operator=(const RunThread&) = delete;

    /// Runs `job` on the thread; waits first for a job still running.
    void start(std::function<void()> job);
    /// Blocks until no job runs.
    void wait();

private:
    void loop();
    bool idle() const { return !job_ && !running_; }  ///< with mutex_ held

    std::mutex mutex_;
    std::condition_variable changed_;
    std::function<void()> job_;  ///< the job waiting to run (guarded by mutex_)
    bool running_ = false;       ///< a job runs now (guarded by mutex_)
    bool stopping_ = false;      ///< guarded by mutex_
    std::thread thread_;         ///< last: it starts once the fields above exist
};

}  // namespace variplan::gui
