#include "RunThread.h"

namespace variplan::gui {

RunThread::RunThread() : thread_([this] { loop(); }) {}

RunThread::~RunThread()
{
    {
        std::unique_lock lock(mutex_);
        changed_.wait(lock, [this] { return idle(); });
        stopping_ = true;
    }
    changed_.notify_all();
    thread_.join();
}

void RunThread::start(std::function<void()> job)
{
    {
        std::unique_lock lock(mutex_);
        changed_.wait(lock, [this] { return idle(); });
        job_ = std::move(job);
    }
    changed_.notify_all();
}

void RunThread::wait()
{
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [this] { return idle(); });
}

void RunThread::loop()
{
    std::unique_lock lock(mutex_);
    for (;;) {
        changed_.wait(lock, [this] { return job_ || stopping_; });
        if (stopping_) return;
        std::function<void()> job = std::move(job_);
        job_ = nullptr;
        running_ = true;
        lock.unlock();
        job();
        job = nullptr;  // its captures are released here, before anyone is told it ended
        lock.lock();
        running_ = false;
        changed_.notify_all();
    }
}

}  // namespace variplan::gui
