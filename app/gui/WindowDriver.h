#pragma once
// Drives a MainWindow to the end of its runs: what the screenshot command, the batch job and the
// GUI tests need (start a run, then wait for it without blocking on a modal).

#include "MainWindow.h"

namespace variplan::gui {

/// Triggers `action` and spins the event loop until the run it started has finished (or timeout).
bool runAndWait(MainWindow& window, const QString& action, int timeoutMs = 120000);
/// The studies the screenshots show: the time weight's default sweep (the Pareto front), then the
/// robot's first sensitivity (RobotCase::studyParameters), each with Ipopt, waiting for each.
bool runDefaultStudies(MainWindow& window, int timeoutMs = 120000);
/// Spins the event loop until the window's run controller is idle.
bool waitForRuns(MainWindow& window, int timeoutMs = 120000);

}  // namespace variplan::gui
