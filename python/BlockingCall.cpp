#include "BlockingCall.h"

#include <chrono>

namespace py = pybind11;

namespace variplan::python {

namespace {
// How long the calling thread waits between signal checks: Ctrl+C is acted on within this.
constexpr auto kSignalCheckInterval = std::chrono::milliseconds(50);
}  // namespace

BlockingCall::BlockingCall(py::object progress, const CancelToken* userCancel)
    : progress_(std::move(progress)), token_(userCancel)
{
    if (!progress_.is_none() && !PyCallable_Check(progress_.ptr()))
        throw py::type_error("progress must be callable (one argument: an event dict) or None");
}

void BlockingCall::post(std::function<py::object()> make)
{
    {
        std::lock_guard lock(mutex_);
        queue_.push_back(std::move(make));
    }
    wake_.notify_one();
}

void BlockingCall::runOnWorker(const std::function<void()>& body)
{
    std::thread worker([&] {
        body();
        {
            std::lock_guard lock(mutex_);
            done_ = true;
        }
        wake_.notify_one();
    });
    // Nothing below may throw before the join: the worker refers to this frame.
    for (bool done = false; !done;) {
        std::deque<std::function<py::object()>> events;
        {
            py::gil_scoped_release release;
            std::unique_lock lock(mutex_);
            wake_.wait_for(lock, kSignalCheckInterval, [&] { return done_ || !queue_.empty(); });
            events.swap(queue_);
            done = done_;
        }
        deliver(events);
        if (!interruption_ && PyErr_CheckSignals() != 0) {
            interruption_.emplace();  // takes the KeyboardInterrupt (or a signal handler's error)
            token_.cancel();
        }
    }
    worker.join();
    std::deque<std::function<py::object()>> last;
    last.swap(queue_);
    deliver(last);
}

void BlockingCall::deliver(std::deque<std::function<py::object()>>& events)
{
    for (auto& make : events) {
        if (interruption_ || progress_.is_none()) return;
        try {
            progress_(make());
        } catch (py::error_already_set& e) {
            interruption_.emplace(std::move(e));
            token_.cancel();
        } catch (const std::exception& e) {  // building the event failed: raised as the callback's error
            PyErr_SetString(PyExc_RuntimeError, e.what());
            interruption_.emplace();
            token_.cancel();
        }
    }
}

void BlockingCall::raiseIfInterrupted()
{
    if (interruption_) {
        py::error_already_set e = std::move(*interruption_);
        interruption_.reset();
        throw e;
    }
}

}  // namespace variplan::python
