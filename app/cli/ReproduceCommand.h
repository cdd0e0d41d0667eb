#pragma once
// variplan-cli reproduce table1|table2|table3: seed 000's tables beside ours.

#include <QStringList>

namespace variplan::cli {

int runReproduce(const QStringList& arguments);

}  // namespace variplan::cli
