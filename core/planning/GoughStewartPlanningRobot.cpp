#include "planning/GoughStewartPlanningRobot.h"

#include "dynamics/GoughStewartDynamicsT.h"
#include "dynamics/GoughStewartForceDerivatives.h"
#include "model/GenericLinearSolve.h"
#include "model/TangentScalar.h"

#include <Eigen/LU>
#include <array>
#include <stdexcept>

namespace variplan {

namespace {
using namespace gough_stewart_detail;
using Ad6 = Tangent<6>;

/// The gradient over q of costWeight varpi + lambda^T m(q) (varpi = rel^-2, rel = det A / det A(home),
/// m = the stroke rows and rel), in closed form on a generic scalar: forward AD of it over q is the
/// exact Hessian (the nested AD of the value it replaced cost 79 us a stage, this ~10; the tests
/// keep that as the oracle). Why short: l_i = |d_i| with d_i = p + R a_i - b_i, so dl_i = e_i . dd_i;
/// and d det A = det A tr(A^-1 dA), column i of dA being leg i's (de_i; dr_i x e_i + r_i x de_i),
/// de_i = (I - e_i e_i^T) dd_i / l_i.
template <class S>
Vec6<S> positionGradient(const GoughStewart& h, double homeDet, bool singularityRow, const Vec6<S>& q, double costWeight,
                         const Eigen::VectorXd& lambda)
{
    const Vec3<S> rpy = q.template tail<3>();
    const Mat3<S> R = orientation<S>(rpy, Vec3<S>::Zero()).R;
    const std::array<Mat3<S>, 3> dR = rotationDerivatives<S>(rpy);
    Vec6<S> grad = Vec6<S>::Zero();
    const bool withDet = costWeight != 0.0 || singularityRow;
    Eigen::Matrix<S, 6, 6> A;
    std::array<Eigen::Matrix<S, 6, 6>, 6> dA;  // dA[k]: d A / d q_k
    for (int i = 0; i < 6; ++i) {
        const Vec3<S> a = h.platformPoints[static_cast<std::size_t>(i)].template cast<S>();
        const Vec3<S> r = R * a;
        const Vec3<S> d = q.template head<3>() + r - h.basePoints[static_cast<std::size_t>(i)].template cast<S>();
        const S l = stableSqrt(d.squaredNorm());
        const Vec3<S> e = d / l;
        // dd / dq: the identity for p, dR/dangle a for the angles (so are dr / dq).
        Mat36<S> dd;
        dd.template leftCols<3>().setIdentity();
        for (int k = 0; k < 3; ++k) dd.col(3 + k) = dR[static_cast<std::size_t>(k)] * a;
        grad += dd.transpose() * e * S(lambda[2 * i] - lambda[2 * i + 1]);
        if (!withDet) continue;
        A.template block<3, 1>(0, i) = e;
        A.template block<3, 1>(3, i) = r.cross(e);
        const Mat36<S> de = (dd - e * (e.transpose() * dd)) / l;
        for (int k = 0; k < 6; ++k) {
            const Vec3<S> dek = de.col(k);
            const Vec3<S> drk = k < 3 ? Vec3<S>(Vec3<S>::Zero()) : Vec3<S>(dd.col(k));
            dA[static_cast<std::size_t>(k)].template block<3, 1>(0, i) = dek;
            dA[static_cast<std::size_t>(k)].template block<3, 1>(3, i) = drk.cross(e) + r.cross(dek);
        }
    }
    if (!withDet) return grad;
    const GenericLu<S, 6> lu(A);
    const S rel = lu.determinant() / homeDet;
    Eigen::Matrix<S, 6, 6> inverse;
    for (int j = 0; j < 6; ++j) inverse.col(j) = lu.solve(Vec6<S>(Vec6<double>::Unit(j).template cast<S>()));
    // d rel / d q_k = rel tr(A^-1 dA_k); the value's weight: costWeight d(rel^-2)/d rel + lambda_12.
    S weight(0.0);
    if (costWeight != 0.0) weight += S(-2.0 * costWeight) / (rel * rel * rel);
    if (singularityRow) weight += S(lambda[12]);
    for (int k = 0; k < 6; ++k) grad(k) += weight * rel * inverse.cwiseProduct(dA[static_cast<std::size_t>(k)].transpose()).sum();
    return grad;
}
}  // namespace

GoughStewartPlanningRobot::GoughStewartPlanningRobot(GoughStewart hexapod, double singularityMargin)
    : hexapod_(std::move(hexapod)), singularityMargin_(singularityMargin),
      homeDeterminant_(inverseJacobian(hexapod_, hexapod_.homePose).determinant())
{
    // 0 switches the row off; a negative margin means nothing (the project's validation says the same).
    if (!(singularityMargin_ >= 0.0 && singularityMargin_ < 1.0))
        throw std::invalid_argument("planning.singularity_margin must be in [0, 1) (0: the row is off)");
}

void GoughStewartPlanningRobot::coordinateBounds(Eigen::VectorXd& lo, Eigen::VectorXd& hi) const
{
    lo = hexapod_.poseMin;
    hi = hexapod_.poseMax;
}

void GoughStewartPlanningRobot::forceLimits(Eigen::VectorXd& lo, Eigen::VectorXd& hi) const
{
    lo = hexapod_.forceMin;
    hi = hexapod_.forceMax;
}

Eigen::VectorXd GoughStewartPlanningRobot::forces(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) const
{
    return gough_stewart_detail::legForces<double>(hexapod_, Vector6d(q), Vector6d(qd), Vector6d(qdd));
}

void GoughStewartPlanningRobot::forceDerivatives(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                                 const Eigen::VectorXd* weights, Eigen::VectorXd& tau, Eigen::MatrixXd& jac,
                                                 Eigen::MatrixXd* weightedHessian) const
{
    // Closed-form sweeps (dynamics/GoughStewartForceDerivatives.h); the nested AD of the generic model
    // they replace is the tests' oracle.
    const Vector6d c = weights ? Vector6d(*weights) : Vector6d::Zero();
    GoughStewartForceDerivatives d;  // on the stack: stages are evaluated on several threads
    goughStewartForceDerivatives(hexapod_, Vector6d(q), Vector6d(qd), Vector6d(qdd), weightedHessian && weights ? &c : nullptr, d);
    tau = d.tau;
    jac = d.jacobian;
    if (weightedHessian && weights) *weightedHessian = d.weightedHessian;
}

void GoughStewartPlanningRobot::weightedForceHessian(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                                     const Eigen::VectorXd& weights, Eigen::MatrixXd& hessian) const
{
    hessian = goughStewartWeightedForceHessian(hexapod_, Vector6d(q), Vector6d(qd), Vector6d(qdd), Vector6d(weights));
}

Eigen::VectorXd GoughStewartPlanningRobot::actuatorVelocities(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const
{
    return legLengthJacobian(hexapod_, Vector6d(q)) * Vector6d(qd);
}

Eigen::VectorXd GoughStewartPlanningRobot::marginLowerBounds() const
{
    Eigen::VectorXd lo(marginCount());
    for (int i = 0; i < 6; ++i) {
        lo[2 * i] = hexapod_.legMin;
        lo[2 * i + 1] = -hexapod_.legMax;
    }
    if (singularityMargin_ > 0) lo[12] = singularityMargin_;
    return lo;
}

void GoughStewartPlanningRobot::margins(const Eigen::VectorXd& q, Eigen::VectorXd& values, Eigen::MatrixXd& jac) const
{
    const Vector6d pose(q);
    const Vector6d l = legLengths(hexapod_, pose);
    const Matrix6d dl = legLengthJacobian(hexapod_, pose);
    values.resize(marginCount());
    jac.resize(marginCount(), 6);
    for (int i = 0; i < 6; ++i) {
        values[2 * i] = l[i];
        values[2 * i + 1] = -l[i];
        jac.row(2 * i) = dl.row(i);
        jac.row(2 * i + 1) = -dl.row(i);
    }
    if (singularityMargin_ > 0) {
        gough_stewart_detail::Vec6<Ad6> qa;
        for (int i = 0; i < 6; ++i) qa(i) = Ad6(q[i], 6, i);
        const Ad6 rel = GenericLu<Ad6, 6>(gough_stewart_detail::inverseJacobian<Ad6>(hexapod_, qa)).determinant() / homeDeterminant_;
        values[12] = rel.value();
        jac.row(12) = rel.derivatives().transpose();
    }
}

double GoughStewartPlanningRobot::singularityCost(const Eigen::VectorXd& q, Eigen::VectorXd* gradient) const
{
    gough_stewart_detail::Vec6<Ad6> qa;
    for (int i = 0; i < 6; ++i) qa(i) = Ad6(q[i], 6, i);
    const Ad6 rel = GenericLu<Ad6, 6>(gough_stewart_detail::inverseJacobian<Ad6>(hexapod_, qa)).determinant() / homeDeterminant_;
    const Ad6 cost = 1.0 / (rel * rel);
    if (gradient) *gradient = cost.derivatives();
    return cost.value();
}

Eigen::MatrixXd GoughStewartPlanningRobot::positionHessian(const Eigen::VectorXd& q, double costWeight,
                                                           const Eigen::VectorXd& marginLambda) const
{
    if (costWeight == 0.0 && marginLambda.size() == 0) return Eigen::MatrixXd::Zero(6, 6);
    Eigen::VectorXd lambda = marginLambda;
    if (lambda.size() == 0) lambda = Eigen::VectorXd::Zero(marginCount());
    Vec6<Ad6> qa;
    for (int i = 0; i < 6; ++i) qa(i) = Ad6(q[i], 6, i);
    const Vec6<Ad6> g = positionGradient<Ad6>(hexapod_, homeDeterminant_, singularityMargin_ > 0, qa, costWeight, lambda);
    Matrix6d hess;
    for (int i = 0; i < 6; ++i) hess.row(i) = g(i).derivatives().transpose();
    return 0.5 * (hess + hess.transpose());  // symmetric in exact arithmetic; so in floating point too
}

}  // namespace variplan
