#pragma once
// Cooperative cancellation: the GUI or CLI sets it from any thread; workers check it between points.
// A token may follow a parent: it reads as cancelled when it or its parent is (a solve that stops
// itself, on an exhausted iteration budget, without touching the caller's token).

#include <atomic>

namespace variplan {

class CancelToken {
public:
    CancelToken() = default;
    explicit CancelToken(const CancelToken* parent) : parent_(parent) {}
    CancelToken(const CancelToken&) = delete;
    CancelToken& operator=(const CancelToken&) = delete;

    void cancel() { flag_.store(true, std::memory_order_relaxed); }
    bool isCancelled() const { return flag_.load(std::memory_order_relaxed) || (parent_ && parent_->isCancelled()); }
    void reset() { flag_.store(false, std::memory_order_relaxed); }

private:
    std::atomic<bool> flag_{false};
    const CancelToken* parent_ = nullptr;
};

}  // namespace variplan
