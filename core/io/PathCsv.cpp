#include "io/PathCsv.h"

#include "io/CsvNumber.h"
#include "io/FileIo.h"

#include <QFileInfo>
#include <cmath>
#include <sstream>

namespace variplan {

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
            if (firstContent) { firstContent = false; continue; }  // header row
            throw FileFormatError(sourceName + ":" + std::to_string(lineNo) +
                                  ": expected two numbers 'x,y' in metres, got '" + line + "'");
        }
        if (!std::isfinite(x) || !std::isfinite(y))
            throw FileFormatError(sourceName + ":" + std::to_string(lineNo) + ": point is not finite");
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
