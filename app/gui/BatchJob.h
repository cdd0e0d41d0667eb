#pragma once
// `variplan --batch DIR`: the main job without a display. Solves the parallel variational-IK paper's three paths with both IK
// solvers, plans Khoukhi et al.'s (2005) two cases with both planners and the arm along the circle (Ipopt),
// writes every CSV and summary, and the plots that stand beside the seeds' figures: the parallel variational-IK paper's joint
// angles and errors along each path; Khoukhi et al.'s (2005) trajectory, velocity, force and energy plots of the
// optimum and of the initial trapezoidal solution.

#include <QString>

namespace variplan::gui {

/// Returns the exit status (0: every run succeeded and every file was written).
int runBatchJob(const QString& directory);

}  // namespace variplan::gui
