#include "cli/CommandLine.h"

#include "cli/CliError.h"
#include "cli/KinematicsCommand.h"
#include "cli/PlanCommand.h"
#include "cli/ReproduceCommand.h"
#include "cli/SolveCommand.h"
#include "cli/StudyCommand.h"
#include "io/ArmScenario.h"
#include "robots/RobotRegistry.h"

#include <QCoreApplication>
#include <QDir>

#include <algorithm>
#include <iostream>

namespace variplan::cli {

namespace {

const char* kUsage =
    "usage: variplan-cli COMMAND [options]\n"
    "\n"
    "Commands:\n"
    "  solve SCENARIO        IK along a scenario's path; writes a joints CSV and prints a summary\n"
    "  plan SCENARIO         minimum time-energy planning of any robot (seed 001's method; see scenarios)\n"
    "  kinematics ik|fk ...  the Gough-Stewart platform's leg lengths of a pose, or the pose of leg lengths\n"
    "  study PARAM SCENARIO  parameter study of the planning (iota, ee-mass, ...) as parallel jobs\n"
    "  reproduce TABLE       seed 000's table1, table2 or table3, or seed001-table2, beside ours\n"
    "  scenarios             list the built-in scenarios\n"
    "  export-scenario NAME FILE   save a built-in scenario as an editable JSON file\n"
    "\n"
    "Run 'variplan-cli COMMAND --help' for a command's options.\n"
    "Exit status: 0 success; 1 the solve failed; 2 invalid input; 3 cancelled (Ctrl+C).\n";

}  // namespace

int runCommandLine(const QStringList& args)
{
    if (args.size() < 2) throw CliError(std::string("no command given\n") + kUsage);
    const QString command = args[1];
    if (command == "--help" || command == "-h" || command == "help") {
        std::cout << kUsage;
        return 0;
    }
    if (command == "--version") {
        std::cout << "variplan-cli " << VARIPLAN_VERSION << "\n";
        return 0;
    }
    if (command == "solve") return runSolve(args);
    if (command == "plan") return runPlan(args);
    if (command == "study") return runStudy(args);
    if (command == "kinematics") return runKinematics(args);
    if (command == "reproduce") return runReproduce(args);
    if (command == "scenarios") {
        // Each robot's, with what runs on it (a robot planned along an IK path: solve too).
        for (const RegisteredRobot& r : registeredRobots()) {
            const auto robot = r.makeDefault();
            for (const auto& n : r.builtInNames()) {
                std::string alias;
                for (const auto& [former, name] : r.builtInAliases())
                    if (name == n) alias = "; also " + former;
                std::cout << n << "  (" << robot->title() << ": variplan-cli plan" << (robot->ikScenario() ? ", solve" : "") << alias << ")\n";
            }
        }
        // An installed VariPlan ships every built-in as an editable file beside the programs' prefix.
        const QDir installed(QCoreApplication::applicationDirPath() + "/../share/variplan/scenarios");
        if (installed.exists()) std::cout << "editable copies: " << QDir::cleanPath(installed.absolutePath()).toStdString() << "\n";
        return 0;
    }
    if (command == "export-scenario") {
        if (args.size() != 4) throw CliError("export-scenario: expected NAME FILE");
        const std::string name = args[2].toStdString();
        const RegisteredRobot* robot = robotWithBuiltIn(name);
        if (!robot) throw CliError("export-scenario: '" + name + "' is not a built-in (variplan-cli scenarios lists them)");
        robot->saveFile(*robot->load(name), args[3].toStdString());
        return 0;
    }
    throw CliError("unknown command '" + command.toStdString() + "'\n" + kUsage);
}


void checkCommandLine(const QStringList& args)
{
    if (args.size() < 2) throw CliError(std::string("no command given\n") + kUsage);
    const QString command = args[1];
    if (command == "solve") parseSolveRequest(args);
    else if (command == "plan") parsePlanRequest(args);
    else if (command == "study") parseStudyRequest(args);
    else if (command == "kinematics") parseKinematicsRequest(args);
    else if (command == "export-scenario") {
        if (args.size() != 4) throw CliError("export-scenario: expected NAME FILE");
    } else if (command != "reproduce" && command != "scenarios" && command != "--help" && command != "-h" && command != "help" &&
               command != "--version")
        throw CliError("unknown command '" + command.toStdString() + "'\n" + kUsage);
}

}  // namespace variplan::cli
