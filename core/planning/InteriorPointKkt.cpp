#include "planning/InteriorPointKkt.h"

#include "planning/KktEliminationOrder.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace variplan {

namespace {
using Triplet = Eigen::Triplet<double>;

/// Index of entry (row, col) in a compressed column-major matrix's value array.
int slotOf(const Eigen::SparseMatrix<double>& m, int row, int col)
{
    const int* inner = m.innerIndexPtr();
    const int begin = m.outerIndexPtr()[col], end = m.outerIndexPtr()[col + 1];
    const int* at = std::lower_bound(inner + begin, inner + end, row);
    return static_cast<int>(at - inner);
}
}  // namespace

InteriorPointKkt::InteriorPointKkt(int ny, int m, std::vector<JacobianEntry> jacobian, std::vector<JacobianEntry> hessian,
                                   Eigen::VectorXd lower, Eigen::VectorXd upper)
    : ny_(ny), m_(m), jacobian_(std::move(jacobian)), hessian_(std::move(hessian)), lower_(std::move(lower)),
      upper_(std::move(upper))
{
    hasLower_.resize(static_cast<size_t>(ny_));
    hasUpper_.resize(static_cast<size_t>(ny_));
    for (int i = 0; i < ny_; ++i) {
        hasLower_[static_cast<size_t>(i)] = std::isfinite(lower_[i]);
        hasUpper_[static_cast<size_t>(i)] = std::isfinite(upper_[i]);
    }
}

void InteriorPointKkt::analyse(const Eigen::VectorXd& hess)
{
    computeEliminationOrder(hess);
    // The pattern, in elimination order: every diagonal entry (the shifts live there), the Hessian,
    // the Jacobian. Values are filled per factorisation through the slots.
    const int size = ny_ + m_;
    const auto at = [this](int i) { return position_[static_cast<size_t>(i)]; };
    // The upper triangle, column by column: what the up-looking LDL^T reads row by row (each column
    // k of the upper triangle is row k of the lower), with no copy (Eigen's, before FixedPatternLdlt,
    // copied a lower-stored matrix at every factorisation: 5 % of a plan on the PKM).
    const auto upperEntry = [&](int a, int b) { return std::pair{std::min(at(a), at(b)), std::max(at(a), at(b))}; };
    std::vector<Triplet> t;
    t.reserve(static_cast<size_t>(size) + hessian_.size() + jacobian_.size());
    for (int i = 0; i < size; ++i) t.emplace_back(i, i, 1.0);
    for (const JacobianEntry& e : hessian_) {
        const auto [r, c] = upperEntry(e.row, e.col);
        t.emplace_back(r, c, 1.0);
    }
    for (const JacobianEntry& e : jacobian_) {
        const auto [r, c] = upperEntry(ny_ + e.row, e.col);
        t.emplace_back(r, c, 1.0);
    }
    matrix_.resize(size, size);
    matrix_.setFromTriplets(t.begin(), t.end());
    matrix_.makeCompressed();
    diagonalSlot_.resize(static_cast<size_t>(size));
    for (int i = 0; i < size; ++i) diagonalSlot_[static_cast<size_t>(i)] = slotOf(matrix_, at(i), at(i));
    hessianSlot_.clear();
    for (const JacobianEntry& e : hessian_) {
        const auto [r, c] = upperEntry(e.row, e.col);
        hessianSlot_.push_back(slotOf(matrix_, r, c));
    }
    jacobianSlot_.clear();
    for (const JacobianEntry& e : jacobian_) {
        const auto [r, c] = upperEntry(ny_ + e.row, e.col);
        jacobianSlot_.push_back(slotOf(matrix_, r, c));
    }
    ldlt_.analyse(matrix_);
    analysed_ = true;
}

void InteriorPointKkt::computeEliminationOrder(const Eigen::VectorXd& hess)
{
    std::vector<bool> ownDiagonal(static_cast<size_t>(ny_), false);
    for (int i = 0; i < ny_; ++i) ownDiagonal[static_cast<size_t>(i)] = hasLower(i) || hasUpper(i);
    for (size_t k = 0; k < hessian_.size(); ++k)
        if (hessian_[k].row == hessian_[k].col && hess[static_cast<Eigen::Index>(k)] != 0.0)
            ownDiagonal[static_cast<size_t>(hessian_[k].row)] = true;
    std::vector<bool> jacobianNonzero(jacobian_.size());
    for (size_t e = 0; e < jacobian_.size(); ++e) jacobianNonzero[e] = jac_[static_cast<Eigen::Index>(e)] != 0.0;
    position_ = kktEliminationOrder(ny_, m_, jacobian_, hessian_, ownDiagonal, jacobianNonzero);
}

