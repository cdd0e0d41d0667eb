#pragma once
// variplan-cli plan SCENARIO [--solver al|ipopt] ...: seed 001's minimum time-energy planning.

#include <QStringList>

namespace variplan::cli {

int runPlan(const QStringList& arguments);

}  // namespace variplan::cli
