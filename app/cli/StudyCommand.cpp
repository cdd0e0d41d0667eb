#include "cli/StudyCommand.h"

#include "cli/RobotFlags.h"
#include "cli/CliError.h"
#include "cli/ProjectLoading.h"
#include "cli/ExitStatus.h"
#include "cli/OptionValues.h"
#include "cli/TextTable.h"
#include "io/FileIo.h"
#include "io/CsvNumber.h"
#include "studies/PlanningStudies.h"

#include <QCommandLineParser>
#include <algorithm>
#include <cmath>
#include <iostream>

namespace variplan::cli {

namespace {
/// The command's own flags; every other flag is a robot's (RobotCase::flags).
constexpr std::initializer_list<const char*> kStudyFlags = {"values", "solver", "intervals", "threads", "cold-start", "out"};
}  // namespace

std::optional<StudyRequest> parseStudyRequest(const QStringList& arguments)
{
    QCommandLineParser p;
    p.setApplicationDescription(
        "Parameter study of a planning problem as parallel jobs (one solve per value; identical results for any\n"
        "thread count). PARAMETER: iota (the time-energy Pareto front), ee-mass (the arm: its payload; the others:\n"
        "the end effector or platform), leg-mass, slider-mass (the planar PKM), torque-limit (the arm). SCENARIO: a\n"
        "project or scenario file, or a robot's built-in (variplan-cli scenarios lists them).");
    p.addHelpOption();
    p.addPositionalArgument("study", "The command.");
    p.addPositionalArgument("PARAMETER", "iota, ee-mass, leg-mass, slider-mass or torque-limit.");
    p.addPositionalArgument("SCENARIO", "A built-in planning scenario or a file.");
    p.addOptions({{"values", "Comma-separated values (default iota: 0.01,0.03,0.1,0.3,1,3,10; masses: 10,20,30,40;\n"
                             "torque-limit: 60,80,100,120,140).", "LIST"},
                  {"solver", "ipopt (default), interior-point (VariPlan's) or al.", "ipopt|interior-point|al"},
                  {"intervals", "Sampling intervals N (default 30).", "N"},
                  {"threads", "Parallel jobs (0 = one per core).", "N"},
                  {"cold-start", "AL: start every value from the kinematic initial solution (default: from the previous value's "
                                 "plan, in chains of 4 consecutive values run in parallel; results do not depend on --threads)."},
                  {"out", "Also write the table as CSV.", "FILE"}});
    p.addOptions(robotFlagOptions(kStudyFlags));
    if (parseOrShowHelp(p, arguments)) return std::nullopt;
    const QStringList pos = p.positionalArguments();
    if (pos.size() != 3) throw CliError("study: expected PARAMETER and SCENARIO (see variplan-cli study --help)");
    StudyRequest request;
    StudyParameter& parameter = request.parameter;
    Project& base = request.base;
    try {
        parameter = studyParameterFromString(pos[1].toStdString());
    } catch (const std::invalid_argument& e) {
        throw CliError(std::string("study: ") + e.what());
    }
    base = loadProjectToRun(pos[2].toStdString());  // ScenarioError: exit 2 naming the file and field
    applyRobotFlags(p, base, kStudyFlags);
    std::vector<double>& values = request.values;
    values = parameter == StudyParameter::Iota          ? std::vector<double>{0.01, 0.03, 0.1, 0.3, 1, 3, 10}
             : parameter == StudyParameter::TorqueLimit ? std::vector<double>{60, 80, 100, 120, 140}
                                                        : std::vector<double>{10, 20, 30, 40};
    if (p.isSet("values")) {
        try {
            values = parseStudyValues(p.value("values").toStdString());
        } catch (const std::invalid_argument& e) {
            throw CliError(std::string("--values: ") + e.what());
        }
    }
    try {
        request.solver = plannerKindFromString(p.isSet("solver") ? p.value("solver").toStdString() : "ipopt");
    } catch (const std::invalid_argument& e) {
        throw CliError(std::string("--solver: ") + e.what());
    }
    base.active().setIntervals(integerOption(p, "intervals", 2, 100000, base.active().intervals()));
    // A value the robot refuses is the flag's problem, said before any plan runs.
    if (validateProject(base).ok()) {
        StudySettings asked;
        asked.parameter = toString(parameter);
        asked.values = values;
        if (const std::string issue = studyValueIssue(base, asked); !issue.empty())
            throw CliError((p.isSet("values") ? "--values: " : "study: ") + issue);
    }
    request.threads = integerOption(p, "threads", 0, 1024, 0);
    request.warmStart = !p.isSet("cold-start");
    if (p.isSet("out")) request.out = p.value("out").toStdString();
    return request;
}

int executeStudy(const StudyRequest& request)
{
    const StudyParameter parameter = request.parameter;
    const Project& base = request.base;
    std::vector<StudyPoint> points;
    StudyOptions options;
    options.solver = request.solver;
    options.threads = request.threads;
    options.warmStart = request.warmStart;
    try {
        points = runProjectStudy(base, parameter, request.values, options);
    } catch (const std::invalid_argument& e) {
        throw CliError(std::string("study: ") + e.what());
    }
    const bool alongPath = !points.empty() && points.front().alongPath;
    const bool inner = request.solver == PlannerKind::AugmentedLagrangian && !alongPath;  // the AL's inner iterations (along the path: the barrier's Newton steps)
    const std::string force = "max |tau| " + base.active().forceUnit();
    TextTable t({toString(parameter), "status", "travel time s", "cost", "work J", "objective", force, "violation", "iterations", "inner"});
    for (const StudyPoint& pt : points) {
        t.addRow({format("%g", pt.parameter), toString(pt.status), fixedOrExponent(pt.travelTime, 6), fixedOrExponent(pt.cost, 6),
                  fixedOrExponent(pt.work, 3), format("%.8g", pt.objective), significantOrExponent(pt.maxForce, 4), format("%.1e", pt.maxViolation),
                  std::to_string(pt.iterations), inner ? std::to_string(pt.innerIterations) + (pt.warmStarted ? " (warm)" : "") : ""});
    }
    const std::string grid = alongPath ? "along the path" : "N = " + std::to_string(base.active().intervals());
    std::cout << "Study of " << toString(parameter) << " on " << activeCaseName(base) << " (" << grid << ", solver "
              << toString(request.solver) << ")\n" << t.render();
    if (!request.out.empty()) writeFileAtomically(request.out, studyCsvText(toString(parameter), points));
    // Like solve and plan: a study whose points did not all succeed exits 1, and says so.
    const auto failed = std::count_if(points.begin(), points.end(), [](const StudyPoint& pt) {
        return pt.status != PlanStatus::Optimal && pt.status != PlanStatus::Acceptable;
    });
    if (failed > 0) {
        std::cout << failed << " of " << points.size() << " points did not succeed (status column)\n";
        return kSolveFailed;
    }
    return kSuccess;
}

int runStudy(const QStringList& arguments)
{
    const std::optional<StudyRequest> request = parseStudyRequest(arguments);
    return request ? executeStudy(*request) : 0;
}

}  // namespace variplan::cli
