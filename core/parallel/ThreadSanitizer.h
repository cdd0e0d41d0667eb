#pragma once
// Happens-before edges that ThreadSanitizer cannot see by itself. Qt is not built with TSan and its
// mutexes and wait conditions sit on futexes, so the hand-over of work to a QThreadPool task (start)
// and back (waitForDone), or of an event to another thread's queue, is invisible to it: it then
// reports every later access as a race. These calls state the edge at exactly those hand-overs and
// nowhere else, so a report still means a real race in our code. They compile to nothing unless
// the build is instrumented (-fsanitize=thread, see CMake's VARIPLAN_SANITIZE).

#if defined(__SANITIZE_THREAD__)
#define VARIPLAN_TSAN 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define VARIPLAN_TSAN 1
#endif
#endif

#ifdef VARIPLAN_TSAN
extern "C" void __tsan_acquire(void* addr);
extern "C" void __tsan_release(void* addr);
#endif

namespace variplan::tsan {

/// The sync object of every hand-over to and from a QThreadPool task. A static, not a local the
/// task captures: a task must acquire before it reads anything it captured.
inline char poolHandOver = 0;

/// Everything this thread did so far happens before what follows an acquire() of `sync`.
inline void release([[maybe_unused]] const void* sync)
{
#ifdef VARIPLAN_TSAN
    __tsan_release(const_cast<void*>(sync));
#endif
}
inline void acquire([[maybe_unused]] const void* sync)
{
#ifdef VARIPLAN_TSAN
    __tsan_acquire(const_cast<void*>(sync));
#endif
}

}  // namespace variplan::tsan
