#include "planning/TimeEnergyProblem.h"

#include "planning/NonFiniteEvaluation.h"

#include "planning/PlanarPkmPlanningRobot.h"

#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace variplan {

namespace {
/// Index of the first NaN or Inf in v, -1 when there is none (the evaluations' checks).
Eigen::Index firstNonFinite(const Eigen::VectorXd& v)
{
    if (v.allFinite()) return -1;
    for (Eigen::Index i = 0; i < v.size(); ++i)
        if (!std::isfinite(v[i])) return i;
    return -1;
}

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Integral over one interval of w(t)^T Q w(t) with w(t) = w + v t (constant acceleration):
/// h w^T Q w + h^2 w^T Q v + h^3/3 v^T Q v. The paper's rectangle rule h w_k^T Q w_k would let an
/// optimiser start each interval at rest and move during it for free.
double kineticIntegral(const Eigen::MatrixXd& q, const Eigen::VectorXd& w, const Eigen::VectorXd& v, double h)
{
    return h * w.dot(q * w) + h * h * w.dot(q * v) + h * h * h / 3.0 * v.dot(q * v);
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

namespace {
std::uint64_t nextInstance()
{
    static std::atomic<std::uint64_t> count{0};
    return ++count;
}
}  // namespace

TimeEnergyProblem::TimeEnergyProblem(std::shared_ptr<const PlanningRobot> robot, TimeEnergySettings settings)
    : instance_(nextInstance()), robot_(std::move(robot)), settings_(std::move(settings)), n_(settings_.intervals), d_(robot_->dof()),
      stride_(3 * d_ + 1)
{
    settings_.validate(*robot_);
    // Passage samples: given, or where the initial trapezoidal path passes nearest.
    const Eigen::VectorXd z0 = initialPoint();
    for (const PassagePoint& pp : settings_.passages) {
        int best = pp.sample;
        if (best < 0) {
            double bestDist = kInf;
            for (int k = 1; k < n_; ++k) {
                const double dist = (z0.segment(p(k), d_) - pp.position).cwiseQuotient(pp.tolerancesFor(d_)).norm();  // in tolerances: unit-free
                if (dist < bestDist) { bestDist = dist; best = k; }
            }
        }
        passageSamples_.push_back(best);
    }
    buildConstraintBounds();
    variableBounds(zl_, zu_);
    for (int k = 0; k <= n_; ++k) {
        const int dim = k < n_ ? stride_ : 2 * d_;
        for (int r = 0; r < dim; ++r)
            for (int c = 0; c <= r; ++c) hessianStructure_.push_back({p(k) + r, p(k) + c});
    }
    StageForces sf0;
    stageForces(z0, true, sf0);
    forEachConstraint<true>(z0, sf0, [&](int row, double, const auto& entries) {
        for (const auto& [col, value] : entries) {
            (void)value;
            structure_.push_back({row, col});
        }
    });
}

TimeEnergyProblem::StageForces& TimeEnergyProblem::scratchForces()
{
    thread_local StageForces forces;
    return forces;
}

// Visits every constraint in row order: visit(row, value, entries) with entries a list of
// (column, derivative). One routine defines values, structure and derivatives, so they cannot
// drift apart.
template <bool WithDerivatives, class Visit>
void TimeEnergyProblem::forEachConstraint(const Eigen::VectorXd& z, const StageForces& sf, Visit&& visit) const
{
    int row = 0;
    using Entries = std::vector<std::pair<int, double>>;
    Entries e;
    e.reserve(static_cast<std::size_t>(3 * d_ + 2));
    auto emit = [&](double value) { visit(row++, value, e); e.clear(); };
    for (int i = 0; i < d_; ++i) { e = {{p(0) + i, 1.0}}; emit(z[p(0) + i] - settings_.start[i]); }
    for (int i = 0; i < d_; ++i) { e = {{w(0) + i, 1.0}}; emit(z[w(0) + i]); }
    for (int k = 0; k < n_; ++k) {
        const double hk = z[h(k)];
        for (int i = 0; i < d_; ++i) {
            const double wi = z[w(k) + i], vi = z[v(k) + i];
            e = {{p(k + 1) + i, 1.0}, {p(k) + i, -1.0}, {w(k) + i, -hk}, {v(k) + i, -0.5 * hk * hk}, {h(k), -wi - hk * vi}};
            emit(z[p(k + 1) + i] - z[p(k) + i] - hk * wi - 0.5 * hk * hk * vi);
        }
        for (int i = 0; i < d_; ++i) {
            const double vi = z[v(k) + i];
            e = {{w(k + 1) + i, 1.0}, {w(k) + i, -1.0}, {v(k) + i, -hk}, {h(k), -vi}};
            emit(z[w(k + 1) + i] - z[w(k) + i] - hk * vi);
        }
        const auto ks = static_cast<std::size_t>(k);
        for (int i = 0; i < d_; ++i) {
            if constexpr (WithDerivatives)
                for (int c = 0; c < 3 * d_; ++c) e.push_back({p(k) + c, sf.jacobian[ks](i, c)});  // q, w, v are contiguous
            emit(sf.tau[ks][i]);
        }
    }
    for (int i = 0; i < d_; ++i) { e = {{p(n_) + i, 1.0}}; emit(z[p(n_) + i] - settings_.target[i]); }
    for (int i = 0; i < d_; ++i) { e = {{w(n_) + i, 1.0}}; emit(z[w(n_) + i]); }
    if (robot_->marginCount() > 0) {
        Eigen::VectorXd m, q(d_);
        Eigen::MatrixXd dm;
        for (int k = 0; k <= n_; ++k) {
            q = z.segment(p(k), d_);
            robot_->margins(q, m, dm);
            for (Eigen::Index r = 0; r < m.size(); ++r) {
                for (int c = 0; c < d_; ++c) e.push_back({p(k) + c, dm(r, c)});
                emit(m[r]);
            }
        }
    }
    for (std::size_t j = 0; j < settings_.passages.size(); ++j) {
        const int k = passageSamples_[j];
        // Scaled by the tolerance: |d|^2 / tol^2 <= 1, so a solver's absolute feasibility
        // tolerance means the same relative precision for every passage point.
        const Eigen::VectorXd tol = settings_.passages[j].tolerancesFor(d_);
        const Eigen::VectorXd scaled = (z.segment(p(k), d_) - settings_.passages[j].position).cwiseQuotient(tol);
        for (int c = 0; c < d_; ++c) e.push_back({p(k) + c, 2 * scaled[c] / tol[c]});
        emit(scaled.squaredNorm());
    }
    if (settings_.maxTime > 0) {
        double total = 0.0;
        for (int k = 0; k < n_; ++k) { e.push_back({h(k), 1.0}); total += z[h(k)]; }
        emit(total);
    }
    // Holding forces at rest before the start and after arrival, tau(q, w, 0) for stages 0 and N
    // (the stage rows above carry the accelerations, so without these a target whose static load
    // exceeds the limits would be accepted).
    for (int k : {0, n_}) {
        const std::size_t at = static_cast<std::size_t>(k == 0 ? n_ : n_ + 1);
        for (int i = 0; i < d_; ++i) {
            if constexpr (WithDerivatives)
                for (int c = 0; c < 2 * d_; ++c) e.push_back({p(k) + c, sf.jacobian[at](i, c)});  // q, w contiguous
            emit(sf.tau[at][i]);
        }
    }
}

void TimeEnergyProblem::hessianValues(const Eigen::VectorXd& z, double sigma, const Eigen::VectorXd& lambda,
                                      Eigen::VectorXd& values) const
{
    values.resize(static_cast<Eigen::Index>(hessianStructure_.size()));
    Eigen::Index e = 0;
    const TimeEnergyWeights& wt = settings_.weights;
    const int mc = robot_->marginCount();
    const int d = d_;
    const Eigen::MatrixXd& qm = wt.Q;
    // Every per-stage vector and product lives outside the loop: sizes stay, so nothing is allocated
    // per stage (the robot's kernels are closed forms of ~0.1 us; allocation would dominate them).
    Eigen::VectorXd tau(d), c(d), q(d), wk(d), vk(d), lq(d), lw(d), lt(d), lr(d), marginLambda(mc), gs(d), xh(3 * d), zero = Eigen::VectorXd::Zero(d);
    Eigen::MatrixXd jac(d, 3 * d), weighted(3 * d, 3 * d), uJac(d, 3 * d), block;
    // tau and the Jacobians of the evaluation at z, when it was the last one on this thread (~20 % of
    // the hexapod's Hessian was computing them again).
    const StageForces* evaluated = forcesWithDerivativesAt(z);
    for (int k = 0; k <= n_; ++k) {
        block.setZero(k < n_ ? stride_ : 2 * d, k < n_ ? stride_ : 2 * d);
        q = z.segment(p(k), d);
        // Position terms: sigma delta varpi, the margin rows, the passage rows met here.
        if (mc > 0) marginLambda = lambda.segment(marginRow(k), mc);
        const double costWeight = sigma * wt.delta * (wt.delta != 0.0 ? singularityWeight(z, k) : 0.0);
        if (costWeight != 0.0 || mc > 0) block.topLeftCorner(d, d) += robot_->positionHessian(q, costWeight, marginLambda);
        if (sigma * wt.delta != 0.0 && k < n_ && wt.deltaForm == TimeEnergyWeights::SingularityForm::Integrated) {
            // d^2 (h varpi) / dq dh = grad varpi: the integrated form couples the stage's q and h.
            robot_->singularityCost(q, &gs);
            block.block(3 * d, 0, 1, d) += sigma * wt.delta * gs.transpose();
            block.block(0, 3 * d, d, 1) += sigma * wt.delta * gs;
        }
        for (std::size_t j = 0; j < passageSamples_.size(); ++j)
            if (passageSamples_[j] == k) {
                const Eigen::VectorXd tol = settings_.passages[j].tolerancesFor(d);
                block.topLeftCorner(d, d).diagonal().array() += 2.0 * lambda[passageRow(static_cast<int>(j))] / tol.array().square();
            }
        if (k == 0 || k == n_) {
            // The holding-force rows at rest, lambda^T tau(q, w, 0): a (q, w) block.
            lr = lambda.segment(restRow(k == 0 ? 0 : 1), d);
            wk = z.segment(w(k), d);
            robot_->weightedForceHessian(q, wk, zero, lr, weighted);
            if (!weighted.allFinite()) nonFinite(z, k, "holding force Hessian");
            block.topLeftCorner(2 * d, 2 * d) += weighted.topLeftCorner(2 * d, 2 * d);
        }
        if (k < n_) {
            // Stage terms over y = (q, w, v, h):
            //   sigma [h (tau^T U tau + iota) + h w'Qw + h^2 w'Qv + h^3/3 v'Qv]
            //   + lq^T (-h w - h^2/2 v) + lw^T (-h v)   (bilinear parts of the recursion rows)
            //   + lt^T tau                              (force rows)
            const int base = 2 * d + 3 * d * k;
            lq = lambda.segment(base, d), lw = lambda.segment(base + d, d), lt = lambda.segment(base + 2 * d, d);
            wk = z.segment(w(k), d), vk = z.segment(v(k), d);
            const double hk = z[h(k)];
            // The weights of the force Hessian need tau first: the derivative call's tau, the value
            // the gradient and the rows use (forces() may round differently).
            if (!evaluated) robot_->forceDerivatives(q, wk, vk, nullptr, tau, jac, nullptr);
            const Eigen::VectorXd& tauK = evaluated ? evaluated->tau[static_cast<std::size_t>(k)] : tau;
            const Eigen::MatrixXd& jacK = evaluated ? evaluated->jacobian[static_cast<std::size_t>(k)] : jac;
            c.noalias() = (2.0 * sigma * hk) * (wt.U * tauK);
            c += lt;
            robot_->weightedForceHessian(q, wk, vk, c, weighted);
            if (!weighted.allFinite()) nonFinite(z, k, "force Hessian");
            uJac.noalias() = wt.U * jacK;
            auto xx = block.topLeftCorner(3 * d, 3 * d);
            xx.noalias() += (2.0 * sigma * hk) * (jacK.transpose() * uJac);
            xx += weighted;
            xx.block(d, d, d, d) += 2.0 * sigma * hk * qm;
            xx.block(2 * d, d, d, d) += sigma * hk * hk * qm;
            xx.block(d, 2 * d, d, d) += sigma * hk * hk * qm;
            xx.block(2 * d, 2 * d, d, d) += (2.0 / 3.0) * sigma * hk * hk * hk * qm;
            xh.noalias() = (2.0 * sigma) * (uJac.transpose() * tauK);
            xh.segment(d, d).noalias() += sigma * (2.0 * qm * wk + 2.0 * hk * qm * vk) - lq;
            xh.segment(2 * d, d).noalias() += sigma * (2.0 * hk * qm * wk + 2.0 * hk * hk * qm * vk) - hk * lq - lw;
            block.block(3 * d, 0, 1, 3 * d) += xh.transpose();
            block.block(0, 3 * d, 3 * d, 1) += xh;
            block(3 * d, 3 * d) += sigma * (2.0 * wk.dot(qm * vk) + 2.0 * hk * vk.dot(qm * vk)) - lq.dot(vk);
        }
        if (!block.allFinite()) nonFinite(z, k, "Lagrangian Hessian");
        for (Eigen::Index r = 0; r < block.rows(); ++r)
            for (Eigen::Index col = 0; col <= r; ++col) values[e++] = block(r, col);
    }
}

int TimeEnergyProblem::stageOfVariable(int index) const { return std::min(index / stride_, n_); }

int TimeEnergyProblem::stageOfRow(int row) const
{
    if (row < 2 * d_) return 0;
    if (row < targetRow()) return (row - 2 * d_) / (3 * d_);
    if (row < marginRow(0)) return n_;
    if (row < passageRow(0)) return (row - marginRow(0)) / robot_->marginCount();
    const int passages = static_cast<int>(settings_.passages.size());
    if (row < passageRow(passages)) return passageSamples_[static_cast<std::size_t>(row - passageRow(0))];
    if (row < restRow(0)) return -1;
    return row < restRow(1) ? 0 : n_;
}

std::string TimeEnergyProblem::rowQuantity(int row) const
{
    if (row < 2 * d_) return "start row";
    if (row < targetRow()) return (row - 2 * d_) % (3 * d_) < 2 * d_ ? "recursion row" : "force";
    if (row < marginRow(0)) return "target row";
    if (row < passageRow(0)) return "singularity margin";
    if (row < passageRow(static_cast<int>(settings_.passages.size()))) return "passage row";
    if (row < restRow(0)) return "travel time";
    return "holding force at rest";
}

void TimeEnergyProblem::checkRows(const Eigen::VectorXd& z, const Eigen::VectorXd& values) const
{
    if (const Eigen::Index i = firstNonFinite(values); i >= 0) nonFinite(z, stageOfRow(static_cast<int>(i)), rowQuantity(static_cast<int>(i)));
}

void TimeEnergyProblem::checkJacobian(const Eigen::VectorXd& z, const Eigen::VectorXd& values) const
{
    if (const Eigen::Index i = firstNonFinite(values); i >= 0) {
        const int row = structure_[static_cast<std::size_t>(i)].row;
        nonFinite(z, stageOfRow(row), rowQuantity(row) + " Jacobian");
    }
}

bool TimeEnergyProblem::withinBounds(const Eigen::VectorXd& z) const
{
    // With a margin for Ipopt's relaxed bounds (bound_relax_factor 1e-8).
    for (Eigen::Index i = 0; i < z.size(); ++i)
        if (!(z[i] >= zl_[i] - 1e-6 * (1.0 + std::abs(zl_[i])) && z[i] <= zu_[i] + 1e-6 * (1.0 + std::abs(zu_[i])))) return false;
    return true;
}

void TimeEnergyProblem::nonFinite(const Eigen::VectorXd& z, int stage, const std::string& quantity) const
{
    if (!withinBounds(z)) return;
    auto number = [](double x) {
        char text[32];
        std::snprintf(text, sizeof text, "%.6g", x);
        return std::string(text);
    };
    auto vec = [&](int from) {
        std::string out = "(";
        for (int i = 0; i < d_; ++i) out += (i ? ", " : "") + number(z[from + i]);
        return out + ")";
    };
    std::string where = stage < 0 ? std::string(" over all stages") : " at stage " + std::to_string(stage) + " of " + std::to_string(n_);
    std::string state;
    if (stage >= 0) {
        state = ": q = " + vec(p(stage)) + ", rates = " + vec(w(stage));
        if (stage < n_) state += ", accelerations = " + vec(v(stage)) + ", h = " + number(z[h(stage)]) + " s";
    }
    throw NonFiniteEvaluation("non-finite " + quantity + where + " of " + robot_->description() + state +
                                  " (a NaN or an overflow in the model's evaluation)",
                              stage, quantity);
}

void TimeEnergyProblem::buildConstraintBounds()
{
    std::vector<double> lo, hi;
    auto add = [&](double l, double u) { lo.push_back(l); hi.push_back(u); };
    Eigen::VectorXd fmin, fmax;
    robot_->forceLimits(fmin, fmax);
    for (int i = 0; i < 2 * d_; ++i) add(0, 0);
    for (int k = 0; k < n_; ++k) {
        for (int i = 0; i < 2 * d_; ++i) add(0, 0);
        for (int i = 0; i < d_; ++i) add(fmin[i], fmax[i]);
    }
    for (int i = 0; i < 2 * d_; ++i) add(0, 0);
    const Eigen::VectorXd marginLow = robot_->marginLowerBounds();
    for (int k = 0; k <= n_; ++k)
        for (Eigen::Index r = 0; r < marginLow.size(); ++r) add(marginLow[r], kInf);
    for (std::size_t j = 0; j < settings_.passages.size(); ++j) add(-kInf, 1.0);
    if (settings_.maxTime > 0) add(-kInf, settings_.maxTime);
    for (int r = 0; r < 2; ++r)
        for (int i = 0; i < d_; ++i) add(fmin[i], fmax[i]);
    gl_ = Eigen::Map<Eigen::VectorXd>(lo.data(), static_cast<Eigen::Index>(lo.size()));
    gu_ = Eigen::Map<Eigen::VectorXd>(hi.data(), static_cast<Eigen::Index>(hi.size()));
}

void TimeEnergyProblem::variableBounds(Eigen::VectorXd& lo, Eigen::VectorXd& hi) const
{
    lo.setConstant(variableCount(), -kInf);
    hi.setConstant(variableCount(), kInf);
    Eigen::VectorXd qlo, qhi;
    robot_->coordinateBounds(qlo, qhi);
    const double vmax = settings_.maxSpeed > 0 ? settings_.maxSpeed : kInf;
    const double amax = settings_.maxAcceleration > 0 ? settings_.maxAcceleration : kInf;
    for (int k = 0; k <= n_; ++k) {
        lo.segment(p(k), d_) = qlo;
        hi.segment(p(k), d_) = qhi;
        lo.segment(w(k), d_).setConstant(-vmax);
        hi.segment(w(k), d_).setConstant(vmax);
        if (k == n_) break;
        lo.segment(v(k), d_).setConstant(-amax);
        hi.segment(v(k), d_).setConstant(amax);
        lo[h(k)] = settings_.hMin;
        hi[h(k)] = settings_.hMax;
    }
}

void TimeEnergyProblem::constraintBounds(Eigen::VectorXd& lo, Eigen::VectorXd& hi) const
{
    lo = gl_;
    hi = gu_;
}

Eigen::VectorXd TimeEnergyProblem::initialPoint() const
{
    // Fig. 7: a kinematically feasible trapezoidal speed profile along the polyline start ->
    // passage points -> target (in the robot's coordinates), sampled with equal periods.
    std::vector<Eigen::VectorXd> way{settings_.start};
    for (const auto& pp : settings_.passages) way.push_back(pp.position);
    way.push_back(settings_.target);
    std::vector<double> cum{0.0};
    for (std::size_t i = 1; i < way.size(); ++i) cum.push_back(cum.back() + (way[i] - way[i - 1]).norm());
    const Trapezoid prof(std::max(cum.back(), 1e-9), settings_.initialSpeed, settings_.initialAcceleration);
    const double hk = std::clamp(prof.total / n_, settings_.hMin, settings_.hMax);
    auto pointAt = [&](double s) -> std::pair<Eigen::VectorXd, Eigen::VectorXd> {
        std::size_t seg = 1;
        while (seg + 1 < way.size() && cum[seg] < s) ++seg;
        const double len = cum[seg] - cum[seg - 1];
        const Eigen::VectorXd dir = len > 0 ? Eigen::VectorXd((way[seg] - way[seg - 1]) / len) : Eigen::VectorXd::Zero(d_);
        const double t = len > 0 ? std::clamp((s - cum[seg - 1]) / len, 0.0, 1.0) : 0.0;
        return {way[seg - 1] + t * (way[seg] - way[seg - 1]), dir};
    };
    Eigen::VectorXd z = Eigen::VectorXd::Zero(variableCount());
    for (int k = 0; k <= n_; ++k) {
        const double t = std::min(prof.total, k * hk * prof.total / (hk * n_));
        const auto [s, speed] = prof.at(t);
        const auto [pos, dir] = pointAt(s);
        z.segment(p(k), d_) = pos;
        z.segment(w(k), d_) = speed * dir;
    }
    z.segment(w(0), d_).setZero();
    z.segment(w(n_), d_).setZero();
    for (int k = 0; k < n_; ++k) {
        z[h(k)] = hk;
        z.segment(v(k), d_) = (z.segment(w(k + 1), d_) - z.segment(w(k), d_)) / hk;
    }
    return z;
}

void TimeEnergyProblem::stageForces(const Eigen::VectorXd& z, bool withDerivatives, StageForces& sf, bool atRestToo) const
{
    sf.problem = 0;  // the entries change: of no point until they are all in
    const auto count = static_cast<std::size_t>(atRestToo ? n_ + 2 : n_);
    // Grown, never shrunk: the entries keep their storage between evaluations of any kind.
    if (sf.tau.size() < count) sf.tau.resize(count);
    if (withDerivatives && sf.jacobian.size() < count) sf.jacobian.resize(count);
    // One set of argument vectors for every stage: no allocation per stage (their sizes stay).
    Eigen::VectorXd q(d_), rate(d_), acc(d_);
    for (std::size_t i = 0; i < count; ++i) {
        const int k = static_cast<int>(i);
        const int at = k < n_ ? k : (k == n_ ? 0 : n_);  // the last two: at rest at the start and at the target
        q = z.segment(p(at), d_);
        rate = z.segment(w(at), d_);
        if (k < n_) acc = z.segment(v(k), d_);
        else acc.setZero();
        if (withDerivatives) robot_->forceDerivatives(q, rate, acc, nullptr, sf.tau[i], sf.jacobian[i], nullptr);
        else robot_->forcesInto(q, rate, acc, sf.tau[i]);
        const char* what = k < n_ ? "force" : "holding force at rest";
        if (!sf.tau[i].allFinite()) nonFinite(z, at, what);
        if (withDerivatives && !sf.jacobian[i].allFinite()) nonFinite(z, at, std::string(what) + " Jacobian");
    }
    if (withDerivatives && atRestToo) {
        sf.problem = instance_;
        sf.at = z;
    }
}

const TimeEnergyProblem::StageForces* TimeEnergyProblem::forcesWithDerivativesAt(const Eigen::VectorXd& z) const
{
    // Bit for bit (memcmp: -0 and +0 are different points to the kernels' last bits).
    const StageForces& sf = scratchForces();
    const bool same = sf.problem == instance_ && sf.at.size() == z.size() &&
                      std::memcmp(sf.at.data(), z.data(), static_cast<std::size_t>(z.size()) * sizeof(double)) == 0;
    return same ? &sf : nullptr;
}

void TimeEnergyProblem::evaluateWithDerivatives(const Eigen::VectorXd& z, double& f, Eigen::VectorXd& gradient,
                                                Eigen::VectorXd& values, Eigen::VectorXd& jacobian) const
{
    StageForces& sf = scratchForces();
    stageForces(z, true, sf);
    f = objectiveOf(z, sf);
    gradientOf(z, sf, gradient);
    values.resize(constraintCount());
    jacobian.resize(static_cast<Eigen::Index>(structure_.size()));
    Eigen::Index i = 0;
    forEachConstraint<true>(z, sf, [&](int row, double value, const auto& entries) {
        values[row] = value;
        for (const auto& [col, dv] : entries) {
            (void)col;
            jacobian[i++] = dv;
        }
    });
    checkRows(z, values);
    checkJacobian(z, jacobian);
}

double TimeEnergyProblem::evaluate(const Eigen::VectorXd& z, Eigen::VectorXd& values) const
{
    StageForces& sf = scratchForces();
    stageForces(z, false, sf);
    values.resize(constraintCount());
    forEachConstraint<false>(z, sf, [&](int row, double value, const auto&) { values[row] = value; });
    checkRows(z, values);
    return objectiveOf(z, sf);
}

double TimeEnergyProblem::objective(const Eigen::VectorXd& z) const
{
    StageForces& sf = scratchForces();
    stageForces(z, false, sf, false);  // the cost sees the stages only
    return objectiveOf(z, sf);
}

double TimeEnergyProblem::objectiveOf(const Eigen::VectorXd& z, const StageForces& sf) const
{
    const TimeEnergyWeights& wt = settings_.weights;
    double f = 0.0;
    for (int k = 0; k < n_; ++k) {
        const Eigen::VectorXd wk = z.segment(w(k), d_), vk = z.segment(v(k), d_);
        const double hk = z[h(k)];
        const Eigen::VectorXd& tau = sf.tau[static_cast<std::size_t>(k)];
        const double term = hk * (tau.dot(wt.U * tau) + wt.iota) + kineticIntegral(wt.Q, wk, vk, hk);
        if (!std::isfinite(term)) nonFinite(z, k, "cost");
        f += term;
    }
    if (wt.delta > 0)
        for (int k = 0; k <= n_; ++k) {
            const double varpi = robot_->singularityCost(z.segment(p(k), d_), nullptr);
            if (!std::isfinite(varpi)) nonFinite(z, k, "singularity cost");
            f += wt.delta * singularityWeight(z, k) * varpi;
        }
    return f;
}

double TimeEnergyProblem::singularityWeight(const Eigen::VectorXd& z, int k) const
{
    if (settings_.weights.deltaForm == TimeEnergyWeights::SingularityForm::PerSample) return 1.0;
    return k < n_ ? z[h(k)] : 0.0;  // the rectangle rule of the time integral: h_k varpi(q_k)
}

void TimeEnergyProblem::objectiveGradient(const Eigen::VectorXd& z, Eigen::VectorXd& g) const
{
    StageForces& sf = scratchForces();
    stageForces(z, true, sf, false);
    gradientOf(z, sf, g);
}

void TimeEnergyProblem::gradientOf(const Eigen::VectorXd& z, const StageForces& sf, Eigen::VectorXd& g) const
{
    const TimeEnergyWeights& wt = settings_.weights;
    g.setZero(variableCount());
    Eigen::VectorXd wk(d_), vk(d_), qw(d_), qv(d_), ut(d_);  // reused by every stage
    for (int k = 0; k < n_; ++k) {
        wk = z.segment(w(k), d_);
        vk = z.segment(v(k), d_);
        const Eigen::VectorXd& tau = sf.tau[static_cast<std::size_t>(k)];
        const Eigen::MatrixXd& jac = sf.jacobian[static_cast<std::size_t>(k)];
        const double hk = z[h(k)];
        qw.noalias() = wt.Q * wk;
        qv.noalias() = wt.Q * vk;
        ut.noalias() = wt.U * tau;
        g[h(k)] = tau.dot(ut) + wt.iota + wk.dot(qw) + 2 * hk * wk.dot(qv) + hk * hk * vk.dot(qv);
        g.segment(p(k), 3 * d_).noalias() += (2.0 * hk) * (jac.transpose() * ut);  // q, w, v are contiguous in a stage
        g.segment(w(k), d_) += 2 * hk * qw + hk * hk * qv;
        g.segment(v(k), d_) += hk * hk * qw + (2.0 / 3.0) * hk * hk * hk * qv;
    }
    if (wt.delta > 0) {
        Eigen::VectorXd gs;
        const bool integrated = wt.deltaForm == TimeEnergyWeights::SingularityForm::Integrated;
        for (int k = 0; k <= n_; ++k) {
            const double varpi = robot_->singularityCost(z.segment(p(k), d_), &gs);
            g.segment(p(k), d_) += wt.delta * singularityWeight(z, k) * gs;
            if (integrated && k < n_) g[h(k)] += wt.delta * varpi;
        }
    }
    if (const Eigen::Index i = firstNonFinite(g); i >= 0) nonFinite(z, stageOfVariable(static_cast<int>(i)), "cost gradient");
}

void TimeEnergyProblem::constraints(const Eigen::VectorXd& z, Eigen::VectorXd& values) const
{
    values.resize(constraintCount());
    StageForces& sf = scratchForces();
    stageForces(z, false, sf);  // values alone need no derivatives (the AD'd dynamics cost several times the plain ones)
    forEachConstraint<false>(z, sf, [&](int row, double value, const auto&) { values[row] = value; });
    checkRows(z, values);
}

void TimeEnergyProblem::jacobianValues(const Eigen::VectorXd& z, Eigen::VectorXd& values) const
{
    values.resize(static_cast<Eigen::Index>(structure_.size()));
    Eigen::Index i = 0;
    StageForces& sf = scratchForces();
    stageForces(z, true, sf);
    forEachConstraint<true>(z, sf, [&](int, double, const auto& entries) {
        for (const auto& [col, dv] : entries) {
            (void)col;
            values[i++] = dv;
        }
    });
    checkJacobian(z, values);
}

Eigen::VectorXd TimeEnergyProblem::controlsOf(const Eigen::VectorXd& z) const
{
    Eigen::VectorXd u(controlCount());
    for (int k = 0; k < n_; ++k) u.segment((d_ + 1) * k, d_ + 1) = z.segment(v(k), d_ + 1);  // v and h are contiguous
    return u;
}

void TimeEnergyProblem::expand(const Eigen::VectorXd& u, Eigen::VectorXd& z) const
{
    z.resize(variableCount());
    z.segment(p(0), d_) = settings_.start;
    z.segment(w(0), d_).setZero();
    for (int k = 0; k < n_; ++k) {
        const int c = (d_ + 1) * k;
        z.segment(v(k), d_ + 1) = u.segment(c, d_ + 1);
        const double hk = u[c + d_];
        for (int i = 0; i < d_; ++i) {
            const double vi = u[c + i], wi = z[w(k) + i];
            z[p(k + 1) + i] = z[p(k) + i] + hk * wi + 0.5 * hk * hk * vi;
            z[w(k + 1) + i] = wi + hk * vi;
        }
    }
}

void TimeEnergyProblem::pullBack(const Eigen::VectorXd& z, const Eigen::VectorXd& gz, Eigen::VectorXd& gu) const
{
    // Backward sweep: a_k = dF/d(q_k, w_k) in total; x_{k+1} = (q + h w + h^2/2 v, w + h v).
    gu.resize(controlCount());
    Eigen::VectorXd aq = gz.segment(p(n_), d_), aw = gz.segment(w(n_), d_);
    for (int k = n_ - 1; k >= 0; --k) {
        const int c = (d_ + 1) * k;
        const double hk = z[h(k)];
        double gh = gz[h(k)];
        for (int i = 0; i < d_; ++i) {
            const double wi = z[w(k) + i], vi = z[v(k) + i];
            gu[c + i] = gz[v(k) + i] + 0.5 * hk * hk * aq[i] + hk * aw[i];
            gh += aq[i] * (wi + hk * vi) + aw[i] * vi;
            aw[i] = gz[w(k) + i] + hk * aq[i] + aw[i];
            aq[i] = gz[p(k) + i] + aq[i];
        }
        gu[c + d_] = gh;
    }
}

std::vector<PlannedSample> TimeEnergyProblem::samples(const Eigen::VectorXd& z) const
{
    std::vector<PlannedSample> out;
    double t = 0.0, e = 0.0, work = 0.0;
    const TimeEnergyWeights& wt = settings_.weights;
    // |power| at time tau into an interval that starts at (q, w) with constant acceleration v.
    auto powerAt = [&](const Eigen::VectorXd& q, const Eigen::VectorXd& w, const Eigen::VectorXd& v, double tau) {
        const Eigen::VectorXd qt = q + tau * w + 0.5 * tau * tau * v, wt = w + tau * v;
        return robot_->forces(qt, wt, v).dot(robot_->actuatorVelocities(qt, wt));
    };
    for (int k = 0; k <= n_; ++k) {
        PlannedSample s;
        s.t = t;
        s.p = z.segment(p(k), d_);
        s.w = z.segment(w(k), d_);
        // Both so far, up to t_k (the cost held interval k's own, so row 0 was not 0 while work was).
        s.work = work;
        s.cost = e;
        if (k < n_) {
            s.h = z[h(k)];
            s.v = z.segment(v(k), d_);
            s.tau = robot_->forces(s.p, s.w, s.v);
            e += s.h * s.tau.dot(wt.U * s.tau) + kineticIntegral(wt.Q, s.w, s.v, s.h);
            t += s.h;
            // Composite Simpson on 16 pieces: |power| has kinks where the power changes sign, which
            // one Simpson panel per interval missed by ~2 % (measured against a 400-step sum).
            constexpr int pieces = 16;
            const double dt = s.h / pieces;
            for (int i = 0; i < pieces; ++i)
                work += dt / 6.0 * (std::abs(powerAt(s.p, s.w, s.v, i * dt)) + 4.0 * std::abs(powerAt(s.p, s.w, s.v, (i + 0.5) * dt)) +
                                    std::abs(powerAt(s.p, s.w, s.v, (i + 1) * dt)));
        } else {
            // At rest at the target: the forces that hold it there.
            s.v = Eigen::VectorXd::Zero(d_);
            s.tau = robot_->forces(s.p, s.w, s.v);
        }
        s.power = s.tau.dot(robot_->actuatorVelocities(s.p, s.w));
        out.push_back(s);
    }
    return out;
}

double TimeEnergyProblem::travelTime(const Eigen::VectorXd& z) const
{
    double t = 0.0;
    for (int k = 0; k < n_; ++k) t += z[h(k)];
    return t;
}

double TimeEnergyProblem::cost(const Eigen::VectorXd& z) const
{
    return samples(z).back().cost;
}

double TimeEnergyProblem::work(const Eigen::VectorXd& z) const
{
    return samples(z).back().work;
}

namespace {
std::shared_ptr<const PlanningRobot> pkmRobot(PlanarPkm pkm, const TimeEnergySettings& s)
{
    pkm.validate();
    return std::make_shared<PlanarPkmPlanningRobot>(std::move(pkm), s.type1Margin, s.type2Margin, s.type2Condition);
}
}  // namespace

PlanarPkmTimeEnergyProblem::PlanarPkmTimeEnergyProblem(PlanarPkm pkm, TimeEnergySettings settings)
    : TimeEnergyProblem(pkmRobot(std::move(pkm), settings), std::move(settings))
{
}

const PlanarPkm& PlanarPkmTimeEnergyProblem::pkm() const { return static_cast<const PlanarPkmPlanningRobot&>(robot()).pkm(); }

}  // namespace variplan
