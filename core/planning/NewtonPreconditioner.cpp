#include "planning/NewtonPreconditioner.h"

#include <Eigen/Eigenvalues>
#include <Eigen/SparseCore>
#include <cmath>

namespace variplan {

namespace {
/// The shifts tried in turn for a sparse matrix, relative to its largest diagonal entry.
constexpr double kRelativeShifts[] = {0.0, 1e-10, 1e-8, 1e-6, 1e-4, 1e-2};
/// Eigenvalues below this fraction of the largest are raised to it.
constexpr double kEigenvalueFloor = 1e-10;
}  // namespace

bool NewtonPreconditioner::setSparse(const Eigen::SparseMatrix<double>& h)
{
    dense_ = false;
    sparseMatrix_ = h;
    factored_ = false;
    shift_ = 0.0;
    const std::vector<bool> allFree(static_cast<std::size_t>(h.rows()), true);
    const double scale = std::max(1e-300, h.diagonal().cwiseAbs().maxCoeff());
    for (double rel : kRelativeShifts) {  // pick the shift once, on the whole matrix
        shift_ = rel * scale;
        if (refactor(allFree)) return true;
    }
    return false;
}

bool NewtonPreconditioner::setDense(const Eigen::MatrixXd& h)
{
    dense_ = true;
    factored_ = false;
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(0.5 * (h + h.transpose()));
    if (eig.info() != Eigen::Success) return false;
    const double largest = eig.eigenvalues().cwiseAbs().maxCoeff();
    if (!(largest > 0) || !std::isfinite(largest)) return false;
    const Eigen::VectorXd inverse = eig.eigenvalues().unaryExpr(
        [&](double l) { return 1.0 / std::max(std::abs(l), kEigenvalueFloor * largest); });
    denseInverse_ = eig.eigenvectors() * inverse.asDiagonal() * eig.eigenvectors().transpose();
    factored_ = true;
    return true;
}

bool NewtonPreconditioner::refactor(const std::vector<bool>& free)
{
    factoredFree_ = free;
    freeIndex_.clear();
    for (std::size_t i = 0; i < free.size(); ++i)
        if (free[i]) freeIndex_.push_back(static_cast<Eigen::Index>(i));
    // Frozen rows and columns become the identity's, so the pattern (and its analysis) is kept.
    std::vector<Eigen::Triplet<double>> t;
    for (int k = 0; k < sparseMatrix_.outerSize(); ++k)
        for (Eigen::SparseMatrix<double>::InnerIterator it(sparseMatrix_, k); it; ++it)
            if (free[static_cast<std::size_t>(it.row())] && free[static_cast<std::size_t>(it.col())])
                t.emplace_back(it.row(), it.col(), it.value());
    for (Eigen::Index i = 0; i < sparseMatrix_.rows(); ++i)
        t.emplace_back(i, i, free[static_cast<std::size_t>(i)] ? shift_ : 1.0);
    Eigen::SparseMatrix<double> m(sparseMatrix_.rows(), sparseMatrix_.cols());
    m.setFromTriplets(t.begin(), t.end());
    sparseFactor_.compute(m);
    // LDL^T also succeeds on indefinite matrices: positive pivots make it a Cholesky factorisation.
    factored_ = sparseFactor_.info() == Eigen::Success && (sparseFactor_.vectorD().array() > 0.0).all() &&
                sparseFactor_.vectorD().allFinite();
    return factored_;
}

bool NewtonPreconditioner::apply(const Eigen::VectorXd& q, const std::vector<bool>& free, Eigen::VectorXd& r)
{
    if (dense_) {
        if (!factored_) return false;
        // H_FF^-1 q_F from the whole inverse B = H^-1 and its held part A (bordered system):
        //   r = B q - B_:A (B_AA)^-1 (B q)_A,  then r_A = 0 exactly.
        std::vector<Eigen::Index> held;
        for (std::size_t i = 0; i < free.size(); ++i)
            if (!free[i]) held.push_back(static_cast<Eigen::Index>(i));
        Eigen::VectorXd qf = q;
        for (Eigen::Index i : held) qf[i] = 0.0;
        r = denseInverse_ * qf;
        if (!held.empty()) {
            const auto na = static_cast<Eigen::Index>(held.size());
            Eigen::MatrixXd baa(na, na), bxa(q.size(), na);
            Eigen::VectorXd ra(na);
            for (Eigen::Index a = 0; a < na; ++a) {
                bxa.col(a) = denseInverse_.col(held[static_cast<std::size_t>(a)]);
                ra[a] = r[held[static_cast<std::size_t>(a)]];
                for (Eigen::Index b = 0; b < na; ++b)
                    baa(a, b) = denseInverse_(held[static_cast<std::size_t>(a)], held[static_cast<std::size_t>(b)]);
            }
            const Eigen::LLT<Eigen::MatrixXd> llt(baa);
            if (llt.info() != Eigen::Success) return false;
            r -= bxa * llt.solve(ra);
            for (Eigen::Index i : held) r[i] = 0.0;
        }
        return r.allFinite();
    }
    if (free != factoredFree_ && !refactor(free)) return false;
    if (!factored_) return false;
    Eigen::VectorXd qf = q;
    for (Eigen::Index i = 0; i < q.size(); ++i)
        if (!free[static_cast<std::size_t>(i)]) qf[i] = 0.0;
    r = sparseFactor_.solve(qf);
    return true;
}

}  // namespace variplan
