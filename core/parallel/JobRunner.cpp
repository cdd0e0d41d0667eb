#include "parallel/JobRunner.h"

#include "parallel/ThreadSanitizer.h"

#include <QThread>
#include <mutex>

namespace variplan {

void JobRunner::runIndexed(int count, const std::function<void(int)>& job, int threads, const CancelToken* cancel,
                           const std::function<void(int, int)>& done)
{
    const int workers = std::max(1, std::min(count, threads > 0 ? threads : QThread::idealThreadCount()));
    std::atomic<int> next{0};
    std::mutex doneMutex;
    int finished = 0;  // guarded by doneMutex: counted under the lock the report holds, so the
                       // reports arrive with finished = 1, 2, ... in order (a count taken before
                       // the lock let two workers report 50 then 49)
    auto body = [&] {
        for (int i; !(cancel && cancel->isCancelled()) && (i = next.fetch_add(1)) < count;) {
            job(i);
            std::lock_guard lock(doneMutex);
            ++finished;
            if (done) done(i, finished);
        }
    };
    pool_.setMaxThreadCount(workers);
        for (int w = 1; w < workers; ++w) {
        std::function<void()> task = [&] {
            tsan::acquire(&tsan::poolHandOver);
            body();
            tsan::release(&tsan::poolHandOver);
        };
        tsan::release(&tsan::poolHandOver);  // the task as built is what the pool thread runs
        pool_.start(std::move(task));
    }
    body();
    pool_.waitForDone();
    tsan::acquire(&tsan::poolHandOver);
}

}  // namespace variplan
