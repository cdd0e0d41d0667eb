#include "robots/ProjectOption.h"

#include <QString>

namespace variplan {

std::vector<QJsonValue> optionNames(std::initializer_list<const char*> names)
{
    std::vector<QJsonValue> out;
    for (const char* n : names) out.emplace_back(QString::fromLatin1(n));
    return out;
}

const std::vector<QJsonValue>& booleanOption()
{
    static const std::vector<QJsonValue> values{QJsonValue(false), QJsonValue(true)};
    return values;
}

}  // namespace variplan
