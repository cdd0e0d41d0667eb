#include "io/ProjectOptions.h"

#include <QJsonArray>
#include <QString>
#include <QStringList>
#include <functional>
#include <stdexcept>

namespace variplan {

namespace {
std::vector<QJsonValue> names(std::initializer_list<const char*> list)
{
    std::vector<QJsonValue> out;
    for (const char* n : list) out.emplace_back(QString::fromLatin1(n));
    return out;
}
const std::vector<QJsonValue> kBoolean{QJsonValue(false), QJsonValue(true)};

/// Options both PKMs (the planar one and the Gough-Stewart platform) share, under `section`.
void parallelMachineOptions(std::vector<ProjectOption>& out, const std::string& section)
{
    out.push_back({section + ".robot.actuator.enabled", kBoolean, {}, true});
    out.push_back({section + ".robot.friction.enabled", kBoolean, {}, true});
    out.push_back({section + ".planning.weights.delta_form", names({"integrated", "per-sample"}),
                   {{section + ".planning.weights.delta", QJsonValue(0.01)}}});
}

void plannerOptions(std::vector<ProjectOption>& out)
{
    out.push_back({"planner.solver", names({"al", "ipopt"})});
    out.push_back({"planner.al.inner", names({"ddp", "lbfgs"})});
    out.push_back({"planner.al.preconditioner", names({"newton", "diagonal", "none"}), {{"planner.al.inner", QJsonValue("lbfgs")}}});
    // Continuation is a count whose 0 switches it off: the switch is what is tested here.
    out.push_back({"planner.al.continuation_intervals", {QJsonValue(10), QJsonValue(0)}});
    out.push_back({"planner.ipopt.limited_memory_hessian", kBoolean});
}
}  // namespace

std::vector<ProjectOption> projectOptions(ProjectRobot robot)
{
    std::vector<ProjectOption> out;
    switch (robot) {
    case ProjectRobot::SerialArm: {
        const std::vector<QJsonValue> criteria = names({"none", "joint-centre", "manipulability", "potential-energy"});
        out.push_back({"arm.solver.method", names({"seed", "newton"})});
        out.push_back({"arm.solver.seed.objective", names({"distance", "squared-error"}), {{"arm.solver.method", QJsonValue("seed")}}});
        out.push_back({"arm.solver.seed.gain_policy", names({"reset", "carry"}), {{"arm.solver.method", QJsonValue("seed")}}});
        out.push_back({"arm.solver.seed.overshoot", names({"keep", "reject"}), {{"arm.solver.method", QJsonValue("seed")}}});
        out.push_back({"arm.solver.seed.criterion", criteria, {{"arm.solver.method", QJsonValue("seed")}}});
        out.push_back({"arm.solver.newton.criterion", criteria, {{"arm.solver.method", QJsonValue("newton")}}});
        out.push_back({"arm.trajectory.scheme", names({"chunked", "seed-dynamic"})});
        out.push_back({"arm.trajectory.warm_start", names({"auto", "previous", "initial"})});
        out.push_back({"arm_planning.timing", names({"passages", "path"})});
        out.push_back({"arm_planning.path_objective", names({"time-energy", "time-optimal"}), {{"arm_planning.timing", QJsonValue("path")}}});
        out.push_back({"arm_planning.reachability_only", {QJsonValue(false), QJsonValue(true)},
                       {{"arm_planning.timing", QJsonValue("path")}, {"arm_planning.path_objective", QJsonValue("time-optimal")}}});
        break;
    }
    case ProjectRobot::Pkm:
        parallelMachineOptions(out, "pkm");
        out.push_back({"pkm.planning.type2_condition", names({"legs-parallel", "leg-vertical"})});
        break;
    case ProjectRobot::Hexapod: parallelMachineOptions(out, "hexapod"); break;
    }
    plannerOptions(out);
    return out;
}

const std::vector<std::pair<std::string, std::string>>& projectOptionExemptions()
{
    static const std::vector<std::pair<std::string, std::string>> exempt{
        {"format", "the document's kind"},
        {"name", "free text"},
        {"description", "free text"},
        {"robot_kind", "which robot is active: the matrix runs every robot"},
        {"arm.format", "the section's kind"},
        {"arm.name", "free text"},
        {"arm.description", "free text"},
        {"arm.robot.type", "fixed per section"},
        {"arm.robot.name", "free text"},
        {"arm.path.type", "the path's shape, each with fields of its own (test_paths, test_io cover every shape)"},
        {"arm.path.closed", "polyline and csv paths only; test_paths covers it"},
        {"arm.path.file", "a file name"},
        {"pkm.format", "the section's kind"},
        {"pkm.name", "free text"},
        {"pkm.robot.type", "fixed per section"},
        {"pkm.robot.name", "free text"},
        {"hexapod.format", "the section's kind"},
        {"hexapod.name", "free text"},
        {"hexapod.robot.type", "fixed per section"},
        {"hexapod.robot.name", "free text"},
    };
    return exempt;
}

QJsonObject withField(QJsonObject json, const std::string& key, const QJsonValue& value)
{
    const QStringList parts = QString::fromStdString(key).split('.');
    // Recursive copy-on-write down the path: QJsonObject/QJsonArray are values.
    std::function<QJsonValue(const QJsonValue&, int)> set = [&](const QJsonValue& node, int i) -> QJsonValue {
        if (i == parts.size()) return value;
        const QString& part = parts[i];
        if (node.isArray()) {
            bool ok = false;
            const int index = part.toInt(&ok);
            QJsonArray a = node.toArray();
            if (!ok || index < 0 || index >= a.size()) throw std::invalid_argument(key + ": no element " + part.toStdString());
            a[index] = set(a[index], i + 1);
            return a;
        }
        if (!node.isObject()) throw std::invalid_argument(key + ": '" + parts[i - 1].toStdString() + "' is not an object");
        QJsonObject o = node.toObject();
        if (i + 1 < parts.size() && !o.contains(part)) o[part] = QJsonObject{};
        o[part] = set(o[part], i + 1);
        return o;
    };
    return set(json, 0).toObject();
}

}  // namespace variplan
