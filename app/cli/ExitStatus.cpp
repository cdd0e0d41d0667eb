#include "cli/ExitStatus.h"

#include <csignal>

namespace variplan::cli {

namespace {
CancelToken interrupted;  // a lock-free atomic flag: safe to set from a signal handler

extern "C" void onInterrupt(int signal)
{
    interrupted.cancel();
    std::signal(signal, SIG_DFL);  // a second Ctrl+C ends the process
}
}  // namespace

const CancelToken& interruptToken() { return interrupted; }

void installInterruptHandler()
{
    std::signal(SIGINT, onInterrupt);
    std::signal(SIGTERM, onInterrupt);
}

}  // namespace variplan::cli
