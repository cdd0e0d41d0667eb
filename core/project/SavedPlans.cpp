#include "project/SavedPlans.h"

#include "io/JsonReader.h"
#include "io/PlanResultJson.h"
#include "robots/RobotRegistry.h"

#include <QCryptographicHash>
#include <QJsonArray>
#include <QJsonDocument>

namespace variplan {

std::string inputsFingerprint(const Project& project)
{
    Project inputs = project;
    inputs.name.clear();
    inputs.description.clear();
    inputs.results = {};
    return QCryptographicHash::hash(QByteArray::fromStdString(projectJsonText(inputs)), QCryptographicHash::Sha256).toHex().toStdString();
}

std::string inputsFingerprint(const Project& project, const std::string& robot)
{
    // The robot's own sections and the planner: what a plan or a study of it is computed from (an
    // edit of another robot, the active robot or the name changes nothing of it).
    QJsonObject inputs{{"robot", QString::fromStdString(robot)}, {"planner", projectToJson(project).value("planner")}};
    for (const auto& c : project.cases())
        if (c->kind() == robot) c->writeSections(inputs);
    return QCryptographicHash::hash(QJsonDocument(inputs).toJson(QJsonDocument::Compact), QCryptographicHash::Sha256).toHex().toStdString();
}

namespace {
SavedPlans readGroup(const QJsonObject& json, const std::string& at)
{
    SavedPlans saved;
    const JsonReader plans(json, at);
    (void)plans.object("inputs");
    try {
        saved.inputs = projectFromJson(json.value("inputs").toObject());
    } catch (const std::exception& e) {
        throw JsonFieldError(plans.field("inputs") + ": " + e.what());
    }
    saved.compared = plans.boolean("compared", false);
    const QJsonArray runs = plans.array("runs");
    saved.shown = plans.integer("shown", -1, -1, static_cast<int>(runs.size()) - 1);
    for (qsizetype i = 0; i < runs.size(); ++i) {
        const std::string rat = plans.field("runs") + "[" + std::to_string(i) + "]";
        if (!runs[i].isObject()) throw JsonFieldError(rat + ": expected an object");
        const JsonReader run(runs[i].toObject(), rat);
        SavedPlan p;
        p.robot = run.string("robot");
        if (!findRobot(p.robot)) throw JsonFieldError(run.field("robot") + ": unknown robot kind '" + p.robot + "' (" + robotKindList() + ")");
        try {
            p.solver = plannerKindFromString(run.string("solver"));
        } catch (const std::invalid_argument& e) {
            throw JsonFieldError(run.field("solver") + ": " + e.what());
        }
        (void)run.object("result");  // there, and an object
        p.result = planResultFromJson(runs[i].toObject().value("result").toObject(), run.field("result"));
        run.rejectUnknownKeys();
        saved.runs.push_back(std::move(p));
    }
    plans.rejectUnknownKeys();
    return saved;
}

QJsonObject groupToJson(const SavedPlans& plans)
{
    QJsonArray runs;
    for (const SavedPlan& p : plans.runs)
        runs.append(QJsonObject{{"robot", QString::fromStdString(p.robot)},
                                {"solver", QString::fromStdString(toString(p.solver))},
                                {"result", planResultToJson(p.result)}});
    Project inputs = plans.inputs;
    inputs.results = {};  // the inputs' own saved plans are not part of them
    return QJsonObject{{"inputs", projectToJson(inputs)}, {"shown", plans.shown}, {"compared", plans.compared}, {"runs", runs}};
}
}  // namespace

std::vector<SavedPlans> savedPlans(const Project& project)
{
    std::vector<SavedPlans> out;
    if (!project.results.contains("plans")) return out;
    try {
        const QJsonValue plans = project.results.value("plans");
        if (plans.isObject()) {  // one group, as the first window that kept plans wrote it
            out.push_back(readGroup(plans.toObject(), "results.plans"));
        } else if (plans.isArray()) {
            const QJsonArray groups = plans.toArray();
            for (qsizetype i = 0; i < groups.size(); ++i) {
                const std::string at = "results.plans[" + std::to_string(i) + "]";
                if (!groups[i].isObject()) throw JsonFieldError(at + ": expected an object");
                out.push_back(readGroup(groups[i].toObject(), at));
            }
        } else {
            throw JsonFieldError("results.plans: expected an array");
        }
    } catch (const std::exception& e) {
        throw ScenarioError(e.what());
    }
    return out;
}

void storePlans(Project& project, const std::vector<SavedPlans>& groups)
{
    project.results.remove("plans");
    QJsonArray out;
    for (const SavedPlans& g : groups)
        if (!g.empty()) out.append(groupToJson(g));
    if (!out.isEmpty()) project.results.insert("plans", out);
}

}  // namespace variplan
