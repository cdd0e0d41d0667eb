#include "planning/InteriorPointProblem.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace variplan {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kScalingGradient = 100.0;  ///< Ipopt's nlp_scaling_max_gradient
}  // namespace

InteriorPointProblem::InteriorPointProblem(const NlpProblem& p, const Eigen::VectorXd& x0) : problem_(p)
{
    n_ = p.variableCount();
    const int rows = p.constraintCount();
    p.variableBounds(xl_, xu_);
    p.constraintBounds(gl_, gu_);
    Eigen::VectorXd grad, g, jac;
    double f = 0.0;
    p.evaluateWithDerivatives(x0, f, grad, g, jac);
    objectiveScale_ = std::min(1.0, kScalingGradient / std::max(grad.lpNorm<Eigen::Infinity>(), 1e-300));
    Eigen::VectorXd rowMax = Eigen::VectorXd::Zero(rows);
    const auto& structure = p.jacobianStructure();
    for (size_t e = 0; e < structure.size(); ++e)
        rowMax[structure[e].row] = std::max(rowMax[structure[e].row], std::abs(jac[static_cast<Eigen::Index>(e)]));
    rowScale_.resize(rows);
    for (int r = 0; r < rows; ++r) rowScale_[r] = std::min(1.0, kScalingGradient / std::max(rowMax[r], 1e-300));
    for (int r = 0; r < rows; ++r)
        if (gl_[r] != gu_[r]) inequality_.push_back(r);
    for (int i = 0; i < n_; ++i)
        if (xl_[i] == xu_[i]) fixed_.push_back(i);
    m_ = rows + static_cast<int>(fixed_.size());
    ny_ = n_ + static_cast<int>(inequality_.size());
    slackOfRow_.assign(static_cast<size_t>(rows), -1);
    for (size_t j = 0; j < inequality_.size(); ++j) slackOfRow_[static_cast<size_t>(inequality_[j])] = static_cast<int>(j);
    jacobian_ = structure;
    for (size_t j = 0; j < inequality_.size(); ++j) jacobian_.push_back({inequality_[j], n_ + static_cast<int>(j)});
    for (size_t j = 0; j < fixed_.size(); ++j) jacobian_.push_back({rows + static_cast<int>(j), fixed_[j]});
    lower_.resize(ny_);
    upper_.resize(ny_);
    for (int i = 0; i < n_; ++i) {
        const bool isFixed = xl_[i] == xu_[i];
        lower_[i] = isFixed || !std::isfinite(xl_[i]) ? -kInf : xl_[i];
        upper_[i] = isFixed || !std::isfinite(xu_[i]) ? kInf : xu_[i];
    }
    for (size_t j = 0; j < inequality_.size(); ++j) {
        const int r = inequality_[j];
        lower_[n_ + static_cast<int>(j)] = std::isfinite(gl_[r]) ? rowScale_[r] * gl_[r] : -kInf;
        upper_[n_ + static_cast<int>(j)] = std::isfinite(gu_[r]) ? rowScale_[r] * gu_[r] : kInf;
    }
}

Eigen::VectorXd InteriorPointProblem::slacksFor(const Eigen::VectorXd& g) const
{
    Eigen::VectorXd s(static_cast<Eigen::Index>(inequality_.size()));
    for (size_t j = 0; j < inequality_.size(); ++j) s[static_cast<Eigen::Index>(j)] = rowScale_[inequality_[j]] * g[inequality_[j]];
    return s;
}

void InteriorPointProblem::constraintsOf(const Eigen::VectorXd& y, const Eigen::VectorXd& g, Eigen::VectorXd& c) const
{
    const int rows = static_cast<int>(g.size());
    c.resize(m_);
    for (int r = 0; r < rows; ++r) {
        const int j = slackOfRow_[static_cast<size_t>(r)];
        c[r] = rowScale_[r] * g[r] - (j < 0 ? rowScale_[r] * gl_[r] : y[n_ + j]);
    }
    for (size_t j = 0; j < fixed_.size(); ++j) c[rows + static_cast<int>(j)] = y[fixed_[j]] - xl_[fixed_[j]];
}

double InteriorPointProblem::evaluate(const Eigen::VectorXd& y, Eigen::VectorXd& c) const
{
    const double f = problem_.evaluate(y.head(n_), g_);
    constraintsOf(y, g_, c);
    return objectiveScale_ * f;
}

double InteriorPointProblem::evaluateWithDerivatives(const Eigen::VectorXd& y, Eigen::VectorXd& gradient, Eigen::VectorXd& c,
                                                     Eigen::VectorXd& jac) const
{
    double f = 0.0;
    Eigen::VectorXd gx, values;
    problem_.evaluateWithDerivatives(y.head(n_), f, gx, g_, values);
    gradient = Eigen::VectorXd::Zero(ny_);
    gradient.head(n_) = objectiveScale_ * gx;
    constraintsOf(y, g_, c);
    const auto& structure = problem_.jacobianStructure();
    jac.resize(static_cast<Eigen::Index>(jacobian_.size()));
    for (size_t e = 0; e < structure.size(); ++e)
        jac[static_cast<Eigen::Index>(e)] = rowScale_[structure[e].row] * values[static_cast<Eigen::Index>(e)];
    const size_t slackEnd = structure.size() + inequality_.size();
    for (size_t e = structure.size(); e < jacobian_.size(); ++e) jac[static_cast<Eigen::Index>(e)] = e < slackEnd ? -1.0 : 1.0;
    return objectiveScale_ * f;
}

void InteriorPointProblem::hessian(const Eigen::VectorXd& y, const Eigen::VectorXd& lambda, Eigen::VectorXd& values) const
{
    const Eigen::Index rows = rowScale_.size();
    problem_.hessianValues(y.head(n_), objectiveScale_, lambda.head(rows).cwiseProduct(rowScale_), values);
}

double InteriorPointProblem::unscaledViolation(const Eigen::VectorXd& c) const
{
    double v = 0.0;
    for (Eigen::Index r = 0; r < rowScale_.size(); ++r) v = std::max(v, std::abs(c[r]) / rowScale_[r]);
    for (Eigen::Index r = rowScale_.size(); r < c.size(); ++r) v = std::max(v, std::abs(c[r]));
    return v;
}

void InteriorPointProblem::unscaledMultipliers(const Eigen::VectorXd& lambda, const Eigen::VectorXd& zL, const Eigen::VectorXd& zU,
                                               Eigen::VectorXd& rows, Eigen::VectorXd& bounds) const
{
    const Eigen::Index r = rowScale_.size();
    rows = lambda.head(r).cwiseProduct(rowScale_) / objectiveScale_;
    bounds = (zU.head(n_) - zL.head(n_)) / objectiveScale_;
    for (size_t j = 0; j < fixed_.size(); ++j) bounds[fixed_[j]] += lambda[r + static_cast<Eigen::Index>(j)] / objectiveScale_;
}

}  // namespace variplan
