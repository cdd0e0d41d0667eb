#pragma once
// The derivative check every planning problem's tests run: objective gradient and Jacobian
// against central differences (declared sparsity complete), the exact Hessian of
// 0.8 f + lambda^T g for a fixed spread of multipliers, and the one-pass evaluation the solvers
// use (evaluateWithDerivatives) against the four separate callbacks.

#include "model/SerialArm.h"
#include "planning/NlpProblem.h"

#include <QString>
#include <cmath>

/// Seed 000's arm with a 1.5 kg payload: the arm the planning tests drive (the payload makes the
/// tip's dynamics matter).
inline variplan::SerialArm payloadArm()
{
    variplan::SerialArm arm = variplan::SerialArm::seed000();
    arm.payloadMass = 1.5;
    return arm;
}

/// Empty when every derivative matches; otherwise what failed, with the error.
inline QString derivativeCheckFailure(const variplan::NlpProblem& problem, const Eigen::VectorXd& z)
{
    const variplan::GradientCheck g = variplan::checkGradients(problem, z);
    if (!(g.objectiveError < 1e-6)) return QString("objective gradient error %1").arg(g.objectiveError);
    if (!(g.jacobianError < 1e-6))
        return QString("Jacobian error %1 at (%2, %3)").arg(g.jacobianError).arg(g.worstRow).arg(g.worstCol);
    if (g.missingEntries != 0) return QString("%1 Jacobian entries outside the declared structure").arg(g.missingEntries);
    double f = 0.0;
    Eigen::VectorXd grad, values, jac, gradRef, valuesRef, jacRef;
    problem.evaluateWithDerivatives(z, f, grad, values, jac);
    problem.objectiveGradient(z, gradRef);
    problem.constraints(z, valuesRef);
    problem.jacobianValues(z, jacRef);
    const double fRef = problem.objective(z);
    // f and g from the AD'd forces' values may differ from the plain forces by rounding only.
    auto close = [](const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
        return a.size() == b.size() && (a - b).cwiseAbs().maxCoeff() <= 1e-12 * (1.0 + b.cwiseAbs().maxCoeff());
    };
    if (!(std::abs(f - fRef) <= 1e-12 * (1.0 + std::abs(fRef)))) return QString("one-pass objective %1 vs %2").arg(f, 0, 'g', 17).arg(fRef, 0, 'g', 17);
    if (grad != gradRef) return QString("one-pass gradient differs from objectiveGradient");
    if (jac != jacRef) return QString("one-pass Jacobian differs from jacobianValues");
    if (!close(values, valuesRef)) return QString("one-pass constraint values differ from constraints");
    const Eigen::VectorXd lambda = Eigen::VectorXd::LinSpaced(problem.constraintCount(), -2.0, 3.0);
    const double h = variplan::checkHessian(problem, z, 0.8, lambda);
    if (!(h < 1e-5)) return QString("Hessian error %1").arg(h);
    return {};
}