InteriorPointKkt::Outcome InteriorPointKkt::factoriseWith(const InteriorPointIterate& it, double dw, double dc)
{
    double* values = matrix_.valuePtr();
    std::fill(values, values + matrix_.nonZeros(), 0.0);
    for (size_t e = 0; e < hessianSlot_.size(); ++e) values[hessianSlot_[e]] += hess_[static_cast<Eigen::Index>(e)];
    for (size_t e = 0; e < jacobianSlot_.size(); ++e) values[jacobianSlot_[e]] += jac_[static_cast<Eigen::Index>(e)];
    for (int i = 0; i < ny_; ++i) {
        double sigma = dw;
        if (hasLower(i)) sigma += it.zL[i] / (it.y[i] - lower_[i]);
        if (hasUpper(i)) sigma += it.zU[i] / (upper_[i] - it.y[i]);
        values[diagonalSlot_[static_cast<size_t>(i)]] += sigma;
    }
    for (int j = 0; j < m_; ++j) values[diagonalSlot_[static_cast<size_t>(ny_ + j)]] -= dc;
    if (!ldlt_.factorise(matrix_)) return Outcome::Singular;
    // Sylvester's law: D's signs are the matrix's inertia. A pivot that is zero or too small to trust
    // counts as singular: the dual shift comes in, then the primal one grows (measured: a threshold of
    // 1e-30 instead of 1e-20 left the arm at N = 100 wandering for 3000 iterations). Once the dual
    // shift is in, a pivot of its size is the shift doing its work, not a zero: the test against the
    // largest pivot (an active bound's barrier term, 1e13 and more) called those -dc pivots zero, and
    // no primal shift could mend that (seed001-line, leg-vertical type 2, N >= 30: every shift up
    // to 1e40 refused with the inertia right).
    const Eigen::VectorXd& d = ldlt_.pivots();
    const double scale = std::max(1.0, d.cwiseAbs().maxCoeff());
    // The floor dc / 2 holds for every pivot, a variable's too (no pivot under ~1e-9 mu^(1/4) is
    // trusted); kept for the rows alone, the restoration of pkm-line with a 40 kg end effector broke
    // down on a variable's pivot instead of ending at its local minimum of the violation (measured).
    const double zero = dc > 0.0 ? std::min(1e-20 * scale, 0.5 * dc) : 1e-20 * scale;
    int positive = 0, negative = 0;
    for (Eigen::Index i = 0; i < d.size(); ++i) {
        if (!std::isfinite(d[i]) || std::abs(d[i]) <= zero) return Outcome::Singular;
        (d[i] > 0 ? positive : negative)++;
    }
    return positive == ny_ && negative == m_ ? Outcome::Factorised : Outcome::WrongInertia;
}

bool InteriorPointKkt::factorise(const InteriorPointIterate& it, const Eigen::VectorXd& jac, const Eigen::VectorXd& hess, double mu)
{
    jac_ = jac;
    hess_ = hess;
    if (!analysed_) analyse(hess);
    // Wächter & Biegler (2006), Algorithm IC: try no shift; else start from a third of the last one
    // (or 1e-4) and grow it 8-fold (100-fold the first time) until the inertia is right. A zero pivot
    // (dependent rows, or a row met before the variables that would make its pivot nonzero) brings in
    // the dual shift dc = 1e-8 mu^(1/4) for the rest of this factorisation; solve() refines its effect
    // away against the unshifted system.
    // Once a problem has needed dc, it starts with it (the rows that made a pivot zero stay).
    dc_ = needsDualShift_ ? 1e-8 * std::pow(mu, 0.25) : 0.0;
    const auto attempt = [&](double dw) {
        Outcome o = factoriseWith(it, dw, dc_);
        if (o == Outcome::Singular && dc_ == 0.0) {
            needsDualShift_ = true;
            dc_ = 1e-8 * std::pow(mu, 0.25);
            o = factoriseWith(it, dw, dc_);
        }
        return o == Outcome::Factorised;
    };
    if (attempt(0.0)) {
        dw_ = 0.0;
        return true;
    }
    double dw = dwLast_ == 0.0 ? 1e-4 : std::max(1e-20, dwLast_ / 3.0);
    const double growth = dwLast_ == 0.0 ? 100.0 : 8.0;
    for (; dw <= 1e40; dw *= growth)
        if (attempt(dw)) {
            dw_ = dwLast_ = dw;
            return true;
        }
    return false;
}

Eigen::VectorXd InteriorPointKkt::transposeTimes(const Eigen::VectorXd& v) const
{
    Eigen::VectorXd out = Eigen::VectorXd::Zero(ny_);
    for (size_t e = 0; e < jacobian_.size(); ++e) out[jacobian_[e].col] += jac_[static_cast<Eigen::Index>(e)] * v[jacobian_[e].row];
    return out;
}

