#pragma once
// One solve called from Python: the work runs on a thread of its own without the GIL, while the
// calling thread waits, hands the work's progress events to the user's Python callback and checks
// for signals. Ctrl+C (KeyboardInterrupt), an exception in the callback or the user's CancelToken
// cancel the work through its token; the call returns once the work has stopped, then raises what
// stopped it. The work's own exceptions are rethrown on the calling thread, so pybind11 translates
// them there (variplan.Error for bad input).

#include "common/CancelToken.h"

#include <pybind11/pybind11.h>

#include <condition_variable>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>

namespace variplan::python {

class BlockingCall {
public:
    /// `progress`: a Python callable taking one event (a dict), or None. `userCancel`: the caller's
    /// token (variplan.CancelToken, cancelled from any Python thread), or null.
    BlockingCall(pybind11::object progress, const CancelToken* userCancel);

    /// The token the work must watch: cancelled with the user's, on Ctrl+C and on a callback's error.
    const CancelToken& token() const { return token_; }
    /// True when there is a callback to post events to (the work may skip building them otherwise).
    bool reportsProgress() const { return !progress_.is_none(); }
    /// From any thread of the work: queues an event, built into a Python object on the calling
    /// thread (with the GIL) by `make` and passed to the callback. Never blocks on Python.
    void post(std::function<pybind11::object()> make);

    /// Runs `work` (which must not touch Python) to its end and returns its result, or raises.
    template <class Result>
    Result run(const std::function<Result()>& work)
    {
        std::optional<Result> result;
        std::exception_ptr failure;
        runOnWorker([&] {
            try {
                result.emplace(work());
            } catch (...) {
                failure = std::current_exception();
            }
        });
        raiseIfInterrupted();
        if (failure) std::rethrow_exception(failure);
        return std::move(*result);
    }

private:
    void runOnWorker(const std::function<void()>& body);
    void deliver(std::deque<std::function<pybind11::object()>>& events);
    void raiseIfInterrupted();

    pybind11::object progress_;
    CancelToken token_;
    std::mutex mutex_;
    std::condition_variable wake_;
    std::deque<std::function<pybind11::object()>> queue_;
    bool done_ = false;
    /// What the Python side raised while the work ran (KeyboardInterrupt, the callback's error).
    std::optional<pybind11::error_already_set> interruption_;
};

}  // namespace variplan::python
