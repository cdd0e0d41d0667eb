// Fuzz target: a joints CSV as `solve` writes it and the window's File > Open of results reads it
// back. An accepted file, written again by the project's writer, reads back to a trajectory that
// writes the very same text (write . read is idempotent: nothing is lost or changed by a cycle).

#include "FuzzChecks.h"

#include "io/JointCsv.h"

namespace variplan::fuzz {

bool fuzzJointCsv(std::string_view input)
{
    JointCsvContents contents;
    if (!accepts([&] { contents = parseJointCsv(std::string(input), "fuzz-joints.csv"); })) return false;
    if (contents.path.size() != contents.result.size() || contents.result.joints.cols() != static_cast<Eigen::Index>(contents.result.size()))
        throw PropertyViolation("an accepted joints CSV has " + std::to_string(contents.path.size()) + " path points, " +
                                std::to_string(contents.result.size()) + " records and " +
                                std::to_string(contents.result.joints.cols()) + " joint columns");
    JointCsvOptions options;
    options.workerColumn = contents.hasWorkerColumn;
    const std::string written = jointCsvText(contents.path, contents.result, options);
    JointCsvContents again;
    try {
        again = parseJointCsv(written, "again-joints.csv");
    } catch (const std::exception& e) {
        throw PropertyViolation(std::string("a joints CSV written by the program does not read back: ") + e.what() + "\n" + written);
    }
    JointCsvOptions againOptions;
    againOptions.workerColumn = again.hasWorkerColumn;
    if (jointCsvText(again.path, again.result, againOptions) != written)
        throw PropertyViolation("a joints CSV changes on a write-read cycle:\n" + written);
    return true;
}

}  // namespace variplan::fuzz
