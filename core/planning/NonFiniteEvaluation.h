#pragma once
// The planning problem's evaluations check what they compute: the first NaN or Inf in a force,
// a Jacobian, a Hessian or the cost stops the solve with this error, which names the robot, the
// stage, the quantity and the state there. Without it a solver only learns "invalid number"
// (Ipopt's return code 11) or silently rejects every step (the AL's line search), and the user
// is left with "likely infeasible" for what is a defect of the model.

#include <stdexcept>
#include <string>

namespace variplan {

class NonFiniteEvaluation : public std::runtime_error {
public:
    NonFiniteEvaluation(const std::string& message, int stage, std::string quantity)
        : std::runtime_error(message), stage_(stage), quantity_(std::move(quantity))
    {
    }
    /// Stage index k (0 .. N), or -1 when the quantity belongs to no one stage.
    int stage() const { return stage_; }
    /// "force", "force Jacobian", "force Hessian", "cost", ...
    const std::string& quantity() const { return quantity_; }

private:
    int stage_;
    std::string quantity_;
};

}  // namespace variplan
