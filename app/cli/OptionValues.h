#pragma once
// Parsing of a command's options and their typed values, with errors that name the flag (exit status 2).

#include <QCommandLineParser>

namespace variplan::cli {

/// Parses a command's arguments; prints the help and returns true for --help. Throws CliError
/// (exit status 2) naming an unknown option or a missing value.
bool parseOrShowHelp(QCommandLineParser& parser, const QStringList& arguments);

/// The option's value as a finite number.
double numberOption(const QCommandLineParser& parser, const QString& name);
/// The option's value as an integer in [min, max]; `fallback` when the option is not set.
int integerOption(const QCommandLineParser& parser, const QString& name, int min, int max, int fallback);

}  // namespace variplan::cli
