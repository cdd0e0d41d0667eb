#pragma once
// Typed values of QCommandLineParser options, with errors that name the flag (exit status 2).

#include <QCommandLineParser>

namespace variplan::cli {

/// The option's value as a finite number.
double numberOption(const QCommandLineParser& parser, const QString& name);
/// The option's value as an integer in [min, max]; `fallback` when the option is not set.
int integerOption(const QCommandLineParser& parser, const QString& name, int min, int max, int fallback);

}  // namespace variplan::cli
