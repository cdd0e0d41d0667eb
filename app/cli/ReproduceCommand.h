#pragma once
// variplan-cli reproduce table1|table2|table3: the parallel variational-IK paper's tables beside ours.

#include <QStringList>

namespace variplan::cli {

int runReproduce(const QStringList& arguments);

}  // namespace variplan::cli
