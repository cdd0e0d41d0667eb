#include "HelpTexts.h"

#include "robots/RobotRegistry.h"

#include <QCoreApplication>
#include <QObject>

namespace variplan::gui {

QString aboutText()
{
    return QObject::tr("VariPlan %1: a trajectory planning workbench for robot manipulators.\n"
                       "Headless core (Eigen, Ipopt, Qt Core), Qt6 window, QCustomPlot plots.\n\n"
                       "It reproduces two papers (Help > References): the parallel variational IK of a redundant arm, "
                       "and Khoukhi, Baron and Balazinski's (2005) minimum time-energy planning of parallel "
                       "kinematic machines; its robots: %2.")
        .arg(QCoreApplication::applicationVersion(), QString::fromStdString(robotKindList()));
}

QString referencesText()
{
    return QObject::tr("\"Parallel Processing Applied to Robot Manipulator Trajectory Planning\" (seed 000): the variational "
                       "inverse kinematics of a redundant planar arm along 1000-point paths, steepest descent with an "
                       "adaptive gain K, the points shared among parallel workers (Tables I-III); its method is "
                       "A. R. Hirakawa's (doctoral dissertation, Yokohama National University, 1997).\n\n"
                       "A. Khoukhi, L. Baron, M. Balazinski, \"Multi-Objective Off-Line Programming of Parallel Kinematic "
                       "Machines\", technical report CDT-P2877-05 (seed 001): minimum time-energy, singularity-free "
                       "planning of a 2-DOF planar PKM by a decoupled augmented Lagrangian with an L-BFGS inner loop "
                       "(Tables 1-2).\n\n"
                       "F. Bourbonnais, P. Bigras, I. A. Bonev (2015), minimum-time pick-and-place planning of a five-bar: "
                       "the five-bar's working and assembly modes.\n\n"
                       "H. Pham, Q.-C. Pham (2018), TOPP-RA: the arm's timing along its path.\n\n"
                       "A. Wächter, L. T. Biegler (2006), \"On the implementation of an interior-point filter line-search "
                       "algorithm for large-scale nonlinear programming\", Mathematical Programming 106: the method of "
                       "VariPlan's interior point, the default planner, and of Ipopt, the reference.");
}

}  // namespace variplan::gui
