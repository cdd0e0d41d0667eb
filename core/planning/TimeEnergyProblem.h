#pragma once
// Seed 001's minimum time-energy, singularity-free planning problem for the planar PKM, on the
// decoupled discrete model (eq. 88-91/109): accelerations v_k and sampling periods h_k drive
//   p_{k+1} = p_k + h_k w_k + h_k^2/2 v_k,   w_{k+1} = w_k + h_k v_k,
// and the actuator forces follow from the dynamics, tau_k = tau(p_k, w_k, v_k) (M v + N + G
// mapped to the sliders, plus friction). Cost (eq. 84):
//   sum_k [h_k (tau_k^T U tau_k + iota) + int_0^h_k w(t)^T Q w(t) dt] + delta sum_k varpi(p_k),
// the kinetic term integrated exactly along the interval's constant acceleration (the paper's
// rectangle rule h_k w_k^T Q w_k rewards starting every interval at rest: measured, see README),
//   varpi = 1 / det(Jinv Jinv^T)  (grows without bound at a type-2 singularity).
// Posed simultaneously: states are variables and the recursion is an equality constraint, so the
// constraint Jacobian is sparse (each row touches one or two stages) and the same NLP feeds the
// augmented Lagrangian and Ipopt.

#include "model/PlanarPkm.h"
#include "planning/NlpProblem.h"

#include <string>
#include <vector>

namespace variplan {

struct TimeEnergyWeights {
    Eigen::Matrix2d U = 1e-4 * Eigen::Matrix2d::Identity();  ///< 1/(N^2 s) on actuator forces
    Eigen::Matrix2d Q = Eigen::Matrix2d::Identity();         ///< kg/s-ish weight on EE velocity^2
    double iota = 1.0;                                       ///< time weight (cost per second)
    double delta = 0.0;                                      ///< singularity-avoidance weight
    void validate() const;                                   ///< negative weights rejected by name
};

struct PassagePoint {
    Point2 position{0.0, 0.0};
    double tolerance = 1e-3;  ///< m, |p_k - position| <= tolerance
    int sample = -1;          ///< stage index it must be met at; -1 = chosen from the initial path
};

struct TimeEnergySettings {
    int intervals = 30;                 ///< N
    Point2 start{-0.7, -1.0};           ///< m, at rest
    Point2 target{0.7, -1.6};           ///< m, at rest
    double hMin = 0.005, hMax = 0.7;    ///< s (Table 1)
    double maxTime = 10.0;              ///< s, upper bound on sum h_k (<= 0: none)
    double maxSpeed = 0.0;              ///< m/s per axis, 0 = unbounded
    double maxAcceleration = 0.0;       ///< m/s^2 per axis, 0 = unbounded
    double type1Margin = 0.05;          ///< minimum leg elevation sine (0 = constraint off)
    double type2Margin = 0.05;          ///< minimum sine of the angle between legs (0 = off)
    std::vector<PassagePoint> passages;
    TimeEnergyWeights weights;
    /// Trapezoidal initial profile (Fig. 7): cruise speed and acceleration.
    double initialSpeed = 0.2, initialAcceleration = 2.0;
    void validate(const PlanarPkm& pkm) const;  ///< throws std::invalid_argument naming the field
};

/// One sample of a planned trajectory (SI).
struct PlannedSample {
    double t = 0.0, h = 0.0;  ///< h = 0 at the last sample
    Point2 p{0, 0};
    Eigen::Vector2d w{0, 0}, v{0, 0}, tau{0, 0};
    double energy = 0.0;      ///< sum of h tau^T U tau + int w^T Q w dt, cumulative
};

class PkmTimeEnergyProblem final : public DecoupledNlp {
public:
    PkmTimeEnergyProblem(PlanarPkm pkm, TimeEnergySettings settings);

    int variableCount() const override { return 7 * n_ + 4; }
    int constraintCount() const override { return static_cast<int>(gl_.size()); }
    void variableBounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const override;
    void constraintBounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const override;
    Eigen::VectorXd initialPoint() const override;
    double objective(const Eigen::VectorXd& z) const override;
    void objectiveGradient(const Eigen::VectorXd& z, Eigen::VectorXd& gradient) const override;
    void constraints(const Eigen::VectorXd& z, Eigen::VectorXd& values) const override;
    const std::vector<JacobianEntry>& jacobianStructure() const override { return structure_; }
    void jacobianValues(const Eigen::VectorXd& z, Eigen::VectorXd& values) const override;
    /// Every nonlinear term couples only the variables of one stage, so the Hessian of the
    /// Lagrangian is block diagonal (7 x 7 per stage, 2 x 2 for the last position); the blocks
    /// come from nested automatic differentiation, exact.
    bool hasHessian() const override { return true; }

    // Decoupled view: u = (v_0, h_0, ..., v_{N-1}, h_{N-1}), 3 per stage.
    int controlCount() const override { return 3 * n_; }
    Eigen::VectorXd initialControls() const override { return controlsOf(initialPoint()); }
    Eigen::VectorXd controlsOf(const Eigen::VectorXd& z) const override;
    int controlIndex(int j) const override { return v(j / 3) + j % 3; }
    void expand(const Eigen::VectorXd& u, Eigen::VectorXd& z) const override;
    void pullBack(const Eigen::VectorXd& z, const Eigen::VectorXd& gradientZ, Eigen::VectorXd& gradientU) const override;
    bool isImplicitRow(int row) const override { return row < 4 || (row < 4 + 6 * n_ && (row - 4) % 6 < 4); }
    const std::vector<JacobianEntry>& hessianStructure() const override { return hessianStructure_; }
    void hessianValues(const Eigen::VectorXd& z, double sigma, const Eigen::VectorXd& lambda,
                       Eigen::VectorXd& values) const override;

    const PlanarPkm& pkm() const { return pkm_; }
    const TimeEnergySettings& settings() const { return settings_; }
    int intervals() const { return n_; }
    /// Stage at which each passage point is enforced (resolved from the initial path when -1).
    const std::vector<int>& passageSamples() const { return passageSamples_; }

    /// The samples of z, with forces and energy; T = sum h.
    std::vector<PlannedSample> samples(const Eigen::VectorXd& z) const;
    double travelTime(const Eigen::VectorXd& z) const;
    /// sum h tau^T U tau + int w^T Q w dt: the paper's "Energy" column.
    double energy(const Eigen::VectorXd& z) const;

    // Variable layout: stage k < N holds [p(2), w(2), v(2), h]; the last stage [p(2), w(2)].
    static int p(int k) { return 7 * k; }
    static int w(int k) { return 7 * k + 2; }
    static int v(int k) { return 7 * k + 4; }
    static int h(int k) { return 7 * k + 6; }

private:
    template <class Visit>
    void forEachConstraint(const Eigen::VectorXd& z, Visit&& visit) const;
    void buildConstraintBounds();

    PlanarPkm pkm_;
    TimeEnergySettings settings_;
    int n_;
    std::vector<int> passageSamples_;
    int marginRowsPerStage() const;
    int marginRow(int k) const { return 8 + 6 * n_ + marginRowsPerStage() * k; }
    int passageRow(int j) const { return marginRow(n_ + 1) + j; }

    Eigen::VectorXd gl_, gu_;
    std::vector<JacobianEntry> structure_;
    std::vector<JacobianEntry> hessianStructure_;
};

}  // namespace variplan