Eigen::VectorXd InteriorPointKkt::times(const Eigen::VectorXd& dy) const
{
    Eigen::VectorXd out = Eigen::VectorXd::Zero(m_);
    for (size_t e = 0; e < jacobian_.size(); ++e) out[jacobian_[e].row] += jac_[static_cast<Eigen::Index>(e)] * dy[jacobian_[e].col];
    return out;
}

Eigen::VectorXd InteriorPointKkt::barrierGradient(const InteriorPointIterate& it, double mu, const Eigen::VectorXd& gradient) const
{
    Eigen::VectorXd r = gradient + transposeTimes(it.lambda);
    for (int i = 0; i < ny_; ++i) {
        if (hasLower(i)) r[i] -= mu / (it.y[i] - lower_[i]);
        if (hasUpper(i)) r[i] += mu / (upper_[i] - it.y[i]);
        // The damping of a variable bounded on one side only (Wächter & Biegler, section 3.7), as in
        // the barrier function the line search measures.
        if (hasLower(i) && !hasUpper(i)) r[i] += kBarrierDamping * mu;
        if (hasUpper(i) && !hasLower(i)) r[i] -= kBarrierDamping * mu;
    }
    return r;
}

Eigen::VectorXd InteriorPointKkt::toEliminationOrder(const Eigen::VectorXd& primal, const Eigen::VectorXd& dual) const
{
    Eigen::VectorXd x(ny_ + m_);
    for (int i = 0; i < ny_; ++i) x[position_[static_cast<size_t>(i)]] = primal[i];
    for (int j = 0; j < m_; ++j) x[position_[static_cast<size_t>(ny_ + j)]] = dual[j];
    return x;
}

void InteriorPointKkt::fromEliminationOrder(const Eigen::VectorXd& x, Eigen::VectorXd& primal, Eigen::VectorXd& dual) const
{
    primal.resize(ny_);
    dual.resize(m_);
    for (int i = 0; i < ny_; ++i) primal[i] = x[position_[static_cast<size_t>(i)]];
    for (int j = 0; j < m_; ++j) dual[j] = x[position_[static_cast<size_t>(ny_ + j)]];
}

void InteriorPointKkt::solve(const Eigen::VectorXd& rhsPrimal, const Eigen::VectorXd& rhsDual, Eigen::VectorXd& dy,
                             Eigen::VectorXd& dLambda) const
{
    const Eigen::VectorXd rhs = toEliminationOrder(rhsPrimal, rhsDual);
    Eigen::VectorXd x = rhs;
    ldlt_.solveInPlace(x);
    // Iterative refinement against the matrix without the dual shift: the residual of the system the
    // step must solve, corrected through the shifted factors (converges since the shift is tiny).
    const double rhsNorm = std::max(1.0, rhs.lpNorm<Eigen::Infinity>());
    for (int pass = 0; pass < 5; ++pass) {
        Eigen::VectorXd residual = rhs - matrix_.selfadjointView<Eigen::Upper>() * x;
        // The matrix holds -dc on the dual diagonal: take it back out.
        for (int j = 0; j < m_; ++j) {
            const int at = position_[static_cast<size_t>(ny_ + j)];
            residual[at] -= dc_ * x[at];
        }
        if (residual.lpNorm<Eigen::Infinity>() <= 1e-14 * rhsNorm) break;
        ldlt_.solveInPlace(residual);
        x += residual;
    }
    fromEliminationOrder(x, dy, dLambda);
}

void InteriorPointKkt::boundSteps(const InteriorPointIterate& it, const Eigen::VectorXd& rzL, const Eigen::VectorXd& rzU,
                                  InteriorPointStep& s) const
{
    // From the complementarity rows zL dy + sL dzL = rzL and -zU dy + sU dzU = rzU.
    s.dzL = Eigen::VectorXd::Zero(ny_);
    s.dzU = Eigen::VectorXd::Zero(ny_);
    for (int i = 0; i < ny_; ++i) {
        if (hasLower(i)) s.dzL[i] = (rzL[i] - it.zL[i] * s.dy[i]) / (it.y[i] - lower_[i]);
        if (hasUpper(i)) s.dzU[i] = (rzU[i] + it.zU[i] * s.dy[i]) / (upper_[i] - it.y[i]);
    }
}

