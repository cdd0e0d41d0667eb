#include "robots/CommandLineFlags.h"

#include <QString>
#include <cmath>
#include <stdexcept>

namespace variplan {

double flagNumber(const FlagValues& flags, const std::string& name)
{
    const std::string& text = flags.at(name);
    bool ok = false;
    const double v = QString::fromStdString(text).toDouble(&ok);
    if (!ok || !std::isfinite(v)) throw std::invalid_argument("--" + name + ": expected a number, got '" + text + "'");
    return v;
}

int flagInteger(const FlagValues& flags, const std::string& name, int min, int max, int fallback)
{
    const auto it = flags.find(name);
    if (it == flags.end()) return fallback;
    bool ok = false;
    const int v = QString::fromStdString(it->second).toInt(&ok);
    if (!ok || v < min || v > max)
        throw std::invalid_argument("--" + name + ": expected an integer in " + std::to_string(min) + ".." + std::to_string(max) +
                                    ", got '" + it->second + "'");
    return v;
}

}  // namespace variplan
