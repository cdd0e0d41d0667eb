#include "cli/OptionValues.h"

#include "cli/CliError.h"
#include "robots/CommandLineFlags.h"

#include <QRegularExpression>
#include <algorithm>
#include <cmath>
#include <vector>
#include <iostream>
#include <string>

namespace variplan::cli {

namespace {

/// The option names the parser knows, read off its help text: QCommandLineParser keeps its options
/// to itself, and the help lists each as "  -u <W>" or "  -h, --help" at a line's start.
QStringList knownOptionNames(const QCommandLineParser& p)
{
    static const QRegularExpression entry(QStringLiteral("^  (-{1,2}[A-Za-z0-9][A-Za-z0-9-]*)(?:, (-{1,2}[A-Za-z0-9][A-Za-z0-9-]*))?"),
                                          QRegularExpression::MultilineOption);
    QStringList names;
    for (auto it = entry.globalMatch(p.helpText()); it.hasNext();) {
        const QRegularExpressionMatch m = it.next();
        for (int g = 1; g <= 2; ++g)
            if (m.hasCaptured(g)) names << m.captured(g);
    }
    return names;
}

/// Levenshtein's edit distance: the typo's distance to each known name.
int editDistance(const QString& a, const QString& b)
{
    std::vector<int> row(static_cast<size_t>(b.size()) + 1);
    for (size_t j = 0; j < row.size(); ++j) row[j] = static_cast<int>(j);
    for (qsizetype i = 1; i <= a.size(); ++i) {
        int diagonal = row[0];
        row[0] = static_cast<int>(i);
        for (qsizetype j = 1; j <= b.size(); ++j) {
            const int above = row[static_cast<size_t>(j)];
            row[static_cast<size_t>(j)] = std::min({above + 1, row[static_cast<size_t>(j - 1)] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
            diagonal = above;
        }
    }
    return row.back();
}

QString dashed(const QString& name) { return (name.size() == 1 ? "-" : "--") + name; }

std::string unknownOptionMessage(const QCommandLineParser& p, const QStringList& arguments, const QString& name)
{
    const QStringList known = knownOptionNames(p);
    bool typedLong = false;  // "--x": a one-letter name typed as a long option
    for (const QString& a : arguments) {
        if (a == "--") break;  // positional arguments from here on
        if (a.section('=', 0, 0) == "--" + name) typedLong = true;
    }
    if (name.size() == 1 && !typedLong) {
        // "-intervals" reads as the short options -i -n -t ... (the first unknown of them need not be
        // its first letter: "-history" is -h, then -i): say what was typed and what was meant.
        for (const QString& a : arguments) {
            if (a == "--") break;
            if (a.size() > 2 && a.startsWith('-') && !a.startsWith("--")) {
                const QString word = a.section('=', 0, 0);
                if (known.contains("-" + word))
                    return "unknown option " + word.toStdString() + " (long options take two dashes: -" + word.toStdString() + ")";
            }
        }
        return "unknown option -" + name.toStdString() + "; --help lists the options";  // one letter: any suggestion a guess
    }
    const QString typed = "--" + name;
    if (name.size() == 1) return "unknown option " + typed.toStdString() + "; --help lists the options";
    QString best;
    int bestDistance = 3;  // two edits at most: further off, a suggestion is a guess
    for (const QString& k : known) {
        const int d = editDistance(typed, k);
        if (d < bestDistance) {
            bestDistance = d;
            best = k;
        }
    }
    return "unknown option " + typed.toStdString() + (best.isEmpty() ? std::string() : " (did you mean " + best.toStdString() + "?)") +
           "; --help lists the options";
}

}  // namespace

bool parseOrShowHelp(QCommandLineParser& p, const QStringList& arguments)
{
    if (!p.parse(arguments)) {
        const QStringList unknown = p.unknownOptionNames();
        throw CliError(unknown.isEmpty() ? p.errorText().toStdString() : unknownOptionMessage(p, arguments, unknown.front()));
    }
    // A flag given twice would silently take its last value: a mistake more often than a choice.
    const QStringList found = p.optionNames();
    for (qsizetype i = 0; i < found.size(); ++i)
        if (found.indexOf(found[i]) != i) {
            const QStringList values = p.values(found[i]);
            throw CliError(dashed(found[i]).toStdString() + ": given " + std::to_string(found.count(found[i])) + " times" +
                           (values.isEmpty() ? std::string() : " ('" + values.join("', '").toStdString() + "')") + "; give it once");
        }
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
