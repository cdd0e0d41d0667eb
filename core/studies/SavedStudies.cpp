#include "studies/SavedStudies.h"

#include "io/JsonReader.h"
#include "io/PlanResultJson.h"
#include "io/PlannerSettings.h"
#include "io/ScenarioFiles.h"
#include "project/SavedPlans.h"
#include "robots/RobotRegistry.h"

#include <QJsonArray>
#include <limits>

namespace variplan {

namespace {

QJsonObject pointToJson(const StudyPoint& p)
{
    return QJsonObject{{"value", p.parameter},
                       {"status", QString::fromStdString(toString(p.status))},
                       {"message", QString::fromStdString(p.message)},
                       {"travel_time", p.travelTime},
                       {"cost", p.cost},
                       {"work", p.work},
                       {"objective", p.objective},
                       {"max_violation", p.maxViolation},
                       {"max_force", p.maxForce},
                       {"iterations", p.iterations},
                       {"inner_iterations", p.innerIterations},
                       {"warm_started", p.warmStarted},
                       {"along_path", p.alongPath}};
}

StudyPoint pointFromJson(const JsonReader& r)
{
    StudyPoint p;
    p.parameter = r.number("value");
    try {
        p.status = planStatusFromString(r.string("status"));
    } catch (const std::invalid_argument& e) {
        r.fail("status", e.what());
    }
    p.message = r.string("message", "");  // (studies saved before 2026-12-25 have none)
    p.travelTime = r.number("travel_time");
    p.cost = r.number("cost");
    p.work = r.number("work");
    p.objective = r.number("objective");
    p.maxViolation = r.number("max_violation");
    p.maxForce = r.number("max_force");
    constexpr int kMax = std::numeric_limits<int>::max();
    p.iterations = r.integer("iterations", 0, 0, kMax);
    p.innerIterations = r.integer("inner_iterations", 0, 0, kMax);
    p.warmStarted = r.boolean("warm_started", false);
    p.alongPath = r.boolean("along_path", false);
    r.rejectUnknownKeys();
    return p;
}

}  // namespace

std::string studyInputsFingerprint(const Project& project, const std::string& robot, const StudySettings& settings)
{
    if (settings.values.empty()) return inputsFingerprint(project, robot);
    Project base = project;
    try {
        base.robotCase(robot).setStudyParameter(settings.parameter, settings.values.front());
    } catch (const std::exception&) {
        return inputsFingerprint(project, robot);  // a parameter the robot does not have: nothing to leave out
    }
    return inputsFingerprint(base, robot);
}

std::vector<SavedStudy> savedStudies(const Project& project)
{
    std::vector<SavedStudy> out;
    if (!project.results.contains("studies")) return out;
    try {
        const JsonReader results(project.results, "results");
        const QJsonArray studies = results.array("studies");
        for (qsizetype i = 0; i < studies.size(); ++i) {
            const std::string at = results.field("studies") + "[" + std::to_string(i) + "]";
            if (!studies[i].isObject()) throw JsonFieldError(at + ": expected an object");
            const QJsonObject json = studies[i].toObject();
            const JsonReader r(json, at);
            SavedStudy s;
            (void)r.object("inputs");
            try {
                s.inputs = projectFromJson(json.value("inputs").toObject());
            } catch (const std::exception& e) {
                throw JsonFieldError(r.field("inputs") + ": " + e.what());
            }
            StudyRun& run = s.run;
            run.robot = r.string("robot");
            if (!findRobot(run.robot)) r.fail("robot", "unknown robot kind '" + run.robot + "' (" + robotKindList() + ")");
            run.settings.parameter = r.string("parameter");
            try {
                (void)studyParameterFromString(run.settings.parameter);
            } catch (const std::invalid_argument& e) {
                r.fail("parameter", e.what());
            }
            try {
                run.settings.solver = plannerKindFromString(r.string("solver"));
            } catch (const std::invalid_argument& e) {
                r.fail("solver", e.what());
            }
            run.axis = r.string("axis");
            const QJsonArray values = r.array("values");
            if (values.isEmpty() || values.size() > static_cast<qsizetype>(kMaxStudyValues))
                r.fail("values", "expected 1 .. " + std::to_string(kMaxStudyValues) + " numbers");
            for (qsizetype k = 0; k < values.size(); ++k) {
                if (!values[k].isDouble()) throw JsonFieldError(r.field("values") + "[" + std::to_string(k) + "]: expected a number");
                run.settings.values.push_back(values[k].toDouble());
            }
            run.settings.warmStart = r.boolean("warm_start", true);
            run.cancelled = r.boolean("cancelled", false);
            const QJsonArray points = r.array("points");
            std::size_t next = 0;  // the points follow the values (a cancelled study lacks some)
            for (qsizetype k = 0; k < points.size(); ++k) {
                const std::string pat = r.field("points") + "[" + std::to_string(k) + "]";
                if (!points[k].isObject()) throw JsonFieldError(pat + ": expected an object");
                run.points.push_back(pointFromJson(JsonReader(points[k].toObject(), pat)));
                while (next < run.settings.values.size() && run.settings.values[next] != run.points.back().parameter) ++next;
                if (next++ == run.settings.values.size())
                    throw JsonFieldError(pat + ".value: not one of the study's values, in their order");
            }
            r.rejectUnknownKeys();
            out.push_back(std::move(s));
        }
    } catch (const std::exception& e) {
        throw ScenarioError(e.what());
    }
    return out;
}

void storeStudies(Project& project, const std::vector<SavedStudy>& studies)
{
    project.results.remove("studies");
    if (studies.empty()) return;
    QJsonArray out;
    for (const SavedStudy& s : studies) {
        const StudyRun& run = s.run;
        Project inputs = s.inputs;
        inputs.results = {};  // the inputs' own saved results are not part of them
        QJsonArray values, points;
        for (const double v : run.settings.values) values.append(v);
        for (const StudyPoint& p : run.points) points.append(pointToJson(p));
        out.append(QJsonObject{{"inputs", projectToJson(inputs)},
                               {"robot", QString::fromStdString(run.robot)},
                               {"parameter", QString::fromStdString(run.settings.parameter)},
                               {"axis", QString::fromStdString(run.axis)},
                               {"values", values},
                               {"solver", QString::fromStdString(toString(run.settings.solver))},
                               {"warm_start", run.settings.warmStart},
                               {"cancelled", run.cancelled},
                               {"points", points}});
    }
    project.results.insert("studies", out);
}

}  // namespace variplan
