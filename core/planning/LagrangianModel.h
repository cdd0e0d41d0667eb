#pragma once
// The augmented Lagrangian's model of a problem (Nocedal & Wright 17.4, LANCELOT's form): the rows
// scaled at the start point and kept as one-sided constraints with their multipliers; the merit
// L_A(z; lambda, rho) with its gradient (memoised per point), the Newton matrix that preconditions
// L-BFGS, the dense per-stage expansion the stagewise (DDP) inner loop needs, the violation, the
// first-order multiplier update and the multiplier estimates a warm start takes back. Used by
// solveWithAugmentedLagrangian (AugmentedLagrangian.cpp) and the interior point's inner problem
// (AugmentedLagrangianSubproblem.h); its own file so the outer loop reads on its own.

#include "planning/NewtonPreconditioner.h"
#include "planning/NlpProblem.h"
#include "planning/StagewiseNewton.h"

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace variplan {

/// The problem's rows as scaled one-sided constraints, with their multipliers.
class LagrangianModel {
public:
    /// keptOut (full variables only, decoupled null): rows left out of the merit, for an inner
    /// solver that keeps them as constraints of its own (AugmentedLagrangianSubproblem.h).
    LagrangianModel(const NlpProblem& p, const DecoupledNlp* decoupled, const std::vector<bool>* keptOut = nullptr)
        : p_(p), decoupled_(decoupled), structure_(p.jacobianStructure())
    {
        p.variableBounds(zl_, zu_);
        p.constraintBounds(gl_, gu_);
        implicit_.assign(static_cast<std::size_t>(p.constraintCount()), false);
        if (keptOut && !decoupled_) implicit_ = *keptOut;
        // Bounds on the solver's own variables are kept by projection in L-BFGS, not penalised.
        projected_.assign(static_cast<std::size_t>(p.variableCount()), !decoupled_);
        if (decoupled_)
            for (int j = 0; j < decoupled_->controlCount(); ++j)
                projected_[static_cast<std::size_t>(decoupled_->controlIndex(j))] = true;
        if (decoupled_)
            for (int i = 0; i < p.constraintCount(); ++i) implicit_[static_cast<std::size_t>(i)] = decoupled_->isImplicitRow(i);
        const Eigen::VectorXd z0 = toFull(initialPoint());
        // Gradient-based scaling at the initial point.
        Eigen::VectorXd grad, jac;
        p.objectiveGradient(z0, grad);
        fScale_ = std::min(1.0, 100.0 / std::max(1e-300, grad.cwiseAbs().maxCoeff()));
        p.jacobianValues(z0, jac);
        Eigen::VectorXd rowMax = Eigen::VectorXd::Zero(p.constraintCount());
        for (std::size_t e = 0; e < structure_.size(); ++e)
            rowMax[structure_[e].row] = std::max(rowMax[structure_[e].row], std::abs(jac[static_cast<Eigen::Index>(e)]));
        rowScale_ = rowMax.unaryExpr([](double m) { return m > 0 ? std::min(1.0, 100.0 / m) : 1.0; });
        lambda_.setZero(p.constraintCount());     // equalities, and the upper side of inequalities
        lambdaLow_.setZero(p.constraintCount());  // lower side of inequalities
        boundUp_.setZero(p.variableCount());
        boundLow_.setZero(p.variableCount());
        if (const auto* s = dynamic_cast<const StagewiseNlp*>(decoupled_)) prepareStagewise(*s, jac);
    }

    /// Set when the merit's Hessian is block diagonal by stage once the recursion is the dynamics
    /// (every row within one stage, or a sum of h_k): what the stagewise inner solver needs.
    const StagewiseNlp* stagewise() const { return stagewise_; }

    bool isEquality(Eigen::Index i) const { return gl_[i] == gu_[i]; }
    bool skip(Eigen::Index i) const { return implicit_[static_cast<std::size_t>(i)]; }
    bool isProjected(Eigen::Index j) const { return projected_[static_cast<std::size_t>(j)]; }

    /// Bounds of the solver's variables (for the projection).
    void solverBounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const
    {
        lower = decoupled_ ? decoupled_->controlsOf(zl_) : zl_;
        upper = decoupled_ ? decoupled_->controlsOf(zu_) : zu_;
    }

    /// The solver's variables: the controls u of a decoupled problem, else z itself.
    Eigen::VectorXd initialPoint() const { return decoupled_ ? decoupled_->initialControls() : p_.initialPoint(); }
    Eigen::VectorXd toFull(const Eigen::VectorXd& x) const
    {
        if (!decoupled_) return x;
        Eigen::VectorXd z;
        decoupled_->expand(x, z);
        return z;
    }

    /// L_A and its gradient with respect to the solver's variables.
    double value(const Eigen::VectorXd& x, Eigen::VectorXd& grad, double rho)
    {
        if (!decoupled_) return valueFull(x, grad, rho);
        decoupled_->expand(x, z_);
        const double la = valueFull(z_, gz_, rho);
        decoupled_->pullBack(z_, gz_, grad);
        return la;
    }

    /// d L_A / d g_i of every row, the rows, their Jacobian values (jacobianStructure()'s order) and
    /// the objective's scale, at the last point valueFull evaluated.
    const Eigen::VectorXd& rowCoefficients() const { return coef_; }
    const Eigen::VectorXd& rowsAtLastEvaluation() const { return g_; }
    /// The rows at the last point meritOnly evaluated.
    const Eigen::VectorXd& rowsOfLastMeritOnly() const { return trialG_; }
    const Eigen::VectorXd& jacobianAtLastEvaluation() const { return jac_; }
    double objectiveScale() const { return fScale_; }

    /// Forgets the memoised merit, so the next evaluation computes it again (the kernel benchmark
    /// times a whole stage expansion, its merit evaluation included).
    void invalidate() { memoValid_ = false; }

    /// L_A and its gradient with respect to z.
    double valueFull(const Eigen::VectorXd& z, Eigen::VectorXd& grad, double rho)
    {
        // The stagewise loop expands the model at the point it has just evaluated (the accepted
        // trial): the same z, rho and multipliers give the same merit, so it is not computed twice.
        if (memoValid_ && rho == memoRho_ && z.size() == memoZ_.size() && z == memoZ_) {
            grad = memoGrad_;
            return memoValue_;
        }
        double f = 0.0;
        memoValid_ = false;  // g_ and jac_ are overwritten, even by an evaluation that throws
        p_.evaluateWithDerivatives(z, f, grad, g_, jac_);
        grad *= fScale_;
        coef_.setZero(g_.size());
        const double la = withPenalty(fScale_ * f, z, g_, rho, &coef_, &grad);
        for (std::size_t e = 0; e < structure_.size(); ++e)
            grad[structure_[e].col] += coef_[structure_[e].row] * jac_[static_cast<Eigen::Index>(e)];
        memoZ_ = z;
        memoGrad_ = grad;
        memoRho_ = rho;
        memoValue_ = la;
        memoValid_ = true;
        return la;
    }

    /// L_A alone at the solver's variables x: the objective and the rows' values without any
    /// derivative (half to two thirds of valueFull's time: `variplan-bench kernels`), for line-search
    /// trials that may be rejected.
    /// Leaves the memo alone; the value equals value()'s up to the rounding of the two evaluations.
    double meritOnly(const Eigen::VectorXd& x, double rho)
    {
        const Eigen::VectorXd* z = &x;
        if (decoupled_) {
            decoupled_->expand(x, trialZ_);
            z = &trialZ_;
        }
        const double f = p_.evaluate(*z, trialG_);
        return withPenalty(fScale_ * f, *z, trialG_, rho, nullptr, nullptr);
    }

    /// Newton matrix of L_A with respect to z at the solver point x: the problem's Lagrangian
    /// Hessian with the penalty's multipliers (d L_A / d g_i) plus the second derivative of the
    /// penalty, rho s_i^2 grad g_i grad g_i^T, over the equality rows and active inequality rows.
    /// Also leaves dL_A/dz at z in grad.
    Eigen::SparseMatrix<double> newtonMatrix(const Eigen::VectorXd& z, double rho, Eigen::VectorXd& grad)
    {
        valueFull(z, grad, rho);  // leaves the rows' values, Jacobian and coefficients in g_, jac_, coef_
        const Eigen::Index nz = z.size();
        std::vector<Eigen::Triplet<double>> t;
        if (p_.hasHessian()) {
            Eigen::VectorXd hv;
            p_.hessianValues(z, fScale_, coef_, hv);
            const auto& hs = p_.hessianStructure();
            for (std::size_t e = 0; e < hs.size(); ++e) {
                const double value = hv[static_cast<Eigen::Index>(e)];
                t.emplace_back(hs[e].row, hs[e].col, value);
                if (hs[e].row != hs[e].col) t.emplace_back(hs[e].col, hs[e].row, value);
            }
        }
        const Eigen::VectorXd weight = rowCurvatures(rho);
        std::vector<Eigen::Triplet<double>> jt;
        for (std::size_t e = 0; e < structure_.size(); ++e)
            if (weight[structure_[e].row] > 0)
                jt.emplace_back(structure_[e].row, structure_[e].col, jac_[static_cast<Eigen::Index>(e)]);
        Eigen::SparseMatrix<double> j(g_.size(), nz);
        j.setFromTriplets(jt.begin(), jt.end());
        for (Eigen::Index k = 0; k < nz; ++k) {
            if (isProjected(k)) continue;
            const bool active = (std::isfinite(zu_[k]) && boundUp_[k] + rho * (z[k] - zu_[k]) > 0) ||
                                (std::isfinite(zl_[k]) && boundLow_[k] + rho * (zl_[k] - z[k]) > 0);
            if (active) t.emplace_back(k, k, rho);
        }
        Eigen::SparseMatrix<double> h(nz, nz);
        h.setFromTriplets(t.begin(), t.end());
        const Eigen::SparseMatrix<double> jtwj = j.transpose() * weight.asDiagonal() * j;
        return h + jtwj;
    }

    /// d^2 L_A / d g_i^2 of every row at the last evaluation: rho s_i^2 for equalities and active
    /// inequality sides, 0 otherwise.
    Eigen::VectorXd rowCurvatures(double rho) const
    {
        Eigen::VectorXd weight = Eigen::VectorXd::Zero(g_.size());
        for (Eigen::Index i = 0; i < g_.size(); ++i) {
            if (skip(i)) continue;
            const double s2 = rowScale_[i] * rowScale_[i];
            if (isEquality(i)) { weight[i] = rho * s2; continue; }
            if (std::isfinite(gu_[i]) && lambda_[i] + rho * rowScale_[i] * (g_[i] - gu_[i]) > 0) weight[i] += rho * s2;
            if (std::isfinite(gl_[i]) && lambdaLow_[i] + rho * rowScale_[i] * (gl_[i] - g_[i]) > 0) weight[i] += rho * s2;
        }
        return weight;
    }

    /// The merit's quadratic model at the controls u, stage by stage (see StageExpansion): the
    /// exact Newton matrix of L_A over z (as newtonMatrix) assembled straight into its dense
    /// per-stage blocks -- the problem's Lagrangian Hessian, rho s_i^2 grad g_i grad g_i^T of every
    /// curved row (each lies within one stage) and the active bounds -- with the sum rows as terms
    /// of the elapsed time T = sum h_k. No sparse matrix: O(N) work in memory reused between calls.
    void stageExpansion(const Eigen::VectorXd& u, double rho, StageExpansion& e)
    {
        const StagewiseNlp& s = *stagewise_;
        const int n = s.stageCount(), d = s.stageDof(), block = 3 * d + 1;
        decoupled_->expand(u, z_);
        valueFull(z_, gz_, rho);  // leaves the rows' values, Jacobian and coefficients in g_, jac_, coef_
        e.x.resize(static_cast<std::size_t>(n + 1));
        e.g.resize(static_cast<std::size_t>(n));
        e.H.resize(static_cast<std::size_t>(n));
        for (int k = 0; k < n; ++k) e.H[static_cast<std::size_t>(k)].setZero(block, block);
        e.HN.setZero(2 * d, 2 * d);
        auto entry = [&](int row, int col) -> double& {  // (row, col) of z, both in one stage
            const int k = stageOf(row);
            const int i = row - s.stageOffset(k), j = col - s.stageOffset(k);
            return k == n ? e.HN(i, j) : e.H[static_cast<std::size_t>(k)](i, j);
        };
        if (p_.hasHessian()) {
            p_.hessianValues(z_, fScale_, coef_, hessianValues_);
            const auto& hs = p_.hessianStructure();
            for (std::size_t k = 0; k < hs.size(); ++k) {
                const double value = hessianValues_[static_cast<Eigen::Index>(k)];
                entry(hs[k].row, hs[k].col) += value;
                if (hs[k].row != hs[k].col) entry(hs[k].col, hs[k].row) += value;
            }
        }
        const Eigen::VectorXd weight = rowCurvatures(rho);
        e.timeGradient = e.timeCurvature = 0.0;
        for (const auto& [row, a] : sumRows_) {
            e.timeGradient += coef_[row] * a;
            e.timeCurvature += weight[row] * a * a;
        }
        // Jacobian entries come row by row (rowStart_): the penalty's curvature of each curved row.
        for (int row = 0; row < static_cast<int>(rowStart_.size()) - 1; ++row) {
            const double w = weight[row];
            if (!(w > 0) || isSumRow(row)) continue;
            const int from = rowStart_[static_cast<std::size_t>(row)], to = rowStart_[static_cast<std::size_t>(row) + 1];
            for (int a = from; a < to; ++a)
                for (int b = from; b < to; ++b)
                    entry(structure_[static_cast<std::size_t>(a)].col, structure_[static_cast<std::size_t>(b)].col) += w * jac_[a] * jac_[b];
        }
        for (Eigen::Index k = 0; k < z_.size(); ++k) {
            if (isProjected(k)) continue;
            const bool active = (std::isfinite(zu_[k]) && boundUp_[k] + rho * (z_[k] - zu_[k]) > 0) ||
                                (std::isfinite(zl_[k]) && boundLow_[k] + rho * (zl_[k] - z_[k]) > 0);
            if (active) entry(static_cast<int>(k), static_cast<int>(k)) += rho;
        }
        for (std::size_t k = 0; k < structure_.size(); ++k)
            if (isSumRow(structure_[k].row)) gz_[structure_[k].col] -= coef_[structure_[k].row] * jac_[static_cast<Eigen::Index>(k)];
        for (int k = 0; k <= n; ++k) {
            e.x[static_cast<std::size_t>(k)] = z_.segment(s.stageOffset(k), 2 * d);
            if (k < n) e.g[static_cast<std::size_t>(k)] = gz_.segment(s.stageOffset(k), block);
        }
        e.gN = gz_.segment(s.stageOffset(n), 2 * d);
    }

    /// Factorises the Newton matrix in the solver's variables (dense S^T H S for controls).
    bool factorizeNewton(const Eigen::VectorXd& x, double rho, NewtonPreconditioner& out)
    {
        const Eigen::VectorXd z = toFull(x);
        Eigen::VectorXd gz;  // dL_A/dz
        const Eigen::SparseMatrix<double> h = newtonMatrix(z, rho, gz);
        if (!decoupled_) return out.setSparse(h);
        // Row i of S = dz/du is the pull-back of the unit vector e_i.
        Eigen::MatrixXd s(z.size(), x.size());
        Eigen::VectorXd e = Eigen::VectorXd::Zero(z.size()), row;
        for (Eigen::Index i = 0; i < z.size(); ++i) {
            e[i] = 1.0;
            decoupled_->pullBack(z, e, row);
            s.row(i) = row.transpose();
            e[i] = 0.0;
        }
        // The recursion's own curvature: Hessian of gz^T z(u) for the fixed gradient gz = dL_A/dz,
        // by central differences of the (cheap, dynamics-free) pull-back.
        Eigen::MatrixXd curvature(x.size(), x.size());
        Eigen::VectorXd zp, zm, gp, gm;
        for (Eigen::Index j = 0; j < x.size(); ++j) {
            const double step = 1e-6 * std::max(1.0, std::abs(x[j]));
            Eigen::VectorXd xp = x, xm = x;
            xp[j] += step;
            xm[j] -= step;
            decoupled_->expand(xp, zp);
            decoupled_->expand(xm, zm);
            decoupled_->pullBack(zp, gz, gp);
            decoupled_->pullBack(zm, gz, gm);
            curvature.col(j) = (gp - gm) / (2 * step);
        }
        return out.setDense(s.transpose() * (h * s) + 0.5 * (curvature + curvature.transpose()));
    }

    /// Scaled violation: |c| for equalities, max(0, d) for inequalities (bounds included).
    double violation(const Eigen::VectorXd& x)
    {
        const Eigen::VectorXd z = toFull(x);
        memoValid_ = false;  // g_ is overwritten
        p_.constraints(z, g_);
        double v = 0.0;
        for (Eigen::Index i = 0; i < g_.size(); ++i) {
            if (skip(i)) continue;
            const double s = rowScale_[i];
            if (isEquality(i)) v = std::max(v, std::abs(s * (g_[i] - gl_[i])));
            else v = std::max({v, s * (g_[i] - gu_[i]), s * (gl_[i] - g_[i])});
        }
        for (Eigen::Index j = 0; j < z.size(); ++j)
            if (!isProjected(j)) v = std::max({v, z[j] - zu_[j], zl_[j] - z[j]});
        return v;
    }

    /// The multipliers in the problem's own terms at x (see PlanResult): the first-order estimates
    /// d L_A / d g_i / fScale at x, i.e. the multipliers the next update would give.
    void multiplierEstimates(const Eigen::VectorXd& x, double rho, Eigen::VectorXd& y, Eigen::VectorXd& yz)
    {
        const Eigen::VectorXd z = toFull(x);
        Eigen::VectorXd grad;
        valueFull(z, grad, rho);  // leaves coef_
        y = coef_ / fScale_;
        yz.setZero(z.size());
        for (Eigen::Index j = 0; j < z.size(); ++j) {
            if (isProjected(j)) continue;
            if (std::isfinite(zu_[j])) yz[j] += std::max(0.0, boundUp_[j] + rho * (z[j] - zu_[j]));
            if (std::isfinite(zl_[j])) yz[j] -= std::max(0.0, boundLow_[j] + rho * (zl_[j] - z[j]));
        }
        yz /= fScale_;
    }

    /// Multipliers in the problem's own terms (as multiplierEstimates gives them) into this solve's
    /// scaled rows; a sign that no side of a row can take is dropped.
    void setMultipliers(const Eigen::VectorXd& y, const Eigen::VectorXd& yz)
    {
        memoValid_ = false;
        if (y.size() == g_.size() || y.size() == p_.constraintCount())
            for (Eigen::Index i = 0; i < y.size(); ++i) {
                if (skip(i) || !std::isfinite(y[i])) continue;
                const double scaled = y[i] * fScale_ / rowScale_[i];
                if (isEquality(i)) lambda_[i] = scaled;
                else if (scaled > 0 && std::isfinite(gu_[i])) lambda_[i] = scaled;
                else if (scaled < 0 && std::isfinite(gl_[i])) lambdaLow_[i] = -scaled;
            }
        if (yz.size() == zl_.size())
            for (Eigen::Index j = 0; j < yz.size(); ++j) {
                if (isProjected(j) || !std::isfinite(yz[j])) continue;
                if (yz[j] > 0 && std::isfinite(zu_[j])) boundUp_[j] = yz[j] * fScale_;
                else if (yz[j] < 0 && std::isfinite(zl_[j])) boundLow_[j] = -yz[j] * fScale_;
            }
    }

    /// First-order multiplier update at the inner solution.
    void updateMultipliers(const Eigen::VectorXd& x, double rho)
    {
        const Eigen::VectorXd z = toFull(x);
        memoValid_ = false;  // g_ is overwritten, and the multipliers change the merit
        p_.constraints(z, g_);
        for (Eigen::Index i = 0; i < g_.size(); ++i) {
            if (skip(i)) continue;
            const double s = rowScale_[i];
            if (isEquality(i)) {
                lambda_[i] += rho * s * (g_[i] - gl_[i]);
                continue;
            }
            if (std::isfinite(gu_[i])) lambda_[i] = std::max(0.0, lambda_[i] + rho * s * (g_[i] - gu_[i]));
            if (std::isfinite(gl_[i])) lambdaLow_[i] = std::max(0.0, lambdaLow_[i] + rho * s * (gl_[i] - g_[i]));
        }
        for (Eigen::Index j = 0; j < z.size(); ++j) {
            if (isProjected(j)) continue;
            if (std::isfinite(zu_[j])) boundUp_[j] = std::max(0.0, boundUp_[j] + rho * (z[j] - zu_[j]));
            if (std::isfinite(zl_[j])) boundLow_[j] = std::max(0.0, boundLow_[j] + rho * (zl_[j] - z[j]));
        }
    }

private:
    int stageOf(int zIndex) const
    {
        const int block = 3 * stagewise_->stageDof() + 1;
        return std::min(zIndex / block, stagewise_->stageCount());
    }
    bool isSumRow(int row) const { return !sumRowOf_.empty() && sumRowOf_[static_cast<std::size_t>(row)]; }

    /// Checks that every row and Hessian entry stays within one stage, except rows that are a
    /// multiple of sum h_k (T <= T max); records those. Leaves stagewise_ null otherwise.
    void prepareStagewise(const StagewiseNlp& s, const Eigen::VectorXd& jac)
    {
        const int n = s.stageCount(), d = s.stageDof(), block = 3 * d + 1;
        if (s.stageOffset(1) != block) return;
        stagewise_ = &s;
        const int rows = p_.constraintCount();
        std::vector<int> stage(static_cast<std::size_t>(rows), -1);
        std::vector<bool> onlyH(static_cast<std::size_t>(rows), true), spans(static_cast<std::size_t>(rows), false);
        std::vector<double> coefficient(static_cast<std::size_t>(rows), std::numeric_limits<double>::quiet_NaN());
        std::vector<bool> equalCoefficients(static_cast<std::size_t>(rows), true);
        for (std::size_t e = 0; e < structure_.size(); ++e) {
            const auto r = static_cast<std::size_t>(structure_[e].row);
            if (skip(structure_[e].row)) continue;
            const int col = structure_[e].col, k = stageOf(col);
            if (stage[r] >= 0 && stage[r] != k) spans[r] = true;
            stage[r] = k;
            const bool isH = k < n && col - s.stageOffset(k) == 3 * d;
            onlyH[r] = onlyH[r] && isH;
            const double a = jac[static_cast<Eigen::Index>(e)];
            if (std::isnan(coefficient[r])) coefficient[r] = a;
            else if (a != coefficient[r]) equalCoefficients[r] = false;
        }
        sumRowOf_.assign(static_cast<std::size_t>(rows), false);
        for (int r = 0; r < rows; ++r) {
            const auto ri = static_cast<std::size_t>(r);
            if (!spans[ri]) continue;
            if (!onlyH[ri] || !equalCoefficients[ri]) { stagewise_ = nullptr; return; }
            sumRowOf_[ri] = true;
            sumRows_.emplace_back(r, coefficient[ri]);
        }
        if (p_.hasHessian())
            for (const JacobianEntry& e : p_.hessianStructure())
                if (stageOf(e.row) != stageOf(e.col)) { stagewise_ = nullptr; return; }
        // The stage expansion walks the Jacobian row by row: entries must come in row order.
        rowStart_.assign(static_cast<std::size_t>(rows) + 1, 0);
        for (std::size_t e = 0; e < structure_.size(); ++e) {
            if (e > 0 && structure_[e].row < structure_[e - 1].row) { stagewise_ = nullptr; return; }
            ++rowStart_[static_cast<std::size_t>(structure_[e].row) + 1];
        }
        for (std::size_t r = 1; r < rowStart_.size(); ++r) rowStart_[r] += rowStart_[r - 1];
    }

    /// The scaled objective f plus the penalty and multiplier terms of L_A at z with rows g, summed
    /// in one fixed order: the scaled rows (coef, when given, receives d L_A / d g), then the bounds
    /// not kept by projection (their gradient added to grad, when given).
    double withPenalty(double f, const Eigen::VectorXd& z, const Eigen::VectorXd& g, double rho, Eigen::VectorXd* coef,
                       Eigen::VectorXd* grad) const
    {
        // A row the model cannot evaluate (NaN: beyond the PKM's reach, where the decoupled states
        // can land) makes the merit NaN, which every line search rejects. It must not vanish:
        // inequality()'s max(0, NaN) is 0, and the AL accepted such iterates, then reported the
        // problem "likely infeasible" (the option matrix found it: seed001-passage N = 10, L-BFGS).
        if (!std::isfinite(f) || !g.allFinite()) return std::numeric_limits<double>::quiet_NaN();
        double la = f;
        for (Eigen::Index i = 0; i < g.size(); ++i) {
            if (skip(i)) continue;
            const double s = rowScale_[i];
            double c = 0.0;
            if (isEquality(i)) {
                const double r = s * (g[i] - gl_[i]);
                la += lambda_[i] * r + 0.5 * rho * r * r;
                c = s * (lambda_[i] + rho * r);
            } else {
                if (std::isfinite(gu_[i])) la += inequality(lambda_[i], s * (g[i] - gu_[i]), rho, c, s);
                if (std::isfinite(gl_[i])) la += inequality(lambdaLow_[i], s * (gl_[i] - g[i]), rho, c, -s);
            }
            if (coef) (*coef)[i] = c;
        }
        for (Eigen::Index j = 0; j < z.size(); ++j) {
            if (isProjected(j)) continue;
            double c = 0.0;
            if (std::isfinite(zu_[j])) la += inequality(boundUp_[j], z[j] - zu_[j], rho, c, 1.0);
            if (std::isfinite(zl_[j])) la += inequality(boundLow_[j], zl_[j] - z[j], rho, c, -1.0);
            if (grad) (*grad)[j] += c;
        }
        return la;
    }

    /// 1/(2 rho) (max(0, nu + rho d)^2 - nu^2); adds its derivative wrt the row's value to coef.
    static double inequality(double nu, double d, double rho, double& coef, double sign)
    {
        const double t = std::max(0.0, nu + rho * d);
        coef += sign * t;
        return (t * t - nu * nu) / (2.0 * rho);
    }

    const NlpProblem& p_;
    const DecoupledNlp* decoupled_;
    const StagewiseNlp* stagewise_ = nullptr;
    std::vector<bool> sumRowOf_;
    std::vector<std::pair<int, double>> sumRows_;  ///< (row, a): the row is a sum h_k + constant
    std::vector<int> rowStart_;                    ///< Jacobian entries of row r: [rowStart_[r], rowStart_[r + 1])
    Eigen::VectorXd hessianValues_;
    const std::vector<JacobianEntry>& structure_;
    std::vector<bool> implicit_, projected_;
    Eigen::VectorXd z_, gz_;
    Eigen::VectorXd trialZ_, trialG_;  ///< meritOnly's point and rows (the memo's stay untouched)
    Eigen::VectorXd zl_, zu_, gl_, gu_, rowScale_;
    double fScale_ = 1.0;
    Eigen::VectorXd lambda_, lambdaLow_, boundUp_, boundLow_;
    Eigen::VectorXd g_, jac_, coef_;  ///< rows, Jacobian and d L_A / d g at the last evaluated z
    // The last merit evaluation (valueFull), kept while g_, jac_, coef_ and the multipliers are its.
    bool memoValid_ = false;
    Eigen::VectorXd memoZ_, memoGrad_;
    double memoRho_ = 0.0, memoValue_ = 0.0;
};


}  // namespace variplan
