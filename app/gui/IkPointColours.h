#pragma once
// How the serial arm's canvas colours its IK points after a run (by worker, by error, by status), and
// the keys that say what each colour means. The error scale is against the tolerance the solver
// iterated to: green far below it, yellow at it, orange above it (not converged; the unreachable
// points' red stays their own), on a log scale. Against the tolerance rather than the run's worst error, so that a run whose every point
// stopped at the tolerance (the adaptive gain does) reads "at the tolerance", not "the worst".

#include "ArmCanvas.h"

#include <QColor>

namespace variplan::gui {

/// Errors this many decades or more below the tolerance are the greenest; this many above, the reddest.
inline constexpr double kErrorColourDecadesBelow = 3.0, kErrorColourDecadesAbove = 2.0;

/// The colour of a positional error (m) against the solver's tolerance (m).
QRgb ikErrorColour(double error, double tolerance);

inline constexpr QRgb kConvergedColour = qRgb(40, 160, 60);
inline constexpr QRgb kNotConvergedColour = qRgb(240, 160, 0);
/// What a point the run has not reached is painted in by a replay (its key's "not solved yet").
inline constexpr QRgb kNotSolvedColour = qRgb(200, 200, 200);

using ColourKey = QVector<widgets::ArmCanvas::ColourKeyEntry>;
/// "worker 0" ... for the workers of a run (workers beyond the palette's eight share its colours).
ColourKey workerKey(int workers);
/// The error scale a decade a step, the tolerance named, and the unreachable points' red.
ColourKey errorKey(double tolerance);
ColourKey statusKey();

}  // namespace variplan::gui
