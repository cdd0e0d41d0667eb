#pragma once
// L-BFGS's initial inverse Hessian from a Newton matrix of the merit function, restricted to the
// variables that are free (not held at a bound) at the current iterate: r_F = H_FF^-1 q_F.
// (Zeroing the frozen entries of H^-1 q instead spoils the step whenever a frozen sampling
// period is coupled to the free accelerations, which on Khoukhi et al. (2005) is always.)
// Dense (the Newton matrix S^T H S on the controls of a decoupled problem): made positive
// definite by flipping negative and flooring tiny eigenvalues (modified Newton; a diagonal shift
// large enough would swamp the weakly curved directions, the v_k of short intervals).
// Sparse (all variables, banded: linear in N): shifted by mu I until the LDL^T pivots are
// positive.

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/SparseCholesky>
#include <vector>

namespace variplan {

class NewtonPreconditioner {
public:
    /// Takes a symmetric sparse matrix (both triangles stored). False when no shift made it definite.
    bool setSparse(const Eigen::SparseMatrix<double>& h);
    /// Takes a symmetric dense matrix and keeps its (modified) inverse. False on a failed
    /// eigen-decomposition or a zero matrix.
    bool setDense(const Eigen::MatrixXd& h);
    /// r = H_FF^-1 q on the free variables, 0 on the others; false when the factorisation failed.
    bool apply(const Eigen::VectorXd& q, const std::vector<bool>& free, Eigen::VectorXd& r);

private:
    bool refactor(const std::vector<bool>& free);

    bool dense_ = false;
    Eigen::MatrixXd denseInverse_;
    Eigen::SparseMatrix<double> sparseMatrix_;
    double shift_ = 0.0;
    std::vector<bool> factoredFree_;
    bool factored_ = false;
    std::vector<Eigen::Index> freeIndex_;
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> sparseFactor_;
};

}  // namespace variplan
