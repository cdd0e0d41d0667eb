#include "project/SavedPlans.h"

#include "io/JsonReader.h"
#include "io/PlanResultJson.h"
#include "robots/RobotRegistry.h"

#include <QCryptographicHash>
#include <QJsonArray>

namespace variplan {

std::string inputsFingerprint(const Project& project)
{
    Project inputs = project;
    inputs.name.clear();
    inputs.description.clear();
    inputs.results = {};
    return QCryptographicHash::hash(QByteArray::fromStdString(projectJsonText(inputs)), QCryptographicHash::Sha256).toHex().toStdString();
}

SavedPlans savedPlans(const Project& project)
{
    SavedPlans saved;
    if (!project.results.contains("plans")) return saved;
    try {
        const JsonReader results(project.results, "results");
        const JsonReader plans = results.object("plans");
        (void)plans.object("inputs");
        try {
            saved.inputs = projectFromJson(project.results.value("plans").toObject().value("inputs").toObject());
        } catch (const std::exception& e) {
            throw JsonFieldError(plans.field("inputs") + ": " + e.what());
        }
        saved.compared = plans.boolean("compared", false);
        const QJsonArray runs = plans.array("runs");
        saved.shown = plans.integer("shown", -1, -1, static_cast<int>(runs.size()) - 1);
        for (qsizetype i = 0; i < runs.size(); ++i) {
            const std::string at = plans.field("runs") + "[" + std::to_string(i) + "]";
            if (!runs[i].isObject()) throw JsonFieldError(at + ": expected an object");
            const JsonReader run(runs[i].toObject(), at);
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
    } catch (const std::exception& e) {
        throw ScenarioError(e.what());
    }
    return saved;
}

void storePlans(Project& project, const SavedPlans& plans)
{
    project.results.remove("plans");
    if (plans.empty()) return;
    QJsonArray runs;
    for (const SavedPlan& p : plans.runs)
        runs.append(QJsonObject{{"robot", QString::fromStdString(p.robot)},
                                {"solver", QString::fromStdString(toString(p.solver))},
                                {"result", planResultToJson(p.result)}});
    Project inputs = plans.inputs;
    inputs.results = {};  // the inputs' own saved plans are not part of them
    project.results.insert("plans", QJsonObject{{"inputs", projectToJson(inputs)},
                                                {"shown", plans.shown},
                                                {"compared", plans.compared},
                                                {"runs", runs}});
}

}  // namespace variplan
