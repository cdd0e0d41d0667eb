#include "project/ProjectOptions.h"

#include "robots/RobotRegistry.h"

#include <QJsonArray>
#include <QString>
#include <QStringList>
#include <functional>
#include <stdexcept>

namespace variplan {

std::vector<ProjectOption> projectOptions(const RobotCase& robot)
{
    std::vector<ProjectOption> out = robot.options();
    out.push_back({"planner.solver", optionNames({"al", "interior-point", "ipopt"})});
    out.push_back({"planner.al.inner", optionNames({"ddp", "lbfgs"})});
    out.push_back({"planner.al.preconditioner", optionNames({"newton", "diagonal", "none"}), {{"planner.al.inner", QJsonValue("lbfgs")}}});
    // Continuation is a count whose 0 switches it off: the switch is what is tested here.
    out.push_back({"planner.al.continuation_intervals", {QJsonValue(10), QJsonValue(0)}});
    out.push_back({"planner.ipopt.limited_memory_hessian", booleanOption()});
    return out;
}

const std::vector<OptionExemption>& projectOptionExemptions()
{
    static const std::vector<OptionExemption> exempt = [] {
        std::vector<OptionExemption> out{
            {"format", "the document's kind"},
            {"name", "free text"},
            {"description", "free text"},
            {"robot_kind", "which robot is active: the matrix runs every robot"},
        };
        for (const RegisteredRobot& r : registeredRobots())
            for (OptionExemption& e : r.makeDefault()->optionExemptions()) out.push_back(std::move(e));
        return out;
    }();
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
