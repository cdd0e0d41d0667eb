// The window's robots: one line per registered robot (robots/RobotRegistry.cpp lists the core's).
#include "robots/FiveBarWorkbench.h"
#include "robots/GoughStewartWorkbench.h"
#include "robots/PlanarPkmWorkbench.h"
#include "robots/RobotRegistry.h"
#include "robots/SerialArmWorkbench.h"

#include <stdexcept>

namespace variplan::gui {

std::vector<std::unique_ptr<RobotWorkbench>> makeRobotWorkbenches(ProjectDocument& document)
{
    std::vector<std::unique_ptr<RobotWorkbench>> all;
    all.push_back(std::make_unique<SerialArmWorkbench>(document));
    all.push_back(std::make_unique<PlanarPkmWorkbench>(document));
    all.push_back(std::make_unique<GoughStewartWorkbench>(document));
    all.push_back(std::make_unique<FiveBarWorkbench>(document));
    // In the registry's order, one each: the robot chooser lists them so.
    const auto& registered = registeredRobots();
    if (all.size() != registered.size()) throw std::logic_error("a registered robot has no workbench (robots/RobotWorkbenches.cpp)");
    for (std::size_t i = 0; i < all.size(); ++i)
        if (all[i]->kind() != registered[i].kind) throw std::logic_error("the workbenches are not in the registry's order: " + all[i]->kind());
    return all;
}

}  // namespace variplan::gui
