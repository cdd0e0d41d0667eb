// Fuzz target: a path CSV ("x,y" rows, a scenario's "csv" path, the window's path import).
// Accepted files hold finite points; written again as the project writes numbers, they read back
// to the identical points.

#include "FuzzChecks.h"

#include "io/CsvNumber.h"
#include "io/PathCsv.h"

#include <cmath>

namespace variplan::fuzz {

bool fuzzPathCsv(std::string_view input)
{
    Path path;
    if (!accepts([&] { path = parsePathCsv(std::string(input), "fuzz.csv"); })) return false;
    std::string text = "x,y\n";
    for (const Point2& p : path.points) {
        if (!std::isfinite(p.x()) || !std::isfinite(p.y())) throw PropertyViolation("a path CSV was accepted with a non-finite point");
        text += formatDouble(p.x()) + "," + formatDouble(p.y()) + "\n";
    }
    Path again;
    try {
        again = parsePathCsv(text, "again.csv");
    } catch (const std::exception& e) {
        throw PropertyViolation(std::string("the points of an accepted path CSV, written again, do not read back: ") + e.what());
    }
    if (again.points != path.points) throw PropertyViolation("the points of an accepted path CSV read back different");
    return true;
}

}  // namespace variplan::fuzz
