#include "ik/SeedSteepestDescent.h"

#include <cmath>
#include <stdexcept>

namespace variplan {

double millimetreGainFactor(DescentObjective objective)
{
    return objective == DescentObjective::SquaredError ? 1e6 : 1e3;
}

void SeedSolverOptions::validate() const
{
    if (!(initialGain > 0.0) || !std::isfinite(initialGain))
        throw std::invalid_argument("solver.seed.initial_gain must be a positive number");
    if (!(decrementFactor > 1.0) || !std::isfinite(decrementFactor))
        throw std::invalid_argument("solver.seed.decrement_factor must be > 1");
    if (!(maxError > 0.0) || !std::isfinite(maxError))
        throw std::invalid_argument("solver.seed.max_error must be a positive number of metres");
    if (maxIterations < 1) throw std::invalid_argument("solver.seed.max_iterations must be >= 1");
}

SeedSteepestDescent::SeedSteepestDescent(SeedSolverOptions options) : options_(options)
{
    options_.validate();
}

void SeedSteepestDescent::iterate(const SerialArm& arm, const Point2& target, const IkWarmStart& start,
                                  IkWorkspace& ws, IkResult& r) const
{
    const bool carry = options_.gainPolicy == GainPolicy::CarryOver && start.gain > 0.0;
    double gain = carry ? start.gain : options_.initialGain;

    r.q = start.q;  // copy-assign: reuses r.q's storage
    Point2 x = forwardKinematics(arm, r.q, ws.jacobian);
    Point2 e = target - x;
    double distance = e.norm();
    int it = 0;
    r.interrupted = false;
    // List 1, 2.1.1: iterate while the distance exceeds the maximum error.
    while (distance > options_.maxError && it < options_.maxIterations) {
        if (ws.cancelled(it)) {
            r.interrupted = true;
            break;
        }
        // 2.1.1.1: dE/dq = -2 J^T e (squared error) or -J^T e / |e| (distance);
        // 2.1.1.2: q_i = q_{i-1} - K dE/dq.
        const double scale = options_.objective == DescentObjective::SquaredError ? -2.0 : -1.0 / distance;
        ws.gradient.noalias() = scale * (ws.jacobian.transpose() * e);
        ws.trial = r.q - gain * ws.gradient;
        // 2.1.1.3-5: new coordinates and distance (the Jacobian at the trial comes for free).
        const Point2 xTrial = forwardKinematics(arm, ws.trial, ws.jacobian);
        const Point2 eTrial = target - xTrial;
        const double dTrial = eTrial.norm();
        ++it;
        // 2.1.1.6: the error increased -> the step overshot the reference point, decrease K.
        if (dTrial > distance) {
            gain /= options_.decrementFactor;
            if (options_.overshootPolicy == OvershootPolicy::Reject) {
                forwardKinematics(arm, r.q, ws.jacobian);  // restore J at the kept angles
                continue;
            }
        }
        r.q.swap(ws.trial);
        e = eTrial;
        distance = dTrial;
    }
    r.iterations = it;
    r.error = distance;
    r.gain = gain;
    r.status = distance <= options_.maxError ? IkStatus::Converged : IkStatus::MaxIterations;
}

}  // namespace variplan
