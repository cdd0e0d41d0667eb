#include "cli/OptionValues.h"

#include "cli/CliError.h"

#include <cmath>
#include <iostream>
#include <string>

namespace variplan::cli {

bool parseOrShowHelp(QCommandLineParser& p, const QStringList& arguments)
{
    if (!p.parse(arguments)) throw CliError(p.errorText().toStdString());
    if (!p.isSet("help")) return false;
    std::cout << p.helpText().toStdString();
    return true;
}

double numberOption(const QCommandLineParser& p, const QString& name)
{
    bool ok = false;
    const double v = p.value(name).toDouble(&ok);
    if (!ok || !std::isfinite(v))
        throw CliError("--" + name.toStdString() + ": expected a number, got '" + p.value(name).toStdString() + "'");
    return v;
}

int integerOption(const QCommandLineParser& p, const QString& name, int min, int max, int fallback)
{
    if (!p.isSet(name)) return fallback;
    bool ok = false;
    const int v = p.value(name).toInt(&ok);
    if (!ok || v < min || v > max)
        throw CliError("--" + name.toStdString() + ": expected an integer in " + std::to_string(min) + ".." +
                       std::to_string(max) + ", got '" + p.value(name).toStdString() + "'");
    return v;
}

}  // namespace variplan::cli
