#pragma once
// One palette for every view that shows which IK worker solved a point (the canvas's points during
// a run, after it and in the batch replay), and the colour of points the IK could not reach.

#include <QColor>
#include <algorithm>

namespace variplan::gui {

inline constexpr QRgb kUnreachableColour = qRgb(220, 20, 30);

inline QRgb workerColour(int worker)
{
    static constexpr QRgb colours[] = {qRgb(31, 119, 180), qRgb(255, 127, 14), qRgb(44, 160, 44), qRgb(148, 103, 189),
                                       qRgb(140, 86, 75), qRgb(227, 119, 194), qRgb(23, 190, 207), qRgb(188, 189, 34)};
    return colours[std::max(0, worker) % 8];
}

}  // namespace variplan::gui
