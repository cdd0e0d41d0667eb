#pragma once
// The parallel variational-IK paper's sub-performance index g(q) (eq. 4), minimised in the null space of the Jacobian by
// the Newton solver with weight lambda. Each criterion is a value and an exact gradient.

#include "model/SerialArm.h"

#include <Eigen/Core>
#include <string>

namespace variplan {

enum class SecondaryCriterion {
    None,
    JointCentre,     ///< g = 1/2 sum ((q_i - c_i) / half-range_i)^2: stay near the middle of the limits
    Manipulability,  ///< g = -sqrt(det J J^T): keep away from singular configurations
    PotentialEnergy, ///< g = sum m_i g y_com,i (+ payload): J, keep the links low
};

std::string toString(SecondaryCriterion c);
/// Throws std::invalid_argument for an unknown name.
SecondaryCriterion secondaryCriterionFromString(const std::string& name);

double criterionValue(SecondaryCriterion c, const SerialArm& arm, const Eigen::VectorXd& q);
/// Writes dg/dq into `gradient` (resized to n).
void criterionGradient(SecondaryCriterion c, const SerialArm& arm, const Eigen::VectorXd& q,
                       Eigen::VectorXd& gradient);

}  // namespace variplan
