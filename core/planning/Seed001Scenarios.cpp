#include "planning/Seed001Scenarios.h"

#include <stdexcept>

namespace variplan {

std::vector<std::string> seed001CaseNames() { return {"seed001-line", "seed001-passage"}; }

PlanarPkmPlanningCase seed001Case(const std::string& name)
{
    PlanarPkmPlanningCase c;
    c.name = name;
    c.pkm = PlanarPkm::seed001();
    c.settings.intervals = 30;
    if (name == "seed001-line") return c;
    if (name == "seed001-passage") {
        c.settings.passages = {{Eigen::Vector2d(0.0, -1.4), 1e-3, -1},
                               {Eigen::Vector2d(0.4, -1.1), 1e-3, -1},
                               {Eigen::Vector2d(0.5, -1.0), 1e-3, -1}};
        return c;
    }
    std::string known;
    for (const auto& n : seed001CaseNames()) known += (known.empty() ? "" : ", ") + n;
    throw std::invalid_argument("unknown planning scenario '" + name + "' (built-ins: " + known + ")");
}

}  // namespace variplan
