#pragma once
// A built-in scenario's planning problem at N intervals, as `variplan-cli plan NAME --intervals N`
// poses it (the arm along its IK path, solved here): what the solver suites run on.

#include "io/ArmScenario.h"
#include "parallel/PathIkSolver.h"
#include "planning/TimeEnergyProblem.h"
#include "robots/CommandLineFlags.h"
#include "robots/RobotCase.h"
#include "robots/RobotRegistry.h"

#include <memory>
#include <string>

/// flags: the command line's, without their dashes ({"type2-condition", "leg-vertical"}).
inline std::shared_ptr<const variplan::TimeEnergyProblem> builtInProblem(const std::string& name, int intervals,
                                                                        const variplan::FlagValues& flags = {})
{
    std::unique_ptr<variplan::RobotCase> c = variplan::loadRobotCase(name);
    c->setIntervals(intervals);
    c->applyFlags(flags);
    if (const variplan::ArmScenario* s = c->ikScenario()) {
        variplan::PathIkSolver solver;
        const variplan::PathIkResult ik = solver.solve(s->arm, s->buildPath(), *s->makeSolver(), s->resolvedTrajectory());
        return c->planningProblem(&ik, nullptr);
    }
    return c->planningProblem(nullptr, nullptr);
}
