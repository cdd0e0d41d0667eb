#include "IkPointColours.h"

#include "WorkerColours.h"

#include <QCoreApplication>
#include <algorithm>
#include <cmath>

namespace variplan::gui {

namespace {
QString tr(const char* text) { return QCoreApplication::translate("IkPointColours", text); }
/// "1e-9 m" (QString's "1e-09" without the exponent's zero), "0.0001 m".
QString metres(double value) { return QString::number(value, 'g', 2).replace("e-0", "e-").replace("e+0", "e+") + " m"; }
}  // namespace

QRgb ikErrorColour(double error, double tolerance)
{
    const double decades = std::log10(std::max(error, 1e-300) / std::max(tolerance, 1e-300));  // 0 at the tolerance
    const double hue = decades <= 0.0
                           ? 0.33 - 0.18 * std::clamp((decades + kErrorColourDecadesBelow) / kErrorColourDecadesBelow, 0.0, 1.0)
                           : 0.15 - 0.07 * std::clamp(decades / kErrorColourDecadesAbove, 0.0, 1.0);
    return QColor::fromHsvF(hue, 0.9, 0.85).rgb();
}

ColourKey workerKey(int workers)
{
    ColourKey key;
    const int shown = std::clamp(workers, 1, 8);
    for (int w = 0; w < shown; ++w) {
        // Workers beyond the palette share its colours: each entry names the workers it stands for.
        QStringList sharing;
        for (int v = w; v < std::max(workers, 1); v += 8) sharing << QString::number(v);
        key.append({workerColour(w), sharing.size() > 1 ? tr("workers %1").arg(sharing.join(", ")) : tr("worker %1").arg(w)});
    }
    key.append({kUnreachableColour, tr("unreachable")});
    return key;
}

ColourKey errorKey(double tolerance)
{
    ColourKey key;
    const double lowest = tolerance * std::pow(10.0, -kErrorColourDecadesBelow);
    key.append({ikErrorColour(lowest, tolerance), tr("%1 or less").arg(metres(lowest))});
    for (double e = lowest * 10.0; e < tolerance * 0.99; e *= 10.0) key.append({ikErrorColour(e, tolerance), metres(e)});
    key.append({ikErrorColour(tolerance, tolerance), tr("%1: the tolerance").arg(metres(tolerance))});
    const double highest = tolerance * std::pow(10.0, kErrorColourDecadesAbove);
    key.append({ikErrorColour(highest, tolerance), tr("%1 or more: not converged").arg(metres(highest))});
    key.append({kUnreachableColour, tr("unreachable")});
    return key;
}

ColourKey statusKey()
{
    return {{kConvergedColour, tr("converged")}, {kNotConvergedColour, tr("iteration cap: not converged")}, {kUnreachableColour, tr("unreachable")}};
}

}  // namespace variplan::gui
