#include "FuzzTargets.h"

#include "dynamics/TimedJointTrajectory.h"
#include "io/CsvNumber.h"
#include "io/GoughStewartScenario.h"
#include "io/JointCsv.h"
#include "io/PlanarPkmScenario.h"
#include "project/Project.h"
#include "io/ArmScenario.h"
#include "parallel/PathIkSolver.h"
#include "path/PathShapes.h"
#include "robots/GoughStewartCase.h"
#include "robots/PlanarPkmCase.h"
#include "robots/SerialArmCase.h"

#include <QJsonDocument>

namespace variplan::fuzz {

const std::vector<FuzzTarget>& fuzzTargets()
{
    static const std::vector<FuzzTarget> targets{
        {"scenario-json", fuzzScenarioJson},   {"planning-scenario-json", fuzzPlanningScenarioJson},
        {"hexapod-scenario-json", fuzzHexapodScenarioJson}, {"project-json", fuzzProjectJson},
        {"path-csv", fuzzPathCsv},             {"joint-csv", fuzzJointCsv},
        {"command-line", fuzzCommandLine},     {"legal-options", fuzzLegalOptions},
    };
    return targets;
}

namespace {

std::string jsonText(const QJsonObject& o) { return QJsonDocument(o).toJson().toStdString(); }

std::vector<SeedInput> scenarioSeeds()
{
    std::vector<SeedInput> seeds;
    for (const std::string& name : armScenarioNames()) seeds.push_back({name + ".json", jsonText(armScenarioToJson(loadArmScenario(name)))});
    ArmScenario polyline = loadArmScenario("seed000-square");
    polyline.pathSpec.type = "polyline";
    polyline.pathSpec.vertices = {{0.2, 0.4}, {0.4, 0.45}, {0.3, 0.6}};
    polyline.pathSpec.count = 50;
    polyline.method = IkMethod::Newton;
    seeds.push_back({"polyline-newton.json", jsonText(armScenarioToJson(polyline))});
    ArmScenario line = loadArmScenario("seed000-circle");
    line.pathSpec.type = "line";
    line.pathSpec.from = {0.2, 0.4};
    line.pathSpec.to = {0.5, 0.5};
    line.pathSpec.count = 20;
    seeds.push_back({"line.json", jsonText(armScenarioToJson(line))});
    return seeds;
}

std::string pathCsvText(const Path& path)
{
    std::string text = "# a path of " + std::to_string(path.size()) + " points\nx,y\n";
    for (const Point2& p : path.points) text += formatDouble(p.x()) + "," + formatDouble(p.y()) + "\n";
    return text;
}

std::vector<SeedInput> jointCsvSeeds()
{
    ArmScenario s = loadArmScenario("seed000-square");
    s.method = IkMethod::Newton;
    s.pathSpec.count = 12;
    const Path path = s.buildPath();
    const PathIkResult r = PathIkSolver().solve(s.arm, path, *s.makeSolver(), s.resolvedTrajectory());
    JointCsvOptions plain;
    JointCsvOptions noWorker;
    noWorker.workerColumn = false;
    JointCsvOptions timed;
    timed.dt = 0.1;
    const TimedDynamics dynamics = timedJointDynamics(s.arm, r.joints, timed.dt);
    timed.dynamics = &dynamics;
    return {{"square-12-joints.csv", jointCsvText(path, r, plain)},
            {"square-12-joints-no-worker.csv", jointCsvText(path, r, noWorker)},
            {"square-12-joints-timed.csv", jointCsvText(path, r, timed)}};
}

}  // namespace

std::vector<SeedInput> seedInputs(std::string_view target)
{
    if (target == "scenario-json") return scenarioSeeds();
    if (target == "planning-scenario-json") {
        std::vector<SeedInput> seeds;
        for (const std::string& name : seed001CaseNames()) seeds.push_back({name + ".json", jsonText(planarPkmCaseToJson(seed001Case(name)))});
        return seeds;
    }
    if (target == "hexapod-scenario-json") {
        std::vector<SeedInput> seeds;
        for (const std::string& name : goughStewartCaseNames()) seeds.push_back({name + ".json", jsonText(goughStewartCaseToJson(goughStewartCase(name)))});
        return seeds;
    }
    if (target == "project-json") {
        std::vector<SeedInput> seeds;
        for (const std::string& name : armScenarioNames())
            seeds.push_back({name + ".variplan.json", projectJsonText(Project::of(SerialArmCase(loadArmScenario(name))))});
        for (const std::string& name : seed001CaseNames())
            seeds.push_back({name + ".variplan.json", projectJsonText(Project::of(PlanarPkmCase(seed001Case(name))))});
        for (const std::string& name : goughStewartCaseNames())
            seeds.push_back({name + ".variplan.json", projectJsonText(Project::of(GoughStewartCase(goughStewartCase(name))))});
        return seeds;
    }
    if (target == "path-csv")
        return {{"square-16.csv", pathCsvText(squarePath({0.3, 0.5}, 0.2, 16))},
                {"line-5.csv", pathCsvText(linePath({0.1, 0.2}, {0.4, -0.3}, 5))}};
    if (target == "joint-csv") return jointCsvSeeds();
    if (target == "legal-options")  // choices: the robot, N, then (alongside?, value) per option; see LegalOptionsTarget.cpp
        return {{"arm-defaults.bin", std::string(1, '\0')},
                {"pkm-defaults.bin", std::string(1, '\1')},
                {"hexapod-defaults.bin", std::string(1, '\2')},
                {"hexapod-actuator-friction.bin", std::string("\2\0\0\0\0\0\1\0\1", 9)}};
    if (target == "command-line")
        return {{"solve.txt", "solve\nseed000-circle\n--method\nnewton\n--threads\n2\n--out\n-"},
                {"solve-seed.txt", "solve\nseed000-square\n--k0-mm\n1e-5\n--decrement\n3.5\n--criterion\njoint-centre\n--lambda\n0.1\n--duration\n2"},
                {"plan-line.txt", "plan\nseed001-line\n--intervals\n10\n--solver\nipopt\n--u\n1e-4\n--iota\n2"},
                {"plan-passage.txt", "plan\nseed001-passage\n--inner\nlbfgs\n--preconditioner\ndiagonal\n--delta\n1\n--type2-condition\nleg-vertical"},
                {"plan-hexapod.txt", "plan\nseed001-hexapod\n--delta\n1\n--delta-form\nper-sample\n--ee-mass\n30\n--continuation\n10"},
                {"plan-arm.txt", "plan\nseed000-square\n--passages\n2\n--passage-tolerance\n1e-3\n--torque-limit\n50\n--initial"},
                {"study.txt", "study\niota\nseed001-line\n--values\n0.1,1,10\n--solver\nal\n--threads\n2"},
                {"kinematics-ik.txt", "kinematics\nik\n--pose\n0,0,1,0,0,0.1"},
                {"kinematics-zyz.txt", "kinematics\nik\n--position\n0,0,1.05\n--zyz\n0.1,0.2,-0.1"},
                {"kinematics-fk.txt", "kinematics\nfk\n--legs\n1.13,1.13,1.13,1.13,1.13,1.13\n--guess\n0,0,1,0,0,0"},
                {"export.txt", "export-scenario\nseed001-line\nline.json"},
                {"help.txt", "plan\n--help"}};
    return {};
}

}  // namespace variplan::fuzz
