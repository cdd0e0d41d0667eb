#include "dynamics/SerialArmForceDerivatives.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace variplan {

namespace {
constexpr int kMax3 = 3 * SerialArmForceDerivatives::kMaxJoints;
using JacobianBuffer = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, SerialArmForceDerivatives::kMaxJoints, kMax3>;
using HessianBuffer = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMax3, kMax3>;

/// Columns [block n, block n + n) of m from absolute-angle to joint coordinates: phi = S q with S
/// lower-triangular ones, so d/dq_j = sum over x >= j of d/dphi_x, a reverse cumulative sum.
template <class M>
void columnsToJoints(M& m, int n)
{
    for (int block = 0; block < m.cols(); block += n)
        for (int j = n - 2; j >= 0; --j) m.col(block + j) += m.col(block + j + 1);
}
template <class M>
void rowsToJoints(M& m, int n)
{
    for (int block = 0; block < m.rows(); block += n)
        for (int i = n - 2; i >= 0; --i) m.row(block + i) += m.row(block + i + 1);
}
}  // namespace

struct SerialArmForceDerivatives::State {
    Column phi, phid, phidd, c, s, tauAbs;
    Square C, S;  ///< cos and sin of phi_a - phi_b
};

SerialArmForceDerivatives::SerialArmForceDerivatives(const SerialArm& arm) : gravity_(arm.gravity)
{
    const int n = arm.dof();
    if (n > kMaxJoints) throw std::invalid_argument("links: the planner handles arms of up to " + std::to_string(kMaxJoints) + " joints");
    // r(k, a): how far absolute angle a moves link k's centre of mass per radian (perpendicular to
    // link a): the full length of the links before k, the COM distance of k itself, 0 beyond.
    auto lever = [&](int k, int a) {
        const ArmLink& l = arm.links[static_cast<std::size_t>(a)];
        return a < k ? l.length : (a == k ? arm.links[static_cast<std::size_t>(k)].comDistance : 0.0);
    };
    mu_.setZero(n, n);
    nu_.setZero(n);
    for (int a = 0; a < n; ++a) {
        const double la = arm.links[static_cast<std::size_t>(a)].length;
        for (int b = 0; b < n; ++b) {
            const double lb = arm.links[static_cast<std::size_t>(b)].length;
            for (int k = 0; k < n; ++k) mu_(a, b) += arm.links[static_cast<std::size_t>(k)].mass * lever(k, a) * lever(k, b);
            mu_(a, b) += arm.payloadMass * la * lb;  // the payload at the tip: every full length
        }
        mu_(a, a) += arm.links[static_cast<std::size_t>(a)].inertia;
        for (int k = 0; k < n; ++k) nu_[a] += arm.links[static_cast<std::size_t>(k)].mass * lever(k, a);
        nu_[a] += arm.payloadMass * la;
    }
}

void SerialArmForceDerivatives::prepare(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                        State& st) const
{
    const int n = dof();
    st.phi.resize(n), st.phid.resize(n), st.phidd.resize(n), st.c.resize(n), st.s.resize(n), st.tauAbs.resize(n);
    double phi = 0.0, w = 0.0, a = 0.0;
    for (int i = 0; i < n; ++i) {
        phi += q[i];
        w += qd[i];
        a += qdd[i];
        st.phi[i] = phi, st.phid[i] = w, st.phidd[i] = a;
        st.c[i] = std::cos(phi), st.s[i] = std::sin(phi);
    }
    st.C.resize(n, n), st.S.resize(n, n);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            st.C(i, j) = st.c[i] * st.c[j] + st.s[i] * st.s[j];
            st.S(i, j) = st.s[i] * st.c[j] - st.c[i] * st.s[j];
        }
    for (int i = 0; i < n; ++i) {
        double t = gravity_ * nu_[i] * st.c[i];
        for (int j = 0; j < n; ++j) t += mu_(i, j) * (st.C(i, j) * st.phidd[j] + st.S(i, j) * st.phid[j] * st.phid[j]);
        st.tauAbs[i] = t;
    }
}

void SerialArmForceDerivatives::jointTorques(const State& st, Eigen::VectorXd& tau) const
{
    const int n = dof();
    tau.resize(n);
    double carried = 0.0;
    for (int i = n - 1; i >= 0; --i) tau[i] = carried += st.tauAbs[i];
}

void SerialArmForceDerivatives::forces(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                       Eigen::VectorXd& tau) const
{
    State st;
    prepare(q, qd, qdd, st);
    jointTorques(st, tau);
}

void SerialArmForceDerivatives::derivatives(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                            const Eigen::VectorXd* weights, Eigen::VectorXd& tau, Eigen::MatrixXd& jacobian,
                                            Eigen::MatrixXd* weightedHessian) const
{
    State st;
    prepare(q, qd, qdd, st);
    jointTorques(st, tau);
    const int n = dof();

    // d tau_abs / d (phi, phid, phidd); E_ab = d/d(phi_a - phi_b) of the (a, b) term.
    JacobianBuffer j = JacobianBuffer::Zero(n, 3 * n);
    for (int a = 0; a < n; ++a) {
        j(a, a) -= gravity_ * nu_[a] * st.s[a];
        for (int b = 0; b < n; ++b) {
            const double m = mu_(a, b), wb = st.phid[b];
            const double e = m * (st.C(a, b) * wb * wb - st.S(a, b) * st.phidd[b]);
            j(a, a) += e;
            j(a, b) -= e;
            j(a, n + b) = 2.0 * m * st.S(a, b) * wb;
            j(a, 2 * n + b) = m * st.C(a, b);
        }
    }
    rowsToJoints(j, n);
    columnsToJoints(j, n);
    jacobian = j;
    if (!weights || !weightedHessian) return;

    // psi = c^T tau = c^T U tau_abs = chat^T tau_abs, chat = U^T c: the cumulative sums of c from the base.
    Column chat(n);
    double sum = 0.0;
    for (int a = 0; a < n; ++a) chat[a] = sum += (*weights)[a];
    HessianBuffer h = HessianBuffer::Zero(3 * n, 3 * n);
    for (int a = 0; a < n; ++a) {
        h(a, a) -= chat[a] * gravity_ * nu_[a] * st.c[a];
        for (int b = 0; b < n; ++b) {
            if (a == b) continue;  // cos(0), sin(0): the diagonal terms do not depend on the angles
            const double w = chat[a] * mu_(a, b), wb = st.phid[b];
            const double t = w * (st.C(a, b) * st.phidd[b] + st.S(a, b) * wb * wb);  // minus its second derivative
            h(a, a) -= t;
            h(b, b) -= t;
            h(a, b) += t;
            h(b, a) += t;
            const double mixedAcc = w * st.S(a, b), mixedRate = 2.0 * w * st.C(a, b) * wb;
            h(a, 2 * n + b) -= mixedAcc;
            h(b, 2 * n + b) += mixedAcc;
            h(a, n + b) += mixedRate;
            h(b, n + b) -= mixedRate;
            h(n + b, n + b) += 2.0 * w * st.S(a, b);
        }
    }
    for (int r = 0; r < n; ++r)
        for (int col = n; col < 3 * n; ++col) h(col, r) = h(r, col);
    rowsToJoints(h, n);
    columnsToJoints(h, n);
    *weightedHessian = h;
}

}  // namespace variplan
