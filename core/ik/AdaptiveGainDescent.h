#pragma once
// The parallel variational-IK paper's variational IK (eq. 3-7, List 1): steepest descent on the functional
// Phi(q) = E(q) + lambda g(q), q <- q - K dPhi/dq, with E the positional error and g an optional
// sub-performance index (eq. 4; SecondaryCriterion), K divided by a decrement factor whenever Phi
// increases (with no criterion: whenever the distance to the reference point increases, List 1).
// With the distance objective E = |x_ref - x| is an exact penalty: for lambda |dg/dq| below J's
// smallest singular value the minimiser reaches the point itself and lambda g is optimised in the
// null space, so the point is still met to max_error. The paper's experiments omit g; lambda is
// constant along the path here. The paper leaves several choices open; each is a named setting.

#include "ik/IkSolver.h"
#include "ik/SecondaryCriterion.h"

namespace variplan {

enum class GainPolicy {
    ResetPerPoint,  ///< every point starts at the initial K (K0)
    CarryOver,      ///< a point starts with the K the previous point of the same worker ended with
};
enum class OvershootPolicy {
    Keep,    ///< List 1 as written: the step that increased the error is kept, only K shrinks
    Reject,  ///< the step is undone, K shrinks and the iteration is retried from the old angles
};

enum class DescentObjective {
    SquaredError,  ///< eq. 5: E = |x_ref - x|^2, gradient -2 J^T e (steps shrink with the error)
    Distance,      ///< List 1, 2.1.1.5: E = |x_ref - x|, gradient -J^T e / |e| (steps of steady size:
                   ///< K has to shrink as the point is approached, as the paper describes)
};

/// The paper quotes K in millimetre units; this code works in metres. dE/dq scales with
/// length^2 for the squared error and with length for the distance, so
/// K_SI = K_mm * 1e6 (SquaredError) or K_mm * 1e3 (Distance).
double millimetreGainFactor(DescentObjective objective);
inline double gainFromMillimetreUnits(double kMillimetre, DescentObjective objective)
{
    return kMillimetre * millimetreGainFactor(objective);
}
inline double gainToMillimetreUnits(double kSI, DescentObjective objective)
{
    return kSI / millimetreGainFactor(objective);
}

struct AdaptiveGainOptions {
    double initialGain = 0.01;  ///< K0 in SI (rad/m for Distance, rad^2/m^2 for SquaredError); paper best 1e-5 mm units
    double decrementFactor = 3.5;   ///< K <- K / factor when the distance grows (paper best 3.5)
    double maxError = 1e-6;         ///< m, iterate while |x_ref - x| > maxError (not given in the paper)
    int maxIterations = 200000;     ///< per point; guards K0 too small to converge in reasonable time
    GainPolicy gainPolicy = GainPolicy::ResetPerPoint;
    OvershootPolicy overshootPolicy = OvershootPolicy::Keep;
    DescentObjective objective = DescentObjective::Distance;
    SecondaryCriterion criterion = SecondaryCriterion::None;  ///< g of eq. 3-4, inside the descent
    double criterionWeight = 1e-3;      ///< lambda (units of E per unit of g)
    /// rad: with a criterion, a point is done when it is met to max_error and a step moves the joints
    /// less than this (g no longer improves).
    double criterionTolerance = 1e-7;

    /// Throws std::invalid_argument naming the field.
    void validate() const;
};

class AdaptiveGainDescent final : public IkSolver {
public:
    explicit AdaptiveGainDescent(AdaptiveGainOptions options = {});
    std::string name() const override { return "adaptive-gain"; }
    double tolerance() const override { return options_.maxError; }
    const AdaptiveGainOptions& options() const { return options_; }

protected:
    void iterate(const SerialArm& arm, const Point2& target, const IkWarmStart& start,
                 IkWorkspace& workspace, IkResult& r, int iterationCap) const override;

private:
    AdaptiveGainOptions options_;
};

}  // namespace variplan
