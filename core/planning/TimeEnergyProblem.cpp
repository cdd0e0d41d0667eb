#include "planning/TimeEnergyProblem.h"

#include "dynamics/PkmDynamicsT.h"

#include <unsupported/Eigen/AutoDiff>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace variplan {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
using Ad6 = Eigen::AutoDiffScalar<Eigen::Matrix<double, 6, 1>>;

/// Actuator forces and their derivatives with respect to (p, w, v) at one stage.
struct StageForces {
    Eigen::Vector2d tau;
    Eigen::Matrix<double, 2, 6> dtau;  ///< columns: p_x, p_y, w_x, w_y, v_x, v_y
};
StageForces stageForces(const PlanarPkm& pkm, const Eigen::Vector2d& p, const Eigen::Vector2d& w,
                        const Eigen::Vector2d& v)
{
    pkm_detail::Vec2<Ad6> pa, wa, va;
    for (int i = 0; i < 2; ++i) {
        pa(i) = Ad6(p[i], 6, i);
        wa(i) = Ad6(w[i], 6, 2 + i);
        va(i) = Ad6(v[i], 6, 4 + i);
    }
    const pkm_detail::Vec2<Ad6> tau = pkm_detail::actuatorForces<Ad6>(pkm, pa, wa, va);
    StageForces f;
    for (int i = 0; i < 2; ++i) {
        f.tau[i] = tau(i).value();
        f.dtau.row(i) = tau(i).derivatives().transpose();
    }
    return f;
}

/// Geometry terms that depend on the EE's x only: s_i, a_i = ds_i/dx, da_i/dx, dx_i.
struct Geometry {
    Eigen::Vector2d s, a, da, dx;
};
Geometry geometry(const PlanarPkm& pkm, double x)
{
    const auto t = pkm_detail::legTerms<double>(pkm, Eigen::Vector2d(x, 0.0));
    return {t.s, t.a, t.da, legOffsets(pkm, {x, 0.0})};
}

/// varpi = 1 / det(Jinv)^2 = 1 / (a1 - a2)^2 and d varpi / dx.
std::pair<double, double> singularityCost(const Geometry& g)
{
    const double d = g.a[0] - g.a[1];
    return {1.0 / (d * d), -2.0 * (g.da[0] - g.da[1]) / (d * d * d)};
}

/// Integral over one interval of w(t)^T Q w(t) with w(t) = w + v t (constant acceleration):
/// h w^T Q w + h^2 w^T Q v + h^3/3 v^T Q v. The paper's rectangle rule h w_k^T Q w_k would let an
/// optimiser start each interval at rest and move during it for free.
double kineticIntegral(const Eigen::Matrix2d& q, const Eigen::Vector2d& w, const Eigen::Vector2d& v, double h)
{
    return h * w.dot(q * w) + h * h * w.dot(q * v) + h * h * h / 3.0 * v.dot(q * v);
}

/// Position-only nonlinear terms of stage k's Lagrangian: sigma delta varpi(p), the margin rows
/// and the passage rows met at this stage (written on a generic scalar for nested AD).
template <class S>
S positionTerms(const PlanarPkm& pkm, const TimeEnergySettings& st, const pkm_detail::Vec2<S>& pos, double sigma,
                const double* marginLambda, const std::vector<std::pair<Point2, double>>& passages)
{
    const auto t = pkm_detail::legTerms<S>(pkm, pos);
    const double L = pkm.legLength;
    S value(0.0);
    if (st.weights.delta > 0) {
        const S d = t.a(0) - t.a(1);
        value += sigma * st.weights.delta / (d * d);
    }
    int r = 0;
    if (st.type1Margin > 0)
        for (int i = 0; i < 2; ++i) value += marginLambda[r++] * t.s(i) / L;
    if (st.type2Margin > 0) {
        const double off = pkm.platformHalfWidth - pkm.baseHalfWidth;
        const S q = (pos(0) + off) * t.s(1) - (pos(0) - off) * t.s(0);
        value += marginLambda[r++] * q * q / (L * L * L * L);
    }
    for (const auto& [point, lambda] : passages) {
        const pkm_detail::Vec2<S> d(pos(0) - point.x(), pos(1) - point.y());
        value += lambda * d.squaredNorm();
    }
    return value;
}

