#pragma once
// The core's points (Eigen, metres) as the polylines the canvases draw.

#include "model/Kinematics.h"

#include <QPointF>
#include <QVector>
#include <vector>

namespace variplan::gui {

inline QVector<QPointF> toQt(const std::vector<Point2>& v)
{
    QVector<QPointF> out;
    out.reserve(static_cast<qsizetype>(v.size()));
    for (const Point2& p : v) out << QPointF(p.x(), p.y());
    return out;
}

}  // namespace variplan::gui
