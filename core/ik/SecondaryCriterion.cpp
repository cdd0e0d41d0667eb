#include "ik/SecondaryCriterion.h"

#include "dynamics/SerialArmDynamics.h"
#include "model/Kinematics.h"

#include <Eigen/LU>
#include <cmath>
#include <stdexcept>

namespace variplan {

std::string toString(SecondaryCriterion c)
{
    switch (c) {
    case SecondaryCriterion::None: return "none";
    case SecondaryCriterion::JointCentre: return "joint-centre";
    case SecondaryCriterion::Manipulability: return "manipulability";
    case SecondaryCriterion::PotentialEnergy: return "potential-energy";
    }
    return "none";
}

SecondaryCriterion secondaryCriterionFromString(const std::string& name)
{
    for (auto c : {SecondaryCriterion::None, SecondaryCriterion::JointCentre,
                   SecondaryCriterion::Manipulability, SecondaryCriterion::PotentialEnergy})
        if (toString(c) == name) return c;
    throw std::invalid_argument("unknown secondary criterion '" + name +
                                "' (none, joint-centre, manipulability, potential-energy)");
}


double criterionValue(SecondaryCriterion c, const SerialArm& arm, const Eigen::VectorXd& q)
{
    switch (c) {
    case SecondaryCriterion::None: return 0.0;
    case SecondaryCriterion::JointCentre: {
        double g = 0.0;
        for (int i = 0; i < arm.dof(); ++i) {
            const auto& l = arm.links[i];
            const double d = (q[i] - 0.5 * (l.jointMin + l.jointMax)) / (0.5 * (l.jointMax - l.jointMin));
            g += 0.5 * d * d;
        }
        return g;
    }
    case SecondaryCriterion::Manipulability: return -manipulability(arm, q);
    case SecondaryCriterion::PotentialEnergy: return serialPotentialEnergy(arm, q);
    }
    return 0.0;
}

void criterionGradient(SecondaryCriterion c, const SerialArm& arm, const Eigen::VectorXd& q,
                       Eigen::VectorXd& gradient)
{
    const int n = arm.dof();
    gradient.setZero(n);
    switch (c) {
    case SecondaryCriterion::None: return;
    case SecondaryCriterion::JointCentre:
        for (int i = 0; i < n; ++i) {
            const auto& l = arm.links[i];
            const double half = 0.5 * (l.jointMax - l.jointMin);
            gradient[i] = (q[i] - 0.5 * (l.jointMin + l.jointMax)) / (half * half);
        }
        return;
    case SecondaryCriterion::Manipulability: {
        // w = sqrt(det(J J^T)); dw/dq_j = w/2 tr((J J^T)^-1 d(J J^T)/dq_j). In the plane,
        // dJ/dq_j column i = -(sum of link vectors beyond max(i, j)), no rotation sign change.
        Jacobian2 j;
        forwardKinematics(arm, q, j);
        const Eigen::Matrix2d a = j * j.transpose();
        const double det = a.determinant();
        if (!(det > 0.0)) return;  // singular: no finite gradient, leave zero
        const double w = std::sqrt(det);
        const Eigen::Matrix2d aInv = a.inverse();
        // Link vectors r_k and suffix sums S_k = sum_{m >= k} r_m.
        Eigen::Matrix<double, 2, Eigen::Dynamic> suffix(2, n);
        double phi = 0.0;
        for (int k = 0; k < n; ++k) {
            phi += q[k];
            suffix.col(k) = arm.links[k].length * Eigen::Vector2d(std::cos(phi), std::sin(phi));
        }
        for (int k = n - 2; k >= 0; --k) suffix.col(k) += suffix.col(k + 1);
        Jacobian2 dj(2, n);
        for (int jj = 0; jj < n; ++jj) {
            // J col i = R90 S_i; d S_i / dq_j = R90 S_max(i,j); so dJ col i = R90 R90 S = -S_max(i,j).
            for (int i = 0; i < n; ++i) dj.col(i) = -suffix.col(std::max(i, jj));
            const Eigen::Matrix2d da = dj * j.transpose() + j * dj.transpose();
            gradient[jj] = -0.5 * w * (aInv * da).trace();  // g = -w
        }
        return;
    }
    case SecondaryCriterion::PotentialEnergy: {
        // dU/dq_j = g sum over links i >= j of m_i d y_com,i / dq_j, with d sin(phi_k)/dq_j = cos(phi_k) for k >= j.
        Eigen::VectorXd cosPhi(n);
        double phi = 0.0;
        for (int k = 0; k < n; ++k) { phi += q[k]; cosPhi[k] = std::cos(phi); }
        for (int jj = 0; jj < n; ++jj) {
            double d = 0.0;
            for (int i = jj; i < n; ++i) {
                const auto& l = arm.links[i];
                // y_com,i = sum_{k<i} l_k sin phi_k + c_i sin phi_i
                double dy = l.comDistance * cosPhi[i];
                for (int k = jj; k < i; ++k) dy += arm.links[k].length * cosPhi[k];
                d += l.mass * dy;
            }
            double dyTip = 0.0;
            for (int k = jj; k < n; ++k) dyTip += arm.links[k].length * cosPhi[k];
            d += arm.payloadMass * dyTip;
            gradient[jj] = arm.gravity * d;
        }
        return;
    }
    }
}

}  // namespace variplan