/// Stage k's remaining nonlinear Lagrangian terms over y = (p, w, v, h): the cost, the bilinear
/// parts of the four recursion rows and the two force rows.
template <class S>
S stageTerms(const PlanarPkm& pkm, const TimeEnergyWeights& wt, const Eigen::Matrix<S, 7, 1>& y, double sigma,
             const double* dynLambda, const double* tauLambda)
{
    const pkm_detail::Vec2<S> pos = y.template segment<2>(0), w = y.template segment<2>(2), v = y.template segment<2>(4);
    const S h = y(6);
    const pkm_detail::Vec2<S> tau = pkm_detail::actuatorForces<S>(pkm, pos, w, v);
    const pkm_detail::Vec2<S> utau = wt.U.cast<S>() * tau, qw = wt.Q.cast<S>() * w;
    const pkm_detail::Vec2<S> qv = wt.Q.cast<S>() * v;
    // Kinetic term integrated exactly over the constant-acceleration interval (see kineticIntegral).
    S value = sigma * (h * (tau.dot(utau) + S(wt.iota)) + h * w.dot(qw) + h * h * w.dot(qv) + h * h * h / 3.0 * v.dot(qv));
    for (int i = 0; i < 2; ++i) {
        value += dynLambda[i] * (-h * w(i) - 0.5 * h * h * v(i));
        value += dynLambda[2 + i] * (-h * v(i));
        value += tauLambda[i] * tau(i);
    }
    return value;
}

/// Hessian of a scalar function of a fixed-size vector by nested forward-mode AD.
template <int Dim, class F>
Eigen::Matrix<double, Dim, Dim> nestedHessian(const Eigen::Matrix<double, Dim, 1>& x, F&& f)
{
    using Inner = Eigen::AutoDiffScalar<Eigen::Matrix<double, Dim, 1>>;
    using Outer = Eigen::AutoDiffScalar<Eigen::Matrix<Inner, Dim, 1>>;
    Eigen::Matrix<Outer, Dim, 1> xa;
    for (int i = 0; i < Dim; ++i) {
        xa(i).value() = Inner(x(i), Dim, i);
        xa(i).derivatives() = Eigen::Matrix<Inner, Dim, 1>::Unit(Dim, i);
        for (int j = 0; j < Dim; ++j) xa(i).derivatives()(j).derivatives().setZero();
    }
    const Outer out = f(xa);
    Eigen::Matrix<double, Dim, Dim> hess;
    for (int i = 0; i < Dim; ++i) hess.row(i) = out.derivatives()(i).derivatives().transpose();
    return hess;
}

/// Trapezoidal (or triangular) speed profile along a path of length `length`: arc length and
/// speed at time t, and the total time.
struct Trapezoid {
    double length, vc, a, tAcc, tCruise, total;
    Trapezoid(double len, double vmax, double amax) : length(len), vc(vmax), a(amax)
    {
        if (length <= vc * vc / a) vc = std::sqrt(length * a);  // too short to reach cruise
        tAcc = vc / a;
        tCruise = (length - vc * tAcc) / vc;
        total = 2 * tAcc + tCruise;
    }
    std::pair<double, double> at(double t) const
    {
        if (t <= tAcc) return {0.5 * a * t * t, a * t};
        if (t <= tAcc + tCruise) return {0.5 * a * tAcc * tAcc + vc * (t - tAcc), vc};
        const double r = std::max(0.0, total - t);
        return {length - 0.5 * a * r * r, a * r};
    }
};
}  // namespace

void TimeEnergyWeights::validate() const
{
    auto psd = [](const Eigen::Matrix2d& m, const char* name) {
        if (!m.allFinite() || (m - m.transpose()).norm() > 1e-12 * (1 + m.norm()) || m(0, 0) < 0 || m(1, 1) < 0 ||
            m.determinant() < -1e-15)
            throw std::invalid_argument(std::string("weights.") + name + " must be symmetric positive semidefinite (no negative weights)");
    };
    psd(U, "U");
    psd(Q, "Q");
    if (!(iota >= 0.0) || !std::isfinite(iota)) throw std::invalid_argument("weights.iota must be >= 0");
    if (!(delta >= 0.0) || !std::isfinite(delta)) throw std::invalid_argument("weights.delta must be >= 0");
}

