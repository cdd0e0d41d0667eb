#include "dynamics/GoughStewartForceDerivatives.h"

#include "dynamics/AffineAccelerationHessian.h"
#include "dynamics/GoughStewartDynamicsT.h"
#include "model/GenericLinearSolve.h"
#include "model/TangentScalar.h"

#include <Eigen/LU>
#include <array>

namespace variplan {

namespace {
using namespace gough_stewart_detail;

/// One leg's intermediate values of the forward sweep (GoughStewartDynamicsT.h's legRates and strut
/// parts), kept for the reverse sweep.
template <class S>
struct LegSweep : LegRates<S> {
    Vec3<S> v, a;           ///< the platform joint's velocity and acceleration
    Vec3<S> cylinderForce;  ///< m1 (l1 edd - g)
    S cylinderAlong;        ///< e . cylinderForce
    Vec3<S> pistonForce;    ///< m2 (a_piston - g)
    S pistonArm, pistonAlong;  ///< l - l2, e . pistonForce
    Vec3<S> atJoint;           ///< the strut's inertia force carried to its platform joint
};

/// The forward sweep: every value the reverse sweep needs, W and A = J^-T.
template <class S>
struct Sweep {
    Mat3<S> R, E, Edot;
    Vec3<S> omega, omegaDot;
    Vec3<S> rc, platformForce, wA, wdA, bodyMoment;  ///< bodyMoment: I wdA + wA x I wA (in A)
    std::array<LegSweep<S>, 6> legs;
    Vec6<S> wrench;
    Eigen::Matrix<S, 6, 6> A;
    // dR/d(roll, pitch, yaw) and the derivatives of E(pitch, yaw) the reverse sweep contracts with:
    // they depend on q alone, so the Jacobian's six sweeps share them (they were a fifth of a sweep).
    std::array<Mat3<S>, 3> dR;
    Mat3<S> dEp, dEy, dEpp, dEpy, dEyy;
};

template <class S>
void forwardSweep(const GoughStewart& h, const Vec6<S>& q, const Vec6<S>& qd, const Vec6<S>& qdd, Sweep<S>& s)
{
    // The same operations as legForces<S> (GoughStewartDynamicsT.h), in the same order.
    const PlatformMotion<S> m = platformMotion<S>(q, qd, qdd);
    s.R = m.o.R;
    s.E = m.o.E;
    s.Edot = m.o.Edot;
    s.omega = m.omega;
    s.omegaDot = m.omegaDot;
    const Eigen::Vector3d g(0.0, 0.0, -h.gravity);  // constants stay doubles: no zero tangents to carry
    s.rc = m.o.R * h.platformCentreOfMass;
    const Vec3<S> ac = m.pdd + m.omegaDot.cross(s.rc) + m.omega.cross(m.omega.cross(s.rc));
    s.platformForce = (ac - g) * h.platformMass;
    const Eigen::Matrix3d& inertia = h.platformInertia;
    s.wA = m.o.R.transpose() * m.omega;
    s.wdA = m.o.R.transpose() * m.omegaDot;
    s.bodyMoment = inertia * s.wdA + s.wA.cross(inertia * s.wA);
    Vec3<S> force = s.platformForce;
    Vec3<S> moment = s.rc.cross(s.platformForce) + m.o.R * s.bodyMoment;
    for (int i = 0; i < 6; ++i) {
        LegSweep<S>& leg = s.legs[static_cast<std::size_t>(i)];
        static_cast<LegRates<S>&>(leg) = legRates<S>(h, i, m);
        const LegRates<S>& k = leg;
        leg.v = m.pd + m.omega.cross(k.r);
        leg.a = m.pdd + m.omegaDot.cross(k.r) + m.omega.cross(m.omega.cross(k.r));
        Vec3<S> atJoint = Vec3<S>::Zero();
        if (h.cylinderMass > 0.0) {
            leg.cylinderForce = (k.edd * h.cylinderOffset - g) * h.cylinderMass;
            leg.cylinderAlong = k.e.dot(leg.cylinderForce);
            atJoint += (leg.cylinderForce - k.e * leg.cylinderAlong) * (h.cylinderOffset / k.l);
        }
        if (h.pistonMass > 0.0) {
            leg.pistonArm = k.l - h.pistonOffset;
            const Vec3<S> a = k.e * k.ldd + k.ed * (2.0 * k.ld) + k.edd * leg.pistonArm;
            leg.pistonForce = (a - g) * h.pistonMass;
            leg.pistonAlong = k.e.dot(leg.pistonForce);
            atJoint += k.e * leg.pistonAlong + (leg.pistonForce - k.e * leg.pistonAlong) * (leg.pistonArm / k.l);
        }
        leg.atJoint = atJoint;
        force += atJoint;
        moment += k.r.cross(atJoint);
        s.A.template block<3, 1>(0, i) = k.e;
        s.A.template block<3, 1>(3, i) = k.r.cross(k.e);
    }
    s.wrench << force, moment;
    // R(rpy), E(rpy), Edot(rpy, rpy_d) (GoughStewartKinematicsT.h's orientation), differentiated.
    using std::cos;
    using std::sin;
    const S cp = cos(q(4)), sp = sin(q(4)), cy = cos(q(5)), sy = sin(q(5));
    const S zero(0.0);
    s.dR = rotationDerivatives<S>(q.template tail<3>());
    s.dEp << -cy * sp, zero, zero, -sy * sp, zero, zero, -cp, zero, zero;
    s.dEy << -sy * cp, -cy, zero, cy * cp, -sy, zero, zero, zero, zero;
    s.dEpp << -cy * cp, zero, zero, -sy * cp, zero, zero, sp, zero, zero;
    s.dEpy << sy * sp, zero, zero, -cy * sp, zero, zero, zero, zero, zero;
    s.dEyy << -cy * cp, sy, zero, -sy * cp, -cy, zero, zero, zero, zero;
}

/// The legs' own terms a(y) of tau (actuator inertia and damping, friction), added after A^-1 W.
template <class S>
S actuatorTerm(const GoughStewart& h, const LegSweep<S>& leg)
{
    S t(0.0);
    if (h.actuator.enabled) t += S(effectiveLegMass(h)) * leg.ldd + S(h.actuator.reflectedDamping()) * leg.ld;
    if (h.friction.enabled) t += S(h.friction.viscous) * leg.ld + S(h.friction.coulomb) * stableTanh(leg.ld / S(h.friction.smoothing));
    return t;
}

/// The reverse sweep: the gradient over y = (q, qd, qdd) of
///   psi = lambda^T W(y) - sum_i tauBar_i lambda^T A_i(y) + c^T a(y)
/// with lambda, tauBar and c held fixed (the header says why that is grad c^T tau).
template <class S>
Eigen::Matrix<S, 18, 1> reverseSweep(const GoughStewart& h, const Vec6<S>& qd, const Vec6<S>& qdd, const Sweep<S>& s,
                                     const Vec6<S>& lambda, const Vec6<S>& tauBar, const Vec6<S>& c)
{
    const Vec3<S> lf = lambda.template head<3>(), lm = lambda.template tail<3>();
    Mat3<S> Rb = Mat3<S>::Zero(), Eb = Mat3<S>::Zero(), Edotb = Mat3<S>::Zero();
    Vec3<S> pb = Vec3<S>::Zero(), pdb = Vec3<S>::Zero(), pddb = Vec3<S>::Zero();
    Vec3<S> wb = Vec3<S>::Zero(), wdb = Vec3<S>::Zero();  // omega, omegaDot

    // a = pdd + wd x r + w x (w x r): the adjoint ab sent to pdd, omegaDot, omega and r.
    const auto pointAcceleration = [&](const Vec3<S>& r, const Vec3<S>& ab, Vec3<S>& rb) {
        pddb += ab;
        wdb += r.cross(ab);
        rb += ab.cross(s.omegaDot);
        const S wr = s.omega.dot(r), wa = s.omega.dot(ab), ra = r.dot(ab);
        wb += ab * wr + r * wa - s.omega * (2.0 * ra);
        rb += s.omega * wa - ab * s.omega.squaredNorm();
    };

    const double l1 = h.cylinderOffset, m1 = h.cylinderMass, m2 = h.pistonMass;
    for (int i = 0; i < 6; ++i) {
        const LegSweep<S>& k = s.legs[static_cast<std::size_t>(i)];
        Vec3<S> rb = Vec3<S>::Zero(), eb = Vec3<S>::Zero(), vb = Vec3<S>::Zero(), ab = Vec3<S>::Zero();
        Vec3<S> edb = Vec3<S>::Zero(), eddb = Vec3<S>::Zero();
        S lb(0.0), ldb(0.0), lddb(0.0);
        // force += atJoint, moment += r x atJoint.
        const Vec3<S> atb = lf + lm.cross(k.r);
        // The strut parts.
        if (m1 > 0.0) {
            const S kc = l1 / k.l;
            // atJoint_c = kc f - kc e (e . f)
            Vec3<S> fb = atb * kc;
            const S eAtb = k.e.dot(atb);
            eb -= atb * (kc * k.cylinderAlong);
            const S alongb = -kc * eAtb;
            const S kcb = atb.dot(k.cylinderForce - k.e * k.cylinderAlong);
            eb += k.cylinderForce * alongb;
            fb += k.e * alongb;
            lb -= kcb * kc / k.l;
            eddb += fb * (m1 * l1);
        }
        if (m2 > 0.0) {
            const S kp = k.pistonArm / k.l;
            // atJoint_p = e along (1 - kp) + f kp
            const S eAtb = k.e.dot(atb);
            eb += atb * (k.pistonAlong * (1.0 - kp));
            const S alongb = (1.0 - kp) * eAtb;
            Vec3<S> fb = atb * kp;
            const S kpb = k.pistonForce.dot(atb) - k.pistonAlong * eAtb;
            eb += k.pistonForce * alongb;
            fb += k.e * alongb;
            S armb = kpb / k.l;
            lb -= kpb * k.pistonArm / (k.l * k.l);
            // f = m2 (e ldd + 2 ld ed + arm edd - g)
            const Vec3<S> apb = fb * m2;
            eb += apb * k.ldd;
            lddb += k.e.dot(apb);
            ldb += 2.0 * k.ed.dot(apb);
            edb += apb * (2.0 * k.ld);
            armb += k.edd.dot(apb);
            eddb += apb * k.pistonArm;
            lb += armb;
        }
        rb += k.atJoint.cross(lm);
        // - tauBar_i (lf . e + lm . (r x e))
        eb -= (lf + lm.cross(k.r)) * tauBar(i);
        rb -= k.e.cross(lm) * tauBar(i);
        // The leg's actuator and friction terms.
        if (h.actuator.enabled) {
            lddb += c(i) * S(effectiveLegMass(h));
            ldb += c(i) * S(h.actuator.reflectedDamping());
        }
        if (h.friction.enabled) {
            const S t = stableTanh(k.ld / S(h.friction.smoothing));
            ldb += c(i) * (S(h.friction.viscous) + S(h.friction.coulomb) * (S(1.0) - t * t) / S(h.friction.smoothing));
        }
        // legRates in reverse: edd = (a - ldd e - 2 ld ed) / l
        {
            const Vec3<S> nb = eddb / k.l;
            lb -= k.edd.dot(eddb) / k.l;
            ab += nb;
            lddb -= k.e.dot(nb);
            eb -= nb * k.ldd;
            ldb -= 2.0 * k.ed.dot(nb);
            edb -= nb * (2.0 * k.ld);
        }
        // ed = (v - ld e) / l
        {
            const Vec3<S> mb = edb / k.l;
            lb -= k.ed.dot(edb) / k.l;
            vb += mb;
            ldb -= k.e.dot(mb);
            eb -= mb * k.ld;
        }
        // ldd = e . a + (v . v - ld^2) / l
        eb += k.a * lddb;
        ab += k.e * lddb;
        vb += k.v * (2.0 * lddb / k.l);
        ldb -= 2.0 * lddb * k.ld / k.l;
        lb -= lddb * (k.v.squaredNorm() - k.ld * k.ld) / (k.l * k.l);
        // ld = e . v
        eb += k.v * ldb;
        vb += k.e * ldb;
        // a = pdd + wd x r + w x (w x r); v = pd + w x r
        pointAcceleration(k.r, ab, rb);
        pdb += vb;
        wb += k.r.cross(vb);
        rb += vb.cross(s.omega);
        // e = d / l, l = |d|, d = p + r - b
        const Vec3<S> db = eb / k.l + k.e * (lb - k.e.dot(eb) / k.l);
        pb += db;
        rb += db;
        // r = R a_i
        Rb += rb * h.platformPoints[static_cast<std::size_t>(i)].transpose();
    }

    // The platform: moment = rc x F + R (I wdA + wA x I wA), force = F = m (ac - g).
    {
        const Eigen::Matrix3d& inertia = h.platformInertia;
        Vec3<S> rcb = s.platformForce.cross(lm);
        const Vec3<S> Fb = lf + lm.cross(s.rc);
        Rb += lm * s.bodyMoment.transpose();
        const Vec3<S> Nb = s.R.transpose() * lm;
        const Vec3<S> wdAb = inertia * Nb;
        const Vec3<S> wAb = (inertia * s.wA).cross(Nb) + inertia * Nb.cross(s.wA);
        wb += s.R * wAb;
        Rb += s.omega * wAb.transpose();
        wdb += s.R * wdAb;
        Rb += s.omegaDot * wdAb.transpose();
        pointAcceleration(s.rc, Vec3<S>(Fb * h.platformMass), rcb);
        Rb += rcb * h.platformCentreOfMass.transpose();
    }

    // omega = E rpy_d, omegaDot = E rpy_dd + Edot rpy_d.
    const Vec3<S> rd = qd.template tail<3>(), rdd = qdd.template tail<3>();
    Eb += wb * rd.transpose() + wdb * rdd.transpose();
    Edotb += wdb * rd.transpose();
    Eigen::Matrix<S, 18, 1> grad;
    grad.template segment<3>(0) = pb;
    grad.template segment<3>(6) = pdb;
    grad.template segment<3>(9) = s.E.transpose() * wb + s.Edot.transpose() * wdb;
    grad.template segment<3>(12) = pddb;
    grad.template segment<3>(15) = s.E.transpose() * wdb;

    // Through R(rpy), E(rpy) and Edot = dE/dpitch pd + dE/dyaw yd (their derivatives from the forward sweep).
    const S pd = rd(1), yd = rd(2);
    grad(3) = Rb.cwiseProduct(s.dR[0]).sum();
    grad(4) = Rb.cwiseProduct(s.dR[1]).sum() + Eb.cwiseProduct(s.dEp).sum() + Edotb.cwiseProduct(s.dEpp * pd + s.dEpy * yd).sum();
    grad(5) = Rb.cwiseProduct(s.dR[2]).sum() + Eb.cwiseProduct(s.dEy).sum() + Edotb.cwiseProduct(s.dEpy * pd + s.dEyy * yd).sum();
    grad(10) += Edotb.cwiseProduct(s.dEp).sum();
    grad(11) += Edotb.cwiseProduct(s.dEy).sum();
    return grad;
}

/// grad c^T tau on S: the forward sweep, A^-1 W, lambda = A^-T c, the reverse sweep.
template <class S>
Eigen::Matrix<S, 18, 1> weightedGradient(const GoughStewart& h, const Vec6<S>& q, const Vec6<S>& qd, const Vec6<S>& qdd, const Vec6<S>& c)
{
    Sweep<S> s;
    forwardSweep<S>(h, q, qd, qdd, s);
    const Vec6<S> tauBar = GenericLu<S, 6>(s.A).solve(s.wrench);
    const Eigen::Matrix<S, 6, 6> At = s.A.transpose();
    const Vec6<S> lambda = GenericLu<S, 6>(At).solve(c);
    return reverseSweep<S>(h, qd, qdd, s, lambda, tauBar, c);
}
}  // namespace

Eigen::Matrix<double, 18, 1> goughStewartWeightedForceGradient(const GoughStewart& h, const Vector6d& q, const Vector6d& qd,
                                                               const Vector6d& qdd, const Vector6d& weights)
{
    return weightedGradient<double>(h, q, qd, qdd, weights);
}

void goughStewartForceDerivatives(const GoughStewart& h, const Vector6d& q, const Vector6d& qd, const Vector6d& qdd,
                                  const Vector6d* weights, GoughStewartForceDerivatives& out)
{
    // tau and the Jacobian: one forward sweep, one LU, six reverse sweeps (c = e_k: lambda is row k
    // of A^-1, one solve for all six).
    Sweep<double> s;
    forwardSweep<double>(h, q, qd, qdd, s);
    const Eigen::PartialPivLU<Matrix6d> lu(s.A);
    const Vector6d tauBar = lu.solve(s.wrench);
    const Matrix6d inverse = lu.inverse();
    for (int k = 0; k < 6; ++k) {
        out.tau(k) = tauBar(k) + actuatorTerm<double>(h, s.legs[static_cast<std::size_t>(k)]);
        const Vector6d lambda = inverse.row(k).transpose();
        out.jacobian.row(k) = reverseSweep<double>(h, qd, qdd, s, lambda, tauBar, Vector6d::Unit(k)).transpose();
    }
    if (weights) out.weightedHessian = goughStewartWeightedForceHessian(h, q, qd, qdd, *weights);
}

Eigen::Matrix<double, 18, 18> goughStewartWeightedForceHessian(const GoughStewart& h, const Vector6d& q, const Vector6d& qd,
                                                               const Vector6d& qdd, const Vector6d& weights)
{
    // The gradient's sweeps on forward-mode scalars over (q, qd).
    using Ad = Tangent<12>;
    Vec6<Ad> qa, qda, qdda, ca;
    for (int i = 0; i < 6; ++i) {
        qa(i) = Ad(q(i), 12, i);
        qda(i) = Ad(qd(i), 12, 6 + i);
        qdda(i) = Ad(qdd(i), Eigen::Matrix<double, 12, 1>::Zero());
        ca(i) = Ad(weights(i), Eigen::Matrix<double, 12, 1>::Zero());
    }
    return affineAccelerationHessian<Ad, 6>(weightedGradient<Ad>(h, qa, qda, qdda, ca));
}

}  // namespace variplan
