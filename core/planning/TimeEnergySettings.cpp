#include "planning/TimeEnergySettings.h"

#include <Eigen/Eigenvalues>
#include <cstdio>
#include <stdexcept>

namespace variplan {

namespace {
/// The first coordinate of x from `from` on outside [lo, hi] (a NaN is), -1 when none.
Eigen::Index firstOutside(const Eigen::VectorXd& x, const Eigen::VectorXd& lo, const Eigen::VectorXd& hi, Eigen::Index from)
{
    for (Eigen::Index i = from; i < x.size(); ++i)
        if (!(x[i] >= lo[i] && x[i] <= hi[i])) return i;
    return -1;
}

/// How coordinate i of a point lies outside the bounds (SI): "z = 5 m not in 0.75 .. 1.35 m".
std::string outsideWhere(const PlanningRobot& robot, const Eigen::VectorXd& x, const Eigen::VectorXd& lo, const Eigen::VectorXd& hi,
                         Eigen::Index i)
{
    // As many digits as it takes to tell the value from the bound it passed (0.35001 against 0.35).
    const double bound = x[i] < lo[i] ? lo[i] : hi[i];
    int digits = 4;
    const auto shown = [&](double v) {
        char text[40];
        std::snprintf(text, sizeof text, "%.*g", digits, v);
        return std::string(text);
    };
    while (digits < 17 && shown(x[i]) == shown(bound)) ++digits;
    const auto [name, unit] = robot.coordinateName(static_cast<int>(i));
    const std::string u = unit.empty() ? std::string() : " " + unit;
    return name + " = " + shown(x[i]) + u + " not in " + shown(lo[i]) + " .. " + shown(hi[i]) + u;
}

}  // namespace

void TimeEnergyWeights::collectIssues(int dof, ValidationReport& report) const
{
    auto psd = [&](const Eigen::MatrixXd& m, const char* name) {
        const std::string key = std::string("weights.") + name;
        if (m.rows() != dof || m.cols() != dof) {
            report.add(key, key + " must be " + std::to_string(dof) + " x " + std::to_string(dof));
            return;
        }
        const std::string semidefinite = key + " must be symmetric positive semidefinite (no negative weights)";
        if (!m.allFinite() || (m - m.transpose()).norm() > 1e-12 * (1 + m.norm())) {
            report.add(key, semidefinite);
            return;
        }
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(m, Eigen::EigenvaluesOnly);
        if (eig.eigenvalues().minCoeff() < -1e-12 * (1 + m.norm())) report.add(key, semidefinite);
    };
    // Beyond 1e200 a weight's products with the forces, speeds and times leave a double's range
    // (measured: iota = 1e308 made iota T infinite and every planner fail, Ipopt at iteration 0 with
    // "return code 11"); up to it the planners solve (iota = 1e200: the minimum-time plan).
    const auto tooLarge = [&](double largest, const char* name) {
        if (largest <= kLargestWeight) return false;
        report.add(std::string("weights.") + name, std::string("weights.") + name + " must be at most " + issueNumber(kLargestWeight) +
                                                    " (" + issueNumber(largest) + " given: the cost's products would overflow)");
        return true;
    };
    psd(U, "U");
    psd(Q, "Q");
    if (U.allFinite() && U.size() > 0) tooLarge(U.cwiseAbs().maxCoeff(), "U");
    if (Q.allFinite() && Q.size() > 0) tooLarge(Q.cwiseAbs().maxCoeff(), "Q");
    if (!(iota >= 0.0) || !std::isfinite(iota)) report.add("weights.iota", "weights.iota must be >= 0");
    else tooLarge(iota, "iota");
    if (!(delta >= 0.0) || !std::isfinite(delta)) report.add("weights.delta", "weights.delta must be >= 0 (0: no singularity cost)");
    else tooLarge(delta, "delta");
}

void TimeEnergyWeights::validate(int dof) const
{
    ValidationReport r;
    collectIssues(dof, r);
    r.throwIfAny();
}

std::string toString(TimeEnergyWeights::SingularityForm form)
{
    return form == TimeEnergyWeights::SingularityForm::Integrated ? "integrated" : "per-sample";
}

TimeEnergyWeights::SingularityForm singularityFormFromString(const std::string& name)
{
    if (name == "integrated") return TimeEnergyWeights::SingularityForm::Integrated;
    if (name == "per-sample") return TimeEnergyWeights::SingularityForm::PerSample;
    throw std::invalid_argument("unknown singularity cost form '" + name + "' (integrated or per-sample)");
}

TimeEnergyWeights TimeEnergyWeights::scaledIdentity(int dof, double u, double q, double iota)
{
    TimeEnergyWeights w;
    w.U = u * Eigen::MatrixXd::Identity(dof, dof);
    w.Q = q * Eigen::MatrixXd::Identity(dof, dof);
    w.iota = iota;
    return w;
}

void TimeEnergySettings::collectIssues(const PlanningRobot& robot, ValidationReport& report) const
{
    // Each field on its own, so that an editor sees every problem at once.
    const int d = robot.dof();
    Eigen::VectorXd lo, hi;
    robot.coordinateBounds(lo, hi);
    const std::string bounds = robot.boundsName();
    collectRobotFreeIssues(d, report);
    auto point = [&](const Eigen::VectorXd& x, const std::string& key, const std::string& what) {
        if (x.size() != d) report.add(key, key + " must have " + std::to_string(d) + " coordinates");
        else
            // Keyed by each coordinate outside (an editor marks those cells, not the whole row; the
            // first alone was marked, the next only once it was mended).
            for (Eigen::Index i = firstOutside(x, lo, hi, 0); i >= 0; i = firstOutside(x, lo, hi, i + 1))
                report.add(key + "[" + std::to_string(i) + "]", what + " lies outside " + bounds + " (" + outsideWhere(robot, x, lo, hi, i) + ")");
    };
    point(start, "start", "start");
    point(target, "target", "target");
    for (std::size_t j = 0; j < passages.size(); ++j) {
        const std::string f = "passages[" + std::to_string(j) + "]";
        point(passages[j].position, f + ".position", f);
    }
    if (weights.delta > 0 && !robot.hasSingularityCost())
        report.add("weights.delta", "weights.delta must be 0: this robot has no singularity cost");
}

void TimeEnergySettings::collectRobotFreeIssues(int d, ValidationReport& report) const
{
    if (intervals < 2 || intervals > 100000) report.add("intervals", "intervals must be in 2 .. 100000");
    // Each message under the field it is about (h_max's names the h_min it must not be below).
    if (!(hMin > 0.0) || !std::isfinite(hMin)) report.add("h_min", "h_min must be > 0 s");
    else if (!(hMax >= hMin) || !std::isfinite(hMax)) {
        char at[32];
        std::snprintf(at, sizeof at, "%g", hMin);
        report.add("h_max", std::string("h_max must be >= h_min (") + at + " s)");
    }
    // 0 switches the row off; a negative bound means nothing (it used to switch the row off too).
    if (!(maxTime >= 0.0) || !std::isfinite(maxTime)) report.add("max_time", "max_time must be >= 0 s (0: no bound)");
    else if (maxTime > 0.0 && hMin > 0.0 && intervals >= 2 && hMin * intervals > maxTime)
        report.add("max_time", "max_time " + issueNumber(maxTime) + " s is shorter than intervals x h_min = " +
                                   issueNumber(hMin * intervals) + " s: no trajectory fits (fewer intervals, or a smaller h_min)");
    if (!(maxSpeed >= 0) || !std::isfinite(maxSpeed)) report.add("max_speed", "max_speed must be >= 0 (0: unbounded)");
    if (!(maxAcceleration >= 0) || !std::isfinite(maxAcceleration))
        report.add("max_acceleration", "max_acceleration must be >= 0 (0: unbounded)");
    if (!(type1Margin >= 0 && type1Margin < 1)) report.add("type1_margin", "type1_margin must be in [0, 1) (0: the row is off)");
    if (!(type2Margin >= 0 && type2Margin < 1)) report.add("type2_margin", "type2_margin must be in [0, 1) (0: the row is off)");
    if (!(initialSpeed > 0)) report.add("initial_speed", "initial_speed and initial_acceleration must be > 0");
    if (!(initialAcceleration > 0)) report.add("initial_acceleration", "initial_speed and initial_acceleration must be > 0");
    for (std::size_t j = 0; j < passages.size(); ++j) {
        const auto& pp = passages[j];
        const std::string f = "passages[" + std::to_string(j) + "]";
        if (!(pp.tolerance > 0)) report.add(f + ".tolerance", f + ".tolerance must be > 0");
        if (pp.tolerances.size() > 0 && (pp.tolerances.size() != d || !(pp.tolerances.array() > 0).all() || !pp.tolerances.allFinite()))
            report.add(f + ".tolerances", f + ".tolerances must hold " + std::to_string(d) + " numbers > 0");
        if (pp.sample < -1 || (intervals >= 2 && pp.sample > intervals))  // (against a valid count only)
            report.add(f + ".sample", f + ".sample must be -1 (the stage nearest on the initial path) or 0 .. intervals");
    }
    weights.collectIssues(d, report);
}

void TimeEnergySettings::validate(const PlanningRobot& robot) const
{
    ValidationReport r;
    collectIssues(robot, r);
    r.throwIfAny();
}

}  // namespace variplan
