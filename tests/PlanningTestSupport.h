#pragma once
// The derivative check every planning problem's tests run: objective gradient and Jacobian
// against central differences (declared sparsity complete), and the exact Hessian of
// 0.8 f + lambda^T g for a fixed spread of multipliers.

#include "planning/NlpProblem.h"

#include <QString>

/// Empty when every derivative matches; otherwise what failed, with the error.
inline QString derivativeCheckFailure(const variplan::NlpProblem& problem, const Eigen::VectorXd& z)
{
    const variplan::GradientCheck g = variplan::checkGradients(problem, z);
    if (!(g.objectiveError < 1e-6)) return QString("objective gradient error %1").arg(g.objectiveError);
    if (!(g.jacobianError < 1e-6))
        return QString("Jacobian error %1 at (%2, %3)").arg(g.jacobianError).arg(g.worstRow).arg(g.worstCol);
    if (g.missingEntries != 0) return QString("%1 Jacobian entries outside the declared structure").arg(g.missingEntries);
    const Eigen::VectorXd lambda = Eigen::VectorXd::LinSpaced(problem.constraintCount(), -2.0, 3.0);
    const double h = variplan::checkHessian(problem, z, 0.8, lambda);
    if (!(h < 1e-5)) return QString("Hessian error %1").arg(h);
    return {};
}
