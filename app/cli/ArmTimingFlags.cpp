#include "cli/ArmTimingFlags.h"

#include "cli/CliError.h"
#include "cli/OptionValues.h"

namespace variplan::cli {

namespace {
const char* const kFlags[] = {"timing", "path-objective", "reachability-only", "max-joint-speed", "max-joint-acceleration"};
}  // namespace

QList<QCommandLineOption> armTimingOptions()
{
    return {
        {"timing", "Arm: passages (a joint-space motion through --passages IK configurations, default) or path (the IK\n"
                   "path itself timed: the end effector stays on it; al = VariPlan's barrier method, ipopt = Ipopt, on the\n"
                   "convex time-energy problem).", "passages|path"},
        {"path-objective", "Arm along the path (implies --timing path): time-energy (min sum h (iota + tau^T U tau), default)\n"
                           "or time-optimal (min T).", "time-energy|time-optimal"},
        {"reachability-only", "Arm along the path, time-optimal (implies both): TOPP-RA's two passes alone, no optimisation\n"
                              "(the fast mode; its greedy pass is 0.007 % slower than the optimum on seed000-circle, 2.3 % on the\n"
                              "square, whose corners it takes more slowly)."},
        {"max-joint-speed", "Arm: bound on every joint's speed, rad/s (default 0: none).", "RAD_S"},
        {"max-joint-acceleration", "Arm: bound on every joint's acceleration, rad/s^2 (default 0: none).", "RAD_S2"},
    };
}

bool anyArmTimingFlag(const QCommandLineParser& p)
{
    for (const char* flag : kFlags)
        if (p.isSet(flag)) return true;
    return false;
}

void applyArmTimingFlags(const QCommandLineParser& p, ArmPlanningOptions& o, std::initializer_list<const char*> jointSpaceOnly)
{
    if (p.isSet("max-joint-speed")) o.maxJointSpeed = numberOption(p, "max-joint-speed");
    if (p.isSet("max-joint-acceleration")) o.maxJointAcceleration = numberOption(p, "max-joint-acceleration");
    if (p.isSet("timing")) try {
        o.timing = armTimingFromString(p.value("timing").toStdString());
    } catch (const std::invalid_argument& e) {
        throw CliError(std::string("--timing: ") + e.what());
    }
    if (p.isSet("path-objective")) try {
        o.pathObjective = pathObjectiveFromString(p.value("path-objective").toStdString());
        if (!p.isSet("timing")) o.timing = ArmTiming::AlongPath;  // the objective only means something along the path
    } catch (const std::invalid_argument& e) {
        throw CliError(std::string("--path-objective: ") + e.what());
    }
    if (p.isSet("reachability-only")) {
        if (p.isSet("solver")) throw CliError("--reachability-only: TOPP-RA's passes alone, no solver: leave out --solver");
        o.reachabilityOnly = true;
        if (!p.isSet("path-objective")) o.pathObjective = PathObjective::TimeOptimal;
        if (!p.isSet("timing")) o.timing = ArmTiming::AlongPath;
    }
    if (o.timing == ArmTiming::AlongPath)
        for (const char* flag : jointSpaceOnly)
            if (p.isSet(flag))
                throw CliError(std::string("--") + flag + ": plans through passages only; along the path the path points are the grid "
                               "(and the timing has no N, passages, Q weight or AL options)");
}

}  // namespace variplan::cli
