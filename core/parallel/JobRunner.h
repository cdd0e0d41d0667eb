#pragma once
// Independent jobs (parameter studies) on a QThreadPool: job i writes only result slot i, so the
// results are identical for any thread count. Jobs are taken dynamically, like trajectory chunks.

#include "common/CancelToken.h"

#include <QThreadPool>
#include <atomic>
#include <functional>
#include <vector>

namespace variplan {

class JobRunner {
public:
    /// Runs job(0) .. job(count-1) on `threads` workers (0 = one per core; the calling thread is
    /// worker 0) and returns their results in index order. Jobs not started after `cancel` is set
    /// keep a default-constructed result; a running job sees the same token (pass it to the
    /// solver it calls) and stops inside. `done(index, finished, result)` (optional) is called
    /// after each job with its result, serialised, on the worker thread that ran it.
    template <class Result>
    std::vector<Result> run(int count, const std::function<Result(int)>& job, int threads = 0,
                            const CancelToken* cancel = nullptr,
                            const std::function<void(int, int, const Result&)>& done = {})
    {
        std::vector<Result> results(static_cast<std::size_t>(std::max(0, count)));
        runIndexed(count, [&](int i) { results[static_cast<std::size_t>(i)] = job(i); }, threads, cancel,
                   [&](int i, int finished) {
                       if (done) done(i, finished, results[static_cast<std::size_t>(i)]);
                   });
        return results;
    }

private:
    void runIndexed(int count, const std::function<void(int)>& job, int threads, const CancelToken* cancel,
                    const std::function<void(int, int)>& done);
    QThreadPool pool_;
};

}  // namespace variplan