void TimeEnergySettings::validate(const PlanarPkm& pkm) const
{
    if (intervals < 2 || intervals > 100000) throw std::invalid_argument("intervals must be in 2 .. 100000");
    if (!(hMin > 0.0) || !(hMax >= hMin)) throw std::invalid_argument("h_min must be > 0 and <= h_max");
    if (!pkm.workspace.contains(start)) throw std::invalid_argument("start lies outside the workspace box");
    if (!pkm.workspace.contains(target)) throw std::invalid_argument("target lies outside the workspace box");
    if (maxSpeed < 0 || maxAcceleration < 0) throw std::invalid_argument("max_speed and max_acceleration must be >= 0");
    if (type1Margin < 0 || type1Margin >= 1 || type2Margin < 0 || type2Margin >= 1)
        throw std::invalid_argument("singularity margins must be in [0, 1)");
    if (!(initialSpeed > 0) || !(initialAcceleration > 0))
        throw std::invalid_argument("initial_speed and initial_acceleration must be > 0");
    for (std::size_t j = 0; j < passages.size(); ++j) {
        const auto& pp = passages[j];
        const std::string f = "passages[" + std::to_string(j) + "]";
        if (!pkm.workspace.contains(pp.position)) throw std::invalid_argument(f + " lies outside the workspace box");
        if (!(pp.tolerance > 0)) throw std::invalid_argument(f + ".tolerance must be > 0");
        if (pp.sample > intervals) throw std::invalid_argument(f + ".sample must be <= intervals");
    }
    weights.validate();
}

PkmTimeEnergyProblem::PkmTimeEnergyProblem(PlanarPkm pkm, TimeEnergySettings settings)
    : pkm_(std::move(pkm)), settings_(std::move(settings)), n_(settings_.intervals)
{
    pkm_.validate();
    settings_.validate(pkm_);
    // Passage samples: given, or where the initial trapezoidal path passes nearest.
    const Eigen::VectorXd z0 = initialPoint();
    for (const PassagePoint& pp : settings_.passages) {
        int best = pp.sample;
        if (best < 0) {
            double bestDist = kInf;
            for (int k = 1; k < n_; ++k) {
                const double d = (z0.segment<2>(p(k)) - pp.position).norm();
                if (d < bestDist) { bestDist = d; best = k; }
            }
        }
        passageSamples_.push_back(best);
    }
    buildConstraintBounds();
    for (int k = 0; k <= n_; ++k) {
        const int dim = k < n_ ? 7 : 2;
        for (int r = 0; r < dim; ++r)
            for (int c = 0; c <= r; ++c) hessianStructure_.push_back({p(k) + r, p(k) + c});
    }
    forEachConstraint(z0, [&](int row, double, const auto& entries) {
        for (const auto& [col, value] : entries) {
            (void)value;
            structure_.push_back({row, col});
        }
    });
}

