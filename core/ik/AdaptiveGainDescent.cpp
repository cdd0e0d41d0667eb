#include "ik/AdaptiveGainDescent.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace variplan {

double millimetreGainFactor(DescentObjective objective)
{
    return objective == DescentObjective::SquaredError ? 1e6 : 1e3;
}

void AdaptiveGainOptions::validate() const
{
    if (!(initialGain > 0.0) || !std::isfinite(initialGain))
        throw std::invalid_argument("solver.adaptive_gain.initial_gain must be a positive number");
    if (!(decrementFactor > 1.0) || !std::isfinite(decrementFactor))
        throw std::invalid_argument("solver.adaptive_gain.decrement_factor must be > 1");
    if (!(maxError > 0.0) || !std::isfinite(maxError))
        throw std::invalid_argument("solver.adaptive_gain.max_error must be a positive number of metres");
    if (maxIterations < 1) throw std::invalid_argument("solver.adaptive_gain.max_iterations must be >= 1");
    if (!(criterionWeight >= 0.0) || !std::isfinite(criterionWeight))
        throw std::invalid_argument("solver.adaptive_gain.criterion_weight must be >= 0");
    if (!(criterionTolerance > 0.0) || !std::isfinite(criterionTolerance))
        throw std::invalid_argument("solver.adaptive_gain.criterion_tolerance must be > 0 rad");
}

AdaptiveGainDescent::AdaptiveGainDescent(AdaptiveGainOptions options) : options_(options)
{
    options_.validate();
}

void AdaptiveGainDescent::iterate(const SerialArm& arm, const Point2& target, const IkWarmStart& start,
                                  IkWorkspace& ws, IkResult& r, int iterationCap) const
{
    const int cap = std::min(options_.maxIterations, iterationCap);
    const bool carry = options_.gainPolicy == GainPolicy::CarryOver && start.gain > 0.0;
    double gain = carry ? start.gain : options_.initialGain;

    r.q = start.q;  // copy-assign: reuses r.q's storage
    Point2 x = forwardKinematics(arm, r.q, ws.jacobian);
    Point2 e = target - x;
    double distance = e.norm();
    int it = 0;
    r.interrupted = false;
    const bool useCriterion = options_.criterion != SecondaryCriterion::None && options_.criterionWeight > 0.0;
    const double lambda = options_.criterionWeight;
    // Phi = E + lambda g (eq. 3); E as the objective defines it.
    auto functional = [&](double dist, const Eigen::VectorXd& q) {
        const double e = options_.objective == DescentObjective::SquaredError ? dist * dist : dist;
        return useCriterion ? e + lambda * criterionValue(options_.criterion, arm, q) : e;
    };
    double phi = useCriterion ? functional(distance, r.q) : 0.0;
    double lastStep = std::numeric_limits<double>::infinity();
    // List 1, 2.1.1: iterate while the distance exceeds the maximum error. With a criterion, while
    // the steps still move the joints: Phi's minimiser need not meet the point (with the squared
    // error it sits O(lambda) away), so a point whose steps have stalled ends there, converged only
    // when it is within max_error.
    while ((useCriterion ? lastStep > options_.criterionTolerance : distance > options_.maxError) && it < cap) {
        if (ws.cancelled(it)) {
            r.interrupted = true;
            break;
        }
        // 2.1.1.1: dE/dq = -2 J^T e (squared error) or -J^T e / |e| (distance), + lambda dg/dq;
        // 2.1.1.2: q_i = q_{i-1} - K dPhi/dq.
        const double scale = options_.objective == DescentObjective::SquaredError ? -2.0 : (distance > 0 ? -1.0 / distance : 0.0);
        ws.gradient.noalias() = scale * (ws.jacobian.transpose() * e);
        if (useCriterion) {
            criterionGradient(options_.criterion, arm, r.q, ws.nullStep);
            ws.gradient += lambda * ws.nullStep;
        }
        ws.trial = r.q - gain * ws.gradient;
        // 2.1.1.3-5: new coordinates and distance (the Jacobian at the trial comes for free).
        const Point2 xTrial = forwardKinematics(arm, ws.trial, ws.jacobian);
        const Point2 eTrial = target - xTrial;
        const double dTrial = eTrial.norm();
        const double phiTrial = useCriterion ? functional(dTrial, ws.trial) : 0.0;
        ++it;
        // 2.1.1.6: the error (the functional, with a criterion) increased -> the step overshot, decrease K.
        if (useCriterion ? phiTrial > phi : dTrial > distance) {
            gain /= options_.decrementFactor;
            if (options_.overshootPolicy == OvershootPolicy::Reject) {
                forwardKinematics(arm, r.q, ws.jacobian);  // restore J at the kept angles
                continue;
            }
        }
        if (useCriterion) lastStep = (ws.trial - r.q).norm();
        r.q.swap(ws.trial);
        e = eTrial;
        distance = dTrial;
        phi = phiTrial;
    }
    r.iterations = it;
    r.error = distance;
    r.gain = gain;
    r.status = distance <= options_.maxError ? IkStatus::Converged : IkStatus::MaxIterations;
}

}  // namespace variplan
