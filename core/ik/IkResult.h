#pragma once
// Outcome of solving the inverse kinematics of one reference point.

#include <Eigen/Core>
#include <string_view>

namespace variplan {

enum class IkStatus {
    Converged,      ///< positional error <= the solver's tolerance
    MaxIterations,  ///< iteration cap hit before the tolerance (q is the best iterate reached)
    Unreachable,    ///< target outside the workspace; q is the closest configuration found
    NotSolved,      ///< never attempted (trajectory cancelled before this point)
};

std::string_view toString(IkStatus status);

struct IkResult {
    Eigen::VectorXd q;         ///< rad
    double error = 0.0;        ///< m, |x_ref - x(q)| (distance to the original target)
    int iterations = 0;        ///< solver iterations spent on this point (rejected steps included)
    IkStatus status = IkStatus::NotSolved;
    double gain = 0.0;         ///< seed solver: gain K (SI) at the end, for carry-over; else 0
    /// Stopped by IkWorkspace::cancel before the solver finished: q is an unfinished iterate, not a result.
    bool interrupted = false;
};

/// Where one point's iteration starts: a configuration, and for the seed solver the gain K
/// (SI, rad^2/m^2) to start with; gain <= 0 means "the solver's initial gain".
struct IkWarmStart {
    Eigen::VectorXd q;
    double gain = 0.0;
};

}  // namespace variplan
