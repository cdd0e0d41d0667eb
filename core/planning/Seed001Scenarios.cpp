#include "planning/Seed001Scenarios.h"

#include <stdexcept>

namespace variplan {

std::vector<std::string> seed001CaseNames() { return {"pkm-line", "pkm-passage"}; }

const std::vector<std::pair<std::string, std::string>>& seed001CaseAliases()
{
    static const std::vector<std::pair<std::string, std::string>> aliases{{"seed001-line", "pkm-line"}, {"seed001-passage", "pkm-passage"}};
    return aliases;
}

PlanarPkmPlanningCase seed001Case(const std::string& nameOrAlias)
{
    std::string name = nameOrAlias;
    for (const auto& [alias, canonical] : seed001CaseAliases())
        if (name == alias) name = canonical;
    PlanarPkmPlanningCase c;
    c.name = name;
    c.pkm = PlanarPkm::seed001();
    c.settings.intervals = 30;
    if (name == "pkm-line") return c;
    if (name == "pkm-passage") {
        c.settings.passages = {{Eigen::Vector2d(0.0, -1.4), 1e-3, -1},
                               {Eigen::Vector2d(0.4, -1.1), 1e-3, -1},
                               {Eigen::Vector2d(0.5, -1.0), 1e-3, -1}};
        return c;
    }
    std::string known;
    for (const auto& n : seed001CaseNames()) known += (known.empty() ? "" : ", ") + n;
    throw std::invalid_argument("unknown planning scenario '" + nameOrAlias + "' (built-ins: " + known + ")");
}

}  // namespace variplan
