#pragma once
// What variplan-cli's exit status means, in one place (also in --help and the README), and the
// interrupt that cancels a running solve or plan.

#include "common/CancelToken.h"

namespace variplan::cli {

enum ExitStatus : int {
    kSuccess = 0,       ///< every point converged / the plan is optimal or acceptable
    kSolveFailed = 1,   ///< unreachable or unconverged points, constraints violated, solver failure
    kInvalidInput = 2,  ///< a bad flag, file, field or value (the message names it)
    kCancelled = 3,     ///< interrupted (SIGINT, SIGTERM): the solve stopped, partial results kept aside
};

/// Explained in --help texts.
inline constexpr const char* kExitStatusHelp =
    "Exit status: 0 success; 1 the solve failed (unreachable or unconverged points, violated constraints, "
    "solver failure); 2 invalid input (the message names the flag, file or field); 3 cancelled (Ctrl+C). "
    "A failed or cancelled run never replaces --out: it writes what it has to NAME.failed.csv or "
    "NAME.cancelled.csv and says so.";

/// Cancelled by SIGINT or SIGTERM once installInterruptHandler() ran (a second signal ends the
/// process at once, as usual).
const CancelToken& interruptToken();
void installInterruptHandler();

}  // namespace variplan::cli
