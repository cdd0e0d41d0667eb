#include "ik/NewtonSolver.h"

#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace variplan {

void NewtonSolverOptions::validate() const
{
    if (!(tolerance > 0.0) || !std::isfinite(tolerance))
        throw std::invalid_argument("solver.newton.tolerance must be a positive number of metres");
    if (maxIterations < 1) throw std::invalid_argument("solver.newton.max_iterations must be >= 1");
    if (!(dampingBias > 0.0) || !std::isfinite(dampingBias))
        throw std::invalid_argument("solver.newton.damping_bias must be > 0");
    if (!(criterionWeight >= 0.0) || !std::isfinite(criterionWeight))
        throw std::invalid_argument("solver.newton.criterion_weight must be >= 0");
    if (!(criterionTolerance > 0.0) || !std::isfinite(criterionTolerance))
        throw std::invalid_argument("solver.newton.criterion_tolerance must be > 0");
}

NewtonSolver::NewtonSolver(NewtonSolverOptions options) : options_(options)
{
    options_.validate();
}

void NewtonSolver::iterate(const SerialArm& arm, const Point2& target, const IkWarmStart& start,
                           IkWorkspace& ws, IkResult& r, int iterationCap) const
{
    const bool useCriterion =
        options_.criterion != SecondaryCriterion::None && options_.criterionWeight > 0.0;
    constexpr double kMaxNullStep = 0.1;  // rad per iteration: a trust region for the secondary motion
    r.q = start.q;  // copy-assign: reuses r.q's storage
    Point2 e = target - forwardKinematics(arm, r.q, ws.jacobian);
    double distance = e.norm();
    double damping = 1.0;     // multiplier on mu, raised when a step fails to reduce the error
    double nullScale = 1.0;   // fraction of the null-space step, halved when a step is rejected
    double nullOptimality = useCriterion ? std::numeric_limits<double>::infinity() : 0.0;
    int it = 0;
    r.interrupted = false;
    const int cap = std::min(options_.maxIterations, iterationCap);
    while (it < cap) {
        if (distance <= options_.tolerance && nullOptimality <= options_.criterionTolerance) break;
        if (ws.cancelled(it)) {
            r.interrupted = true;
            break;
        }
        const Eigen::Matrix2d a = ws.jacobian * ws.jacobian.transpose() +
                                  damping * (e.squaredNorm() + options_.dampingBias) *
                                      Eigen::Matrix2d::Identity();
        const Eigen::Matrix2d aInv = a.inverse();  // 2x2 closed form, SPD by construction
        ws.step.noalias() = ws.jacobian.transpose() * (aInv * e);
        if (useCriterion) {
            criterionGradient(options_.criterion, arm, r.q, ws.gradient);
            // z = -lambda grad g projected on the null space: z - J^+ (J z), same damped J^+.
            ws.nullStep = -options_.criterionWeight * ws.gradient;
            const Eigen::Vector2d jz = ws.jacobian * ws.nullStep;
            ws.nullStep.noalias() -= ws.jacobian.transpose() * (aInv * jz);
            nullOptimality = ws.nullStep.norm();
            const double cap = ws.nullStep.cwiseAbs().maxCoeff();
            const double scale = nullScale * (cap > kMaxNullStep ? kMaxNullStep / cap : 1.0);
            if (distance <= options_.tolerance && nullOptimality <= options_.criterionTolerance) break;
            ws.step += scale * ws.nullStep;
        }
        ws.trial = r.q + ws.step;
        const Point2 eTrial = target - forwardKinematics(arm, ws.trial, ws.jacobian);
        const double dTrial = eTrial.norm();
        const bool criterionOk = !useCriterion || distance > options_.tolerance ||
                                 criterionValue(options_.criterion, arm, ws.trial) <=
                                     criterionValue(options_.criterion, arm, r.q);
        ++it;
        // Accept a step that reduces the error, or one that keeps it within the tolerance while
        // lowering g; otherwise damp harder, shorten the null-space move and retry from the old q.
        if ((dTrial < distance || dTrial <= options_.tolerance) && criterionOk) {
            r.q.swap(ws.trial);
            e = eTrial;
            distance = dTrial;
            damping = std::max(1.0, damping * 0.1);
            nullScale = std::min(1.0, nullScale * 2.0);
        } else {
            damping *= 10.0;
            nullScale *= 0.5;
            forwardKinematics(arm, r.q, ws.jacobian);
            if (damping > 1e12) break;  // no descent left: a local minimum of E (or a singular target)
        }
    }
    // The null-space motion is only first-order consistent with the position: finish with
    // position-only Gauss-Newton steps so the tolerance holds whatever the criterion did.
    for (int polish = 0; useCriterion && distance > options_.tolerance && polish < 20; ++polish) {
        const Eigen::Matrix2d a = ws.jacobian * ws.jacobian.transpose() +
                                  (e.squaredNorm() + options_.dampingBias) * Eigen::Matrix2d::Identity();
        ws.trial = r.q + ws.jacobian.transpose() * (a.inverse() * e);
        const Point2 eTrial = target - forwardKinematics(arm, ws.trial, ws.jacobian);
        ++it;
        if (!(eTrial.norm() < distance)) { forwardKinematics(arm, r.q, ws.jacobian); break; }
        r.q.swap(ws.trial);
        e = eTrial;
        distance = e.norm();
    }
    r.iterations = it;
    r.error = distance;
    r.gain = 0.0;
    r.status = distance <= options_.tolerance ? IkStatus::Converged : IkStatus::MaxIterations;
}

}  // namespace variplan
