#pragma once
// Status enums compared by name, so a failing QCOMPARE prints "unreachable" rather than 2.

#include "ik/IkResult.h"

#include <QString>

inline QString statusName(variplan::IkStatus status)
{
    return QString::fromUtf8(variplan::toString(status).data(), static_cast<qsizetype>(variplan::toString(status).size()));
}