// Visits every constraint in row order: visit(row, value, entries) with entries a list of
// (column, derivative). One routine defines values, structure and derivatives, so they cannot
// drift apart.
template <class Visit>
void PkmTimeEnergyProblem::forEachConstraint(const Eigen::VectorXd& z, Visit&& visit) const
{
    int row = 0;
    using Entries = std::vector<std::pair<int, double>>;
    Entries e;
    e.reserve(8);
    auto emit = [&](double value) { visit(row++, value, e); e.clear(); };
    for (int i = 0; i < 2; ++i) { e = {{p(0) + i, 1.0}}; emit(z[p(0) + i] - settings_.start[i]); }
    for (int i = 0; i < 2; ++i) { e = {{w(0) + i, 1.0}}; emit(z[w(0) + i]); }
    for (int k = 0; k < n_; ++k) {
        const double hk = z[h(k)];
        for (int i = 0; i < 2; ++i) {
            const double wi = z[w(k) + i], vi = z[v(k) + i];
            e = {{p(k + 1) + i, 1.0}, {p(k) + i, -1.0}, {w(k) + i, -hk}, {v(k) + i, -0.5 * hk * hk}, {h(k), -wi - hk * vi}};
            emit(z[p(k + 1) + i] - z[p(k) + i] - hk * wi - 0.5 * hk * hk * vi);
        }
        for (int i = 0; i < 2; ++i) {
            const double vi = z[v(k) + i];
            e = {{w(k + 1) + i, 1.0}, {w(k) + i, -1.0}, {v(k) + i, -hk}, {h(k), -vi}};
            emit(z[w(k + 1) + i] - z[w(k) + i] - hk * vi);
        }
        const StageForces f = stageForces(pkm_, z.segment<2>(p(k)), z.segment<2>(w(k)), z.segment<2>(v(k)));
        for (int i = 0; i < 2; ++i) {
            for (int c = 0; c < 6; ++c) e.push_back({p(k) + (c / 2) * 2 + c % 2, f.dtau(i, c)});
            emit(f.tau[i]);
        }
    }
    for (int i = 0; i < 2; ++i) { e = {{p(n_) + i, 1.0}}; emit(z[p(n_) + i] - settings_.target[i]); }
    for (int i = 0; i < 2; ++i) { e = {{w(n_) + i, 1.0}}; emit(z[w(n_) + i]); }
    const double L = pkm_.legLength;
    for (int k = 0; k <= n_; ++k) {
        if (settings_.type1Margin <= 0 && settings_.type2Margin <= 0) break;
        const Geometry g = geometry(pkm_, z[p(k)]);
        if (settings_.type1Margin > 0)
            for (int i = 0; i < 2; ++i) { e = {{p(k), g.a[i] / L}}; emit(g.s[i] / L); }
        if (settings_.type2Margin > 0) {
            const double q = g.dx[0] * g.s[1] - g.dx[1] * g.s[0];
            const double dq = g.s[1] + g.dx[0] * g.a[1] - g.s[0] - g.dx[1] * g.a[0];
            e = {{p(k), 2 * q * dq / (L * L * L * L)}};
            emit(q * q / (L * L * L * L));
        }
    }
    for (std::size_t j = 0; j < settings_.passages.size(); ++j) {
        const int k = passageSamples_[j];
        // Scaled by the tolerance: |d|^2 / tol^2 <= 1, so a solver's absolute feasibility
        // tolerance means the same relative precision for every passage point.
        const double tol2 = settings_.passages[j].tolerance * settings_.passages[j].tolerance;
        const Eigen::Vector2d d = z.segment<2>(p(k)) - settings_.passages[j].position;
        e = {{p(k), 2 * d[0] / tol2}, {p(k) + 1, 2 * d[1] / tol2}};
        emit(d.squaredNorm() / tol2);
    }
    if (settings_.maxTime > 0) {
        double total = 0.0;
        for (int k = 0; k < n_; ++k) { e.push_back({h(k), 1.0}); total += z[h(k)]; }
        emit(total);
    }
}

int PkmTimeEnergyProblem::marginRowsPerStage() const
{
    return (settings_.type1Margin > 0 ? 2 : 0) + (settings_.type2Margin > 0 ? 1 : 0);
}

