#include "parallel/JobRunner.h"

#include <QThread>
#include <mutex>

namespace variplan {

void JobRunner::runIndexed(int count, const std::function<void(int)>& job, int threads, const CancelToken* cancel,
                           const std::function<void(int, int)>& done)
{
    const int workers = std::max(1, std::min(count, threads > 0 ? threads : QThread::idealThreadCount()));
    std::atomic<int> next{0}, finished{0};
    std::mutex doneMutex;
    auto body = [&] {
        for (int i; !(cancel && cancel->isCancelled()) && (i = next.fetch_add(1)) < count;) {
            job(i);
            const int n = finished.fetch_add(1) + 1;
            if (done) {
                std::lock_guard lock(doneMutex);
                done(i, n);
            }
        }
    };
    pool_.setMaxThreadCount(workers);
    for (int w = 1; w < workers; ++w) pool_.start(body);
    body();
    pool_.waitForDone();
}

}  // namespace variplan
