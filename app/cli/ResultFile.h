#pragma once
// Where a command's result goes: --out when the run succeeded; beside it under a name that says
// what happened when it failed or was cancelled, so a re-run with a typo never replaces a good file.

#include <string>

namespace variplan::cli {

enum class RunOutcome { Succeeded, Failed, Cancelled };

/// "x-plan.csv" -> "x-plan.failed.csv" (Failed) or "x-plan.cancelled.csv" (Cancelled).
std::string resultFileName(const std::string& out, RunOutcome outcome);

/// Writes `text` atomically to resultFileName(out, outcome), or to stdout for "-"; returns what
/// the summary should name ("stdout" or the file).
std::string writeResult(const std::string& out, const std::string& text, RunOutcome outcome);

}  // namespace variplan::cli