InteriorPointStep InteriorPointKkt::step(const InteriorPointIterate& it, double mu, const Eigen::VectorXd& gradient,
                                         const Eigen::VectorXd& constraints) const
{
    // The full primal-dual system (Wächter & Biegler eq. 11) and its right-hand side:
    //   (W + dw) dy + A^T dl - dzL + dzU = ry,  A dy = rl,  zL dy + sL dzL = rzL,  -zU dy + sU dzU = rzU,
    // solved through the condensed one (dz eliminated), then refined against the full system: the
    // condensation divides by slacks that near an active bound are tiny, and the refinement recovers
    // the digits that loses (Ipopt refines the same way).
    Eigen::VectorXd ry = -(gradient + transposeTimes(it.lambda));
    Eigen::VectorXd rzL = Eigen::VectorXd::Zero(ny_), rzU = Eigen::VectorXd::Zero(ny_), sigma = Eigen::VectorXd::Zero(ny_);
    for (int i = 0; i < ny_; ++i) {
        const bool lo = hasLower(i), up = hasUpper(i);
        if (lo) {
            const double sl = it.y[i] - lower_[i];
            ry[i] += it.zL[i];
            rzL[i] = mu - sl * it.zL[i];
            sigma[i] += it.zL[i] / sl;
        }
        if (up) {
            const double su = upper_[i] - it.y[i];
            ry[i] -= it.zU[i];
            rzU[i] = mu - su * it.zU[i];
            sigma[i] += it.zU[i] / su;
        }
        if (lo && !up) ry[i] -= kBarrierDamping * mu;
        if (up && !lo) ry[i] += kBarrierDamping * mu;
    }
    const Eigen::VectorXd rl = -constraints;
    const auto condensedPrimal = [&](const Eigen::VectorXd& ryv, const Eigen::VectorXd& rzLv, const Eigen::VectorXd& rzUv) {
        Eigen::VectorXd r = ryv;
        for (int i = 0; i < ny_; ++i) {
            if (hasLower(i)) r[i] += rzLv[i] / (it.y[i] - lower_[i]);
            if (hasUpper(i)) r[i] -= rzUv[i] / (upper_[i] - it.y[i]);
        }
        return r;
    };
    InteriorPointStep s;
    solve(condensedPrimal(ry, rzL, rzU), rl, s.dy, s.dLambda);
    boundSteps(it, rzL, rzU, s);

    const double scale = std::max({1.0, ry.lpNorm<Eigen::Infinity>(), rl.lpNorm<Eigen::Infinity>(),
                                   rzL.lpNorm<Eigen::Infinity>(), rzU.lpNorm<Eigen::Infinity>()});
    double previous = std::numeric_limits<double>::infinity();
    for (int pass = 0; pass < 10; ++pass) {
        // Residuals of the full system at the step, with the matrix-vector products taken from the
        // condensed matrix (its primal block is W + Sigma + dw, its dual block -dc).
        Eigen::VectorXd top, bottom;
        multiply(s.dy, s.dLambda, top, bottom);
        const Eigen::VectorXd eY = ry - (top - sigma.cwiseProduct(s.dy)) + s.dzL - s.dzU;
        const Eigen::VectorXd eL = rl - (bottom + dc_ * s.dLambda);
        Eigen::VectorXd eZL = Eigen::VectorXd::Zero(ny_), eZU = Eigen::VectorXd::Zero(ny_);
        for (int i = 0; i < ny_; ++i) {
            if (hasLower(i)) eZL[i] = rzL[i] - (it.zL[i] * s.dy[i] + (it.y[i] - lower_[i]) * s.dzL[i]);
            if (hasUpper(i)) eZU[i] = rzU[i] - (-it.zU[i] * s.dy[i] + (upper_[i] - it.y[i]) * s.dzU[i]);
        }
        const double error = std::max({eY.lpNorm<Eigen::Infinity>(), eL.lpNorm<Eigen::Infinity>(), eZL.lpNorm<Eigen::Infinity>(),
                                       eZU.lpNorm<Eigen::Infinity>()});
        // Done when the residual is at rounding level, or stops shrinking (the rounding of the
        // products themselves).
        if (error <= 1e-15 * scale || error > 0.5 * previous) break;
        previous = error;
        InteriorPointStep correction;
        solve(condensedPrimal(eY, eZL, eZU), eL, correction.dy, correction.dLambda);
        boundSteps(it, eZL, eZU, correction);
        s.dy += correction.dy;
        s.dLambda += correction.dLambda;
        s.dzL += correction.dzL;
        s.dzU += correction.dzU;
    }
    return s;
}

void InteriorPointKkt::multiply(const Eigen::VectorXd& dy, const Eigen::VectorXd& dLambda, Eigen::VectorXd& top,
                                Eigen::VectorXd& bottom) const
{
    fromEliminationOrder(matrix_.selfadjointView<Eigen::Upper>() * toEliminationOrder(dy, dLambda), top, bottom);
}

}  // namespace variplan
