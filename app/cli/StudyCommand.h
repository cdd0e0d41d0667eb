#pragma once
// variplan-cli study iota|ee-mass|leg-mass|slider-mass SCENARIO --values a,b,c ...: parameter studies.

#include <QStringList>

namespace variplan::cli {

int runStudy(const QStringList& arguments);

}  // namespace variplan::cli