void PkmTimeEnergyProblem::hessianValues(const Eigen::VectorXd& z, double sigma, const Eigen::VectorXd& lambda,
                                         Eigen::VectorXd& values) const
{
    values.resize(static_cast<Eigen::Index>(hessianStructure_.size()));
    Eigen::Index e = 0;
    const double noMargins[3] = {0, 0, 0};
    for (int k = 0; k <= n_; ++k) {
        std::vector<std::pair<Point2, double>> passages;
        for (std::size_t j = 0; j < passageSamples_.size(); ++j)
            if (passageSamples_[j] == k) {
                const double tol = settings_.passages[j].tolerance;
                passages.push_back({settings_.passages[j].position, lambda[passageRow(static_cast<int>(j))] / (tol * tol)});
            }
        const double* ml = marginRowsPerStage() > 0 ? lambda.data() + marginRow(k) : noMargins;
        const Eigen::Vector2d pos = z.segment<2>(p(k));
        const Eigen::Matrix2d hp = nestedHessian<2>(pos, [&](const auto& x) {
            return positionTerms(pkm_, settings_, x, sigma, ml, passages);
        });
        Eigen::MatrixXd block = Eigen::MatrixXd::Zero(k < n_ ? 7 : 2, k < n_ ? 7 : 2);
        block.topLeftCorner<2, 2>() = hp;
        if (k < n_) {
            const int base = 4 + 6 * k;
            const Eigen::Matrix<double, 7, 1> y = z.segment<7>(p(k));
            block += nestedHessian<7>(y, [&](const auto& x) {
                return stageTerms(pkm_, settings_.weights, x, sigma, lambda.data() + base, lambda.data() + base + 4);
            });
        }
        for (Eigen::Index r = 0; r < block.rows(); ++r)
            for (Eigen::Index c = 0; c <= r; ++c) values[e++] = block(r, c);
    }
}

void PkmTimeEnergyProblem::buildConstraintBounds()
{
    std::vector<double> lo, hi;
    auto add = [&](double l, double u) { lo.push_back(l); hi.push_back(u); };
    for (int i = 0; i < 4; ++i) add(0, 0);
    for (int k = 0; k < n_; ++k) {
        for (int i = 0; i < 4; ++i) add(0, 0);
        for (int i = 0; i < 2; ++i) add(pkm_.forceMin[i], pkm_.forceMax[i]);
    }
    for (int i = 0; i < 4; ++i) add(0, 0);
    for (int k = 0; k <= n_; ++k) {
        if (settings_.type1Margin > 0) for (int i = 0; i < 2; ++i) add(settings_.type1Margin, kInf);
        if (settings_.type2Margin > 0) add(settings_.type2Margin * settings_.type2Margin, kInf);
    }
    for (std::size_t j = 0; j < settings_.passages.size(); ++j) add(-kInf, 1.0);
    if (settings_.maxTime > 0) add(-kInf, settings_.maxTime);
    gl_ = Eigen::Map<Eigen::VectorXd>(lo.data(), static_cast<Eigen::Index>(lo.size()));
    gu_ = Eigen::Map<Eigen::VectorXd>(hi.data(), static_cast<Eigen::Index>(hi.size()));
}

void PkmTimeEnergyProblem::variableBounds(Eigen::VectorXd& lo, Eigen::VectorXd& hi) const
{
    lo.setConstant(variableCount(), -kInf);
    hi.setConstant(variableCount(), kInf);
    const WorkspaceBox& b = pkm_.workspace;
    const double vmax = settings_.maxSpeed > 0 ? settings_.maxSpeed : kInf;
    const double amax = settings_.maxAcceleration > 0 ? settings_.maxAcceleration : kInf;
    for (int k = 0; k <= n_; ++k) {
        lo[p(k)] = b.xMin; hi[p(k)] = b.xMax;
        lo[p(k) + 1] = b.yMin; hi[p(k) + 1] = b.yMax;
        for (int i = 0; i < 2; ++i) { lo[w(k) + i] = -vmax; hi[w(k) + i] = vmax; }
        if (k == n_) break;
        for (int i = 0; i < 2; ++i) { lo[v(k) + i] = -amax; hi[v(k) + i] = amax; }
        lo[h(k)] = settings_.hMin;
        hi[h(k)] = settings_.hMax;
    }
}

void PkmTimeEnergyProblem::constraintBounds(Eigen::VectorXd& lo, Eigen::VectorXd& hi) const
{
    lo = gl_;
    hi = gu_;
}

