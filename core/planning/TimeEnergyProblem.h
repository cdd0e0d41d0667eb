#pragma once
// Khoukhi et al.'s (2005) minimum time-energy, singularity-free planning problem on the decoupled discrete
// model (eq. 88-91/109), for any PlanningRobot (the PKM in Cartesian space, the serial arm in
// joint space): accelerations v_k and sampling periods h_k drive
//   q_{k+1} = q_k + h_k w_k + h_k^2/2 v_k,   w_{k+1} = w_k + h_k v_k,
// and the actuator forces follow from the robot's inverse dynamics, tau_k = tau(q_k, w_k, v_k).
// Cost (eq. 84):
//   sum_k [h_k (tau_k^T U tau_k + iota + delta varpi(q_k)) + int_0^h_k w(t)^T Q w(t) dt]
// (delta sum_k varpi(q_k) over the samples instead with SingularityForm::PerSample),
// the kinetic term integrated exactly along the interval's constant acceleration (the paper's
// rectangle rule h_k w_k^T Q w_k rewards starting every interval at rest: measured, see docs/design.md "The planning problem").
// Forces are bounded at every sample, and at rest before the start and after arrival.
// Posed simultaneously: states are variables and the recursion is an equality constraint, so the
// constraint Jacobian is sparse (each row touches one or two stages) and the same NLP feeds the
// augmented Lagrangian and Ipopt; the decoupled view (controls only) is what the AL iterates on.

#include "model/PlanarPkm.h"
#include "planning/NlpProblem.h"
#include "planning/PlanningRobot.h"
#include "planning/TimeEnergySettings.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace variplan {

/// One sample of a planned trajectory (SI).
struct PlannedSample {
    double t = 0.0, h = 0.0;  ///< h = 0 at the last sample
    Eigen::VectorXd p, w, v, tau;
    /// The weighted cost so far, sum h tau^T U tau + int w^T Q w dt (cumulative; not joules).
    double cost = 0.0;
    double power = 0.0;  ///< W, tau . actuator velocity at the sample
    /// J, actuator work so far, int |tau . actuator velocity| dt along the intervals' constant
    /// accelerations (composite Simpson, 16 pieces per interval; negative power counts as spent, motors do not
    /// recover it), cumulative.
    double work = 0.0;
};

class TimeEnergyProblem : public StagewiseNlp {
public:
    TimeEnergyProblem(std::shared_ptr<const PlanningRobot> robot, TimeEnergySettings settings);

    int variableCount() const override { return stride_ * n_ + 2 * d_; }
    int constraintCount() const override { return static_cast<int>(gl_.size()); }
    void variableBounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const override;
    void constraintBounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const override;
    Eigen::VectorXd initialPoint() const override;
    double objective(const Eigen::VectorXd& z) const override;
    void objectiveGradient(const Eigen::VectorXd& z, Eigen::VectorXd& gradient) const override;
    void constraints(const Eigen::VectorXd& z, Eigen::VectorXd& values) const override;
    const std::vector<JacobianEntry>& jacobianStructure() const override { return structure_; }
    void jacobianValues(const Eigen::VectorXd& z, Eigen::VectorXd& values) const override;
    /// The four above in one pass: the robot's force derivatives serve the objective's gradient and
    /// the force rows alike (computed once per stage instead of twice).
    /// One pass of the stage forces serves both (objective() and constraints() each make their own).
    double evaluate(const Eigen::VectorXd& z, Eigen::VectorXd& values) const override;
    void evaluateWithDerivatives(const Eigen::VectorXd& z, double& f, Eigen::VectorXd& gradient, Eigen::VectorXd& values,
                                 Eigen::VectorXd& jacobian) const override;
    /// Every nonlinear term couples only the variables of one stage, so the Hessian of the
    /// Lagrangian is block diagonal ((3 dof + 1)^2 per stage); the robot's force Hessians come
    /// from nested automatic differentiation, the rest is written out: exact.
    bool hasHessian() const override { return true; }
    const std::vector<JacobianEntry>& hessianStructure() const override { return hessianStructure_; }
    void hessianValues(const Eigen::VectorXd& z, double sigma, const Eigen::VectorXd& lambda,
                       Eigen::VectorXd& values) const override;

    // Decoupled view: u = (v_0, h_0, ..., v_{N-1}, h_{N-1}), dof + 1 per stage.
    int controlCount() const override { return (d_ + 1) * n_; }
    Eigen::VectorXd initialControls() const override { return controlsOf(initialPoint()); }
    Eigen::VectorXd controlsOf(const Eigen::VectorXd& z) const override;
    int controlIndex(int j) const override { return v(j / (d_ + 1)) + j % (d_ + 1); }
    void expand(const Eigen::VectorXd& u, Eigen::VectorXd& z) const override;
    void pullBack(const Eigen::VectorXd& z, const Eigen::VectorXd& gradientZ, Eigen::VectorXd& gradientU) const override;
    int stageCount() const override { return n_; }
    int stageDof() const override { return d_; }
    int stageOffset(int k) const override { return stride_ * k; }
    bool isImplicitRow(int row) const override
    {
        return row < 2 * d_ || (row < 2 * d_ + 3 * d_ * n_ && (row - 2 * d_) % (3 * d_) < 2 * d_);
    }

    const PlanningRobot& robot() const { return *robot_; }
    /// The same robot, shared (a coarser copy of the problem uses it).
    std::shared_ptr<const PlanningRobot> sharedRobot() const { return robot_; }
    const TimeEnergySettings& settings() const { return settings_; }
    int intervals() const { return n_; }
    int dof() const { return d_; }
    /// Stage at which each passage point is enforced (resolved from the initial path when -1).
    const std::vector<int>& passageSamples() const { return passageSamples_; }

