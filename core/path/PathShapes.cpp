#include "path/PathShapes.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace variplan {

namespace {
void requirePositive(double v, const char* field)
{
    if (!(v > 0.0) || !std::isfinite(v))
        throw std::invalid_argument(std::string("path.") + field + " must be a positive number");
}
}  // namespace

Path squarePath(const Point2& centre, double side, std::size_t count)
{
    requirePositive(side, "side");
    const double h = side / 2.0;
    const std::vector<Point2> v = {centre + Point2(h, 0.0), centre + Point2(h, h),
                                   centre + Point2(-h, h), centre + Point2(-h, -h),
                                   centre + Point2(h, -h)};
    return {"square", resampleByArcLength(v, count, true), true};
}

Path lozengePath(const Point2& centre, double side, std::size_t count)
{
    requirePositive(side, "side");
    const double d = side / std::numbers::sqrt2;  // half diagonal
    const std::vector<Point2> v = {centre + Point2(d, 0.0), centre + Point2(0.0, d),
                                   centre + Point2(-d, 0.0), centre + Point2(0.0, -d)};
    return {"lozenge", resampleByArcLength(v, count, true), true};
}

Path circlePath(const Point2& centre, double radius, std::size_t count, double startAngle)
{
    requirePositive(radius, "radius");
    if (count == 0) throw std::invalid_argument("path.points must be >= 1");
    Path p{"circle", {}, true};
    p.points.reserve(count);
    for (std::size_t i = 0; i < count; ++i) {
        const double a = startAngle + 2.0 * std::numbers::pi * static_cast<double>(i) /
                                          static_cast<double>(count);
        p.points.push_back(centre + radius * Point2(std::cos(a), std::sin(a)));
    }
    return p;
}

Path linePath(const Point2& from, const Point2& to, std::size_t count)
{
    return {"line", resampleByArcLength({from, to}, count, false), false};
}

Path polylinePath(const std::vector<Point2>& vertices, std::size_t count, bool closed)
{
    return {closed ? "polygon" : "polyline", resampleByArcLength(vertices, count, closed), closed};
}

Path seedSquare(std::size_t count)
{
    Path p = squarePath({0.375, 0.5}, 0.25, count);
    p.name = "arm-square";
    return p;
}

Path seedLozenge(std::size_t count)
{
    Path p = lozengePath({0.25, 0.5}, 0.25 * std::numbers::sqrt2, count);
    p.name = "arm-lozenge";
    return p;
}

Path seedCircle(std::size_t count)
{
    Path p = circlePath({0.3, 0.5}, 0.2, count);
    p.name = "arm-circle";
    return p;
}

}  // namespace variplan
