#pragma once
// `variplan --screenshot DIR`: the window at a fixed size, offscreen, on the default project:
// the whole window, the arm canvas with a solved path and the robot, the PKM canvas with its
// singularity regions, every editor and every plot panel, as PNGs.

#include <QString>

namespace variplan::gui {

/// Returns the process exit status (0 when every PNG was written).
int writeScreenshots(const QString& directory);

}  // namespace variplan::gui
