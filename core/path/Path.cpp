#include "path/Path.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace variplan {

double Path::length() const
{
    double total = 0.0;
    for (std::size_t i = 1; i < points.size(); ++i) total += (points[i] - points[i - 1]).norm();
    if (closed && points.size() > 1) total += (points.front() - points.back()).norm();
    return total;
}

std::vector<Point2> resampleByArcLength(const std::vector<Point2>& vertices, std::size_t count,
                                        bool closed)
{
    if (vertices.empty()) throw std::invalid_argument("path: no points to resample");
    for (std::size_t i = 0; i < vertices.size(); ++i) {
        if (!vertices[i].allFinite()) throw std::invalid_argument("path: point " + std::to_string(i) + " is not finite");
        if (!withinPathRange(vertices[i]))
            throw std::invalid_argument("path: point " + std::to_string(i) + " lies beyond ±1e6 m (x and y in metres)");
    }
    if (count == 0) throw std::invalid_argument("path: the point count must be >= 1");
    if (!closed && count < 2 && vertices.size() > 1)
        throw std::invalid_argument("path: an open path needs a point count >= 2");

    std::vector<Point2> loop = vertices;
    if (closed) loop.push_back(vertices.front());
    // Cumulative arc length at each vertex.
    std::vector<double> s(loop.size(), 0.0);
    for (std::size_t i = 1; i < loop.size(); ++i) s[i] = s[i - 1] + (loop[i] - loop[i - 1]).norm();
    const double total = s.back();
    if (total == 0.0) return std::vector<Point2>(count, vertices.front());

    std::vector<Point2> out;
    out.reserve(count);
    const double spacing = closed ? total / static_cast<double>(count)
                                  : total / static_cast<double>(count - 1);
    std::size_t seg = 1;
    for (std::size_t k = 0; k < count; ++k) {
        const double target = (!closed && k + 1 == count) ? total : spacing * static_cast<double>(k);
        while (seg + 1 < loop.size() && s[seg] < target) ++seg;
        const double segLen = s[seg] - s[seg - 1];
        const double t = segLen > 0.0 ? (target - s[seg - 1]) / segLen : 0.0;
        out.push_back(loop[seg - 1] + std::clamp(t, 0.0, 1.0) * (loop[seg] - loop[seg - 1]));
    }
    return out;
}

}  // namespace variplan
