#pragma once
// Joint trajectory CSV: one header row, one row per path point, SI units (m, rad), full precision.
// Columns: index,x_ref,y_ref,q1..qn,x,y,error,iterations,worker,status
// The worker column records scheduling (which worker solved the point), not a result: it is the
// one column that may differ between thread counts, so it can be left out for byte comparisons.

#include "io/PathCsv.h"
#include "parallel/PathIkResult.h"
#include "path/Path.h"

#include <string>
#include <vector>

namespace variplan {

struct TimedDynamics;

struct JointCsvOptions {
    bool workerColumn = true;
    /// When set (the path was timed), columns t, tau1..taun (N m), power (W), work (J, cumulative actuator work) follow.
    const TimedDynamics* dynamics = nullptr;
    double dt = 0.0;  ///< s between samples, with `dynamics`
};

std::string jointCsvText(const Path& path, const PathIkResult& result,
                         const JointCsvOptions& options = {});
/// Atomic write (QSaveFile): on failure the previous file is left untouched. Throws FileFormatError.
void writeJointCsv(const std::string& fileName, const Path& path, const PathIkResult& result,
                   const JointCsvOptions& options = {});

/// A joint CSV read back: the reference path and the trajectory (wall time and threads unknown).
struct JointCsvContents {
    Path path;
    PathIkResult result;
    bool hasWorkerColumn = false;
};
JointCsvContents parseJointCsv(const std::string& text, const std::string& sourceName);
JointCsvContents readJointCsv(const std::string& fileName);

}  // namespace variplan
