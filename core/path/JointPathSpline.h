#pragma once
// A joint path q(s) through given configurations q_i at path parameters s_i (strictly increasing),
// as the C^2 cubic spline through them, and its first and second derivatives q'(s_i), q''(s_i) at
// those knots: what path-exact timing needs (q-dot = q' s-dot, q-ddot = q' s-ddot + q'' s-dot^2).
// The end slopes are clamped to those of the cubic through the first (last) four knots, so the
// ends are as accurate as the interior (a natural spline would force q'' = 0 there).
// Every joint is interpolated on its own; the configurations are taken as they are, so the IK's
// branch is kept as long as consecutive configurations are close (the caller checks that).

#include <Eigen/Core>

namespace variplan {

struct JointPathSpline {
    Eigen::VectorXd s;             ///< knots, strictly increasing
    Eigen::MatrixXd q;             ///< dof x knots
    Eigen::MatrixXd firstDerivative;   ///< dq/ds at each knot
    Eigen::MatrixXd secondDerivative;  ///< d2q/ds2 at each knot (the right-hand limit; the last knot's left-hand)

    /// Throws std::invalid_argument when there are fewer than two knots, the sizes differ or s does
    /// not increase strictly (naming the knot).
    static JointPathSpline through(const Eigen::VectorXd& s, const Eigen::MatrixXd& q);

    /// q(x), q'(x), q''(x) anywhere in [s_0, s_last] (clamped outside): the spline between the knots.
    void evaluate(double x, Eigen::VectorXd& value, Eigen::VectorXd* first = nullptr, Eigen::VectorXd* second = nullptr) const;
};

}  // namespace variplan
