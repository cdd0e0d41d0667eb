#include "io/PathCsv.h"

#include "io/CsvNumber.h"
#include "io/FileIo.h"

#include <QFileInfo>
#include <cmath>
#include <sstream>

namespace variplan {

namespace {
/// A row none of whose words (split at commas, semicolons, tabs and spaces) is a number: "x,y",
/// "x [m];y [m]" are headers; "5e-1;8e-1" is a malformed row of data.
bool isHeader(const std::string& line)
{
    std::string word;
    double v = 0.0;
    for (const char c : line + ",") {
        if (c == ',' || c == ';' || c == '\t' || c == ' ') {
            if (!word.empty() && parseDouble(word, v)) return false;
            word.clear();
        } else {
            word += c;
        }
    }
    return true;
}
}  // namespace

Path parsePathCsv(const std::string& text, const std::string& sourceName)
{
    Path path;
    path.name = sourceName;
    std::istringstream in(text);
    std::string line;
    int lineNo = 0;
    bool firstContent = true;
    while (std::getline(in, line)) {
        ++lineNo;
        if (line.size() > kMaxPathCsvLine)
            throw FileFormatError(sourceName + ":" + std::to_string(lineNo) + ": line longer than " +
                                  std::to_string(kMaxPathCsvLine) + " characters (expected 'x,y' in metres)");
        if (!line.empty() && line.back() == '\r') line.pop_back();
        const auto firstChar = line.find_first_not_of(" \t");
        if (firstChar == std::string::npos || line[firstChar] == '#') continue;
        const auto comma = line.find(',');
        double x = 0.0, y = 0.0;
        const bool ok = comma != std::string::npos &&
                        line.find(',', comma + 1) == std::string::npos &&
                        parseDouble(line.substr(0, comma), x) && parseDouble(line.substr(comma + 1), y);
        if (!ok) {
            // A header names its columns ("x,y", "x [m];y [m]"); a first row of numbers only is data
            // that is malformed ("0.45,0.8,1" was dropped as a header, the path's first point lost).
            if (firstContent && isHeader(line)) { firstContent = false; continue; }
            throw FileFormatError(sourceName + ":" + std::to_string(lineNo) +
                                  ": expected two numbers 'x,y' in metres, got '" + line + "'");
        }
        if (!std::isfinite(x) || !std::isfinite(y))
            throw FileFormatError(sourceName + ":" + std::to_string(lineNo) + ": point is not finite");
        if (!withinPathRange(Point2(x, y)))
            throw FileFormatError(sourceName + ":" + std::to_string(lineNo) + ": point lies beyond ±1e6 m (x and y in metres)");
        firstContent = false;
        if (path.points.size() >= static_cast<std::size_t>(kMaxPathPoints))
            throw FileFormatError(sourceName + ":" + std::to_string(lineNo) + ": more than " + std::to_string(kMaxPathPoints) +
                                  " points (the limit of a path)");
        path.points.emplace_back(x, y);
    }
    if (path.points.empty()) throw FileFormatError(sourceName + ": no points found (expected rows 'x,y')");
    return path;
}

Path loadPathCsv(const std::string& fileName)
{
    Path p = parsePathCsv(readFileText(fileName), fileName);
    p.name = QFileInfo(QString::fromStdString(fileName)).completeBaseName().toStdString();
    return p;
}

}  // namespace variplan
