#include "cli/OptionValues.h"

#include "cli/CliError.h"
#include "robots/CommandLineFlags.h"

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

// The same parsing and messages as the robots' flags (robots/CommandLineFlags.h), as a CliError.
double numberOption(const QCommandLineParser& p, const QString& name)
{
    const std::string key = name.toStdString();
    try {
        return flagNumber({{key, p.value(name).toStdString()}}, key);
    } catch (const std::invalid_argument& e) {
        throw CliError(e.what());
    }
}

int integerOption(const QCommandLineParser& p, const QString& name, int min, int max, int fallback)
{
    if (!p.isSet(name)) return fallback;
    const std::string key = name.toStdString();
    try {
        return flagInteger({{key, p.value(name).toStdString()}}, key, min, max, fallback);
    } catch (const std::invalid_argument& e) {
        throw CliError(e.what());
    }
}

}  // namespace variplan::cli