    /// The samples of z, with forces and energy; T = sum h.
    std::vector<PlannedSample> samples(const Eigen::VectorXd& z) const;
    double travelTime(const Eigen::VectorXd& z) const;
    /// sum h tau^T U tau + int w^T Q w dt: the weighted cost the paper's "Energy" column reports.
    double cost(const Eigen::VectorXd& z) const;
    /// J, the actuators' work along the trajectory (PlannedSample::work at the end).
    double work(const Eigen::VectorXd& z) const;

    // Variable layout: stage k < N holds [q(dof), w(dof), v(dof), h]; the last stage [q, w].
    int p(int k) const { return stride_ * k; }
    int w(int k) const { return stride_ * k + d_; }
    int v(int k) const { return stride_ * k + 2 * d_; }
    int h(int k) const { return stride_ * k + 3 * d_; }

    // Row layout: start (q, w), then per stage k < N its recursion rows (q, w) and force rows, the
    // target (q, w), the margins of every sample, the passages, T <= T_max (when set), the forces
    // at rest before the start and after arrival.
    int forceRow(int k) const { return 2 * d_ + 3 * d_ * k + 2 * d_; }
    int targetRow() const { return 2 * d_ + 3 * d_ * n_; }
    int marginRow(int k) const { return 4 * d_ + 3 * d_ * n_ + robot_->marginCount() * k; }
    int passageRow(int j) const { return marginRow(n_ + 1) + j; }
    /// First of the dof holding-force rows at rest: which = 0 before the start, 1 after arrival.
    int restRow(int which) const
    {
        return passageRow(static_cast<int>(settings_.passages.size())) + (settings_.maxTime > 0 ? 1 : 0) + which * d_;
    }
    int marginCount() const { return robot_->marginCount(); }

private:
    /// The actuator forces of every stage (and their Jacobians over (q, w, v) when asked): stage k < N
    /// at (q_k, w_k, v_k); entries N and N + 1 (atRestToo: the rows need them, the cost does not)
    /// hold the start and the target at rest (v = 0).
    struct StageForces {
        std::vector<Eigen::VectorXd> tau;
        std::vector<Eigen::MatrixXd> jacobian;
        /// Whose they are, when they hold every entry's Jacobian: the problem's instance number (0:
        /// none) and the point. The Hessian at that point takes tau and the Jacobians from here (a
        /// solver asks for it right after the evaluation there): the same values, computed once.
        std::uint64_t problem = 0;
        Eigen::VectorXd at;
    };
    void stageForces(const Eigen::VectorXd& z, bool withDerivatives, StageForces& forces, bool atRestToo = true) const;
    /// The stage forces an evaluation fills, kept per thread: their vectors keep their sizes from one
    /// evaluation to the next, so an evaluation allocates nothing per stage (a solver evaluates
    /// thousands of times; problems may be evaluated from several threads at once, each its own).
    static StageForces& scratchForces();
    /// This thread's stage forces when they are this problem's, with derivatives, at z; else null.
    const StageForces* forcesWithDerivativesAt(const Eigen::VectorXd& z) const;
    double objectiveOf(const Eigen::VectorXd& z, const StageForces& forces) const;
    void gradientOf(const Eigen::VectorXd& z, const StageForces& forces, Eigen::VectorXd& gradient) const;
    /// The weight of varpi(q_k) in the cost: h_k (integrated; 0 at the last sample) or 1 (per sample).
    double singularityWeight(const Eigen::VectorXd& z, int k) const;
    template <bool WithDerivatives, class Visit>
    void forEachConstraint(const Eigen::VectorXd& z, const StageForces& forces, Visit&& visit) const;
    void buildConstraintBounds();
    // The evaluations' finiteness checks (NonFiniteEvaluation.h). Inside the variable bounds the
    // model must be finite, so a NaN or an Inf there throws, naming the stage and the state.
    // Outside them it may not be (the PKM's legs cannot reach their rails beyond its workspace,
    // where the AL's decoupled trial points can land): the value is returned, and the solver's
    // line search backs off as it does from any rejected trial.
    void nonFinite(const Eigen::VectorXd& z, int stage, const std::string& quantity) const;
    bool withinBounds(const Eigen::VectorXd& z) const;
    int stageOfVariable(int index) const;
    /// The stage of a constraint row (-1 for T <= T_max, which sums them all) and what it bounds.
    int stageOfRow(int row) const;
    std::string rowQuantity(int row) const;
    void checkRows(const Eigen::VectorXd& z, const Eigen::VectorXd& values) const;
    void checkJacobian(const Eigen::VectorXd& z, const Eigen::VectorXd& values) const;

    /// This problem's number among all made in the process (never reused: a problem made where
    /// another was freed is not taken for it by StageForces).
    std::uint64_t instance_;
    std::shared_ptr<const PlanningRobot> robot_;
    TimeEnergySettings settings_;
    int n_, d_, stride_;
    std::vector<int> passageSamples_;
    Eigen::VectorXd gl_, gu_;
    std::vector<JacobianEntry> structure_;
    std::vector<JacobianEntry> hessianStructure_;
    Eigen::VectorXd zl_, zu_;  ///< the variable bounds, kept for withinBounds()
};

/// The problem for Khoukhi et al.'s (2005) PKM (Cartesian coordinates, slider forces).
class PlanarPkmTimeEnergyProblem final : public TimeEnergyProblem {
public:
    PlanarPkmTimeEnergyProblem(PlanarPkm pkm, TimeEnergySettings settings);
    const PlanarPkm& pkm() const;
};

}  // namespace variplan
