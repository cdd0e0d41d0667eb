#pragma once
// variplan-cli solve SCENARIO [options]: IK of every path point, joints CSV and a summary.

#include <QStringList>

namespace variplan::cli {

int runSolve(const QStringList& arguments);

}  // namespace variplan::cli