Eigen::VectorXd PkmTimeEnergyProblem::initialPoint() const
{
    // Fig. 7: a kinematically feasible trapezoidal speed profile along the polyline start ->
    // passage points -> target, sampled with equal periods.
    std::vector<Point2> way{settings_.start};
    for (const auto& pp : settings_.passages) way.push_back(pp.position);
    way.push_back(settings_.target);
    std::vector<double> cum{0.0};
    for (std::size_t i = 1; i < way.size(); ++i) cum.push_back(cum.back() + (way[i] - way[i - 1]).norm());
    const Trapezoid prof(std::max(cum.back(), 1e-9), settings_.initialSpeed, settings_.initialAcceleration);
    const double hk = std::clamp(prof.total / n_, settings_.hMin, settings_.hMax);
    auto pointAt = [&](double s) -> std::pair<Point2, Eigen::Vector2d> {
        std::size_t seg = 1;
        while (seg + 1 < way.size() && cum[seg] < s) ++seg;
        const double len = cum[seg] - cum[seg - 1];
        const Eigen::Vector2d dir = len > 0 ? Eigen::Vector2d((way[seg] - way[seg - 1]) / len) : Eigen::Vector2d::Zero();
        const double t = len > 0 ? std::clamp((s - cum[seg - 1]) / len, 0.0, 1.0) : 0.0;
        return {way[seg - 1] + t * (way[seg] - way[seg - 1]), dir};
    };
    Eigen::VectorXd z = Eigen::VectorXd::Zero(variableCount());
    for (int k = 0; k <= n_; ++k) {
        const double t = std::min(prof.total, k * hk * prof.total / (hk * n_));
        const auto [s, speed] = prof.at(t);
        const auto [pos, dir] = pointAt(s);
        z.segment<2>(p(k)) = pos;
        z.segment<2>(w(k)) = speed * dir;
    }
    z.segment<2>(w(0)).setZero();
    z.segment<2>(w(n_)).setZero();
    for (int k = 0; k < n_; ++k) {
        z[h(k)] = hk;
        z.segment<2>(v(k)) = (z.segment<2>(w(k + 1)) - z.segment<2>(w(k))) / hk;
    }
    return z;
}

double PkmTimeEnergyProblem::objective(const Eigen::VectorXd& z) const
{
    const TimeEnergyWeights& wt = settings_.weights;
    double f = 0.0;
    for (int k = 0; k < n_; ++k) {
        const Eigen::Vector2d wk = z.segment<2>(w(k)), vk = z.segment<2>(v(k));
        const double hk = z[h(k)];
        const Eigen::Vector2d tau = pkm_detail::actuatorForces<double>(pkm_, z.segment<2>(p(k)), wk, vk);
        f += hk * (tau.dot(wt.U * tau) + wt.iota) + kineticIntegral(wt.Q, wk, vk, hk);
    }
    if (wt.delta > 0)
        for (int k = 0; k <= n_; ++k) f += wt.delta * singularityCost(geometry(pkm_, z[p(k)])).first;
    return f;
}

void PkmTimeEnergyProblem::objectiveGradient(const Eigen::VectorXd& z, Eigen::VectorXd& g) const
{
    const TimeEnergyWeights& wt = settings_.weights;
    g.setZero(variableCount());
    for (int k = 0; k < n_; ++k) {
        const Eigen::Vector2d wk = z.segment<2>(w(k)), vk = z.segment<2>(v(k));
        const StageForces f = stageForces(pkm_, z.segment<2>(p(k)), wk, vk);
        const double hk = z[h(k)];
        const Eigen::Vector2d qw = wt.Q * wk, qv = wt.Q * vk;
        g[h(k)] = f.tau.dot(wt.U * f.tau) + wt.iota + wk.dot(qw) + 2 * hk * wk.dot(qv) + hk * hk * vk.dot(qv);
        const Eigen::Matrix<double, 1, 6> dE = 2.0 * (wt.U * f.tau).transpose() * f.dtau;
        g.segment<6>(p(k)) += hk * dE.transpose();  // p, w, v are contiguous in a stage
        g.segment<2>(w(k)) += 2 * hk * qw + hk * hk * qv;
        g.segment<2>(v(k)) += hk * hk * qw + (2.0 / 3.0) * hk * hk * hk * qv;
    }
    if (wt.delta > 0)
        for (int k = 0; k <= n_; ++k) g[p(k)] += wt.delta * singularityCost(geometry(pkm_, z[p(k)])).second;
}

void PkmTimeEnergyProblem::constraints(const Eigen::VectorXd& z, Eigen::VectorXd& values) const
{
    values.resize(constraintCount());
    forEachConstraint(z, [&](int row, double value, const auto&) { values[row] = value; });
}

