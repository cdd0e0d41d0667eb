#include "robots/CommandLineFlags.h"

#include <QRegularExpression>
#include <QString>
#include <cmath>
#include <stdexcept>

namespace variplan {

double flagNumber(const FlagValues& flags, const std::string& name)
{
    const std::string& text = flags.at(name);
    const QString q = QString::fromStdString(text).trimmed();
    bool ok = false;
    const double v = q.toDouble(&ok);
    if (ok && std::isfinite(v)) return v;
    // Written as a number but past what a double holds (1e400, 1e-400): say so, "not a number" misleads.
    static const QRegularExpression numeral(QStringLiteral("^[+-]?(\\d+\\.?\\d*|\\.\\d+)([eE][+-]?\\d+)?$"));
    if (!ok && numeral.match(q).hasMatch())
        throw std::invalid_argument("--" + name + ": '" + text + "' is out of a double's range (magnitudes from 4.9e-324 to 1.8e308, or 0)");
    throw std::invalid_argument("--" + name + ": expected a number, got '" + text + "'");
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
