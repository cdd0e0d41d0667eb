#include "planning/SmoothJointPath.h"

#include "model/Kinematics.h"

#include <Eigen/Cholesky>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <stdexcept>
#include <vector>

namespace variplan {

SmoothedJointPath smoothJointPathOnPath(const SerialArm& arm, const Path& path, const Eigen::MatrixXd& joints, double lambda)
{
    const Eigen::Index n = joints.cols(), dof = joints.rows();
    if (static_cast<std::size_t>(n) != path.size() || dof != arm.dof())
        throw std::invalid_argument("the joint path and the path differ in size");
    if (!(lambda >= 0)) throw std::invalid_argument("the smoothing weight must be >= 0");
    SmoothedJointPath out;
    out.joints = joints;
    if (lambda > 0 && n >= 4) {
        // (I + lambda D^T D) z = q, D the third-difference operator: symmetric positive definite,
        // seven diagonals.
        std::vector<Eigen::Triplet<double>> d;
        const double c[4] = {-1.0, 3.0, -3.0, 1.0};
        for (Eigen::Index r = 0; r + 3 < n; ++r)
            for (int k = 0; k < 4; ++k) d.emplace_back(static_cast<int>(r), static_cast<int>(r + k), c[k]);
        Eigen::SparseMatrix<double> D(n - 3, n), I(n, n);
        D.setFromTriplets(d.begin(), d.end());
        I.setIdentity();
        const Eigen::SparseMatrix<double> A = I + lambda * Eigen::SparseMatrix<double>(D.transpose() * D);
        Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(A);
        if (ldlt.info() != Eigen::Success) throw std::invalid_argument("the joint path's smoother could not be factorised");
        out.joints = ldlt.solve(Eigen::MatrixXd(joints.transpose())).transpose();
    }
    Jacobian2 J;
    for (Eigen::Index i = 0; i < n; ++i) {
        Eigen::VectorXd q = out.joints.col(i);
        const Point2& target = path.points[static_cast<std::size_t>(i)];
        double error = 0.0;
        for (int step = 0; step < 8; ++step) {
            const Eigen::Vector2d e = target - forwardKinematics(arm, q, J);
            error = e.norm();
            if (error < 1e-14) break;
            // Minimum-norm step: q += J^T (J J^T)^-1 e (J is 2 x dof, full rank along a solved path).
            q += J.transpose() * (J * J.transpose()).ldlt().solve(e);
        }
        out.joints.col(i) = q;
        out.largestError = std::max(out.largestError, (target - forwardKinematics(arm, q)).norm());
    }
    out.largestChange = (out.joints - joints).cwiseAbs().maxCoeff();
    return out;
}

}  // namespace variplan