void PkmTimeEnergyProblem::jacobianValues(const Eigen::VectorXd& z, Eigen::VectorXd& values) const
{
    values.resize(static_cast<Eigen::Index>(structure_.size()));
    Eigen::Index i = 0;
    forEachConstraint(z, [&](int, double, const auto& entries) {
        for (const auto& [col, d] : entries) {
            (void)col;
            values[i++] = d;
        }
    });
}

Eigen::VectorXd PkmTimeEnergyProblem::controlsOf(const Eigen::VectorXd& z) const
{
    Eigen::VectorXd u(controlCount());
    for (int k = 0; k < n_; ++k) u.segment<3>(3 * k) = z.segment<3>(v(k));  // v_x, v_y, h are contiguous
    return u;
}

void PkmTimeEnergyProblem::expand(const Eigen::VectorXd& u, Eigen::VectorXd& z) const
{
    z.resize(variableCount());
    z.segment<2>(p(0)) = settings_.start;
    z.segment<2>(w(0)).setZero();
    for (int k = 0; k < n_; ++k) {
        z.segment<3>(v(k)) = u.segment<3>(3 * k);
        const double hk = u[3 * k + 2];
        const Eigen::Vector2d vk = u.segment<2>(3 * k), wk = z.segment<2>(w(k));
        z.segment<2>(p(k + 1)) = z.segment<2>(p(k)) + hk * wk + 0.5 * hk * hk * vk;
        z.segment<2>(w(k + 1)) = wk + hk * vk;
    }
}

void PkmTimeEnergyProblem::pullBack(const Eigen::VectorXd& z, const Eigen::VectorXd& gz, Eigen::VectorXd& gu) const
{
    // Backward sweep: a_k = dF/d(p_k, w_k) in total; x_{k+1} = (p + h w + h^2/2 v, w + h v).
    gu.resize(controlCount());
    Eigen::Vector2d ap = gz.segment<2>(p(n_)), aw = gz.segment<2>(w(n_));
    for (int k = n_ - 1; k >= 0; --k) {
        const double hk = z[h(k)];
        const Eigen::Vector2d wk = z.segment<2>(w(k)), vk = z.segment<2>(v(k));
        gu.segment<2>(3 * k) = gz.segment<2>(v(k)) + 0.5 * hk * hk * ap + hk * aw;
        gu[3 * k + 2] = gz[h(k)] + ap.dot(wk + hk * vk) + aw.dot(vk);
        const Eigen::Vector2d apNew = gz.segment<2>(p(k)) + ap;
        aw = gz.segment<2>(w(k)) + hk * ap + aw;
        ap = apNew;
    }
}

std::vector<PlannedSample> PkmTimeEnergyProblem::samples(const Eigen::VectorXd& z) const
{
    std::vector<PlannedSample> out;
    double t = 0.0, e = 0.0;
    const TimeEnergyWeights& wt = settings_.weights;
    for (int k = 0; k <= n_; ++k) {
        PlannedSample s;
        s.t = t;
        s.p = z.segment<2>(p(k));
        s.w = z.segment<2>(w(k));
        if (k < n_) {
            s.h = z[h(k)];
            s.v = z.segment<2>(v(k));
            s.tau = pkm_detail::actuatorForces<double>(pkm_, s.p, s.w, s.v);
            e += s.h * s.tau.dot(wt.U * s.tau) + kineticIntegral(wt.Q, s.w, s.v, s.h);
            t += s.h;
        } else {
            // At rest at the target: the forces that hold it there.
            s.tau = pkm_detail::actuatorForces<double>(pkm_, s.p, s.w, Eigen::Vector2d::Zero());
        }
        s.energy = e;
        out.push_back(s);
    }
    return out;
}

double PkmTimeEnergyProblem::travelTime(const Eigen::VectorXd& z) const
{
    double t = 0.0;
    for (int k = 0; k < n_; ++k) t += z[h(k)];
    return t;
}

double PkmTimeEnergyProblem::energy(const Eigen::VectorXd& z) const
{
    return samples(z).back().energy;
}

}  // namespace variplan
