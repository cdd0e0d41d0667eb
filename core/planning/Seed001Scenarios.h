#pragma once
// Khoukhi et al.'s (2005) case studies as ready-made planning set-ups (robot + settings). The paper's weights
// cannot be recovered (see shared/spec/seed-001-pkm-time-energy.md); ours are U = 1e-4 I,
// Q = I, iota = 1, delta = 0, stated with every result.

#include "planning/TimeEnergyProblem.h"

#include <string>
#include <vector>

namespace variplan {

struct PlanarPkmPlanningCase {
    std::string name;
    PlanarPkm pkm;
    TimeEnergySettings settings;
};

/// "pkm-line": (-0.7, -1.0) -> (0.7, -1.6) m at rest; "pkm-passage": the same through
/// (0.0, -1.4), (0.4, -1.1), (0.5, -1.0) m with a 1 mm tolerance -- the paper's two cases. Their
/// former names, "seed001-line" and "seed001-passage", are aliases. Throws std::invalid_argument.
PlanarPkmPlanningCase seed001Case(const std::string& nameOrAlias);
std::vector<std::string> seed001CaseNames();
/// (alias, name) pairs.
const std::vector<std::pair<std::string, std::string>>& seed001CaseAliases();

}  // namespace variplan
