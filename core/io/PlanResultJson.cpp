#include "io/PlanResultJson.h"

#include "io/JsonReader.h"

#include <QJsonArray>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace variplan {

namespace {

constexpr PlanStatus kStatuses[] = {PlanStatus::Optimal, PlanStatus::Acceptable, PlanStatus::MaxIterations,
                                    PlanStatus::Infeasible, PlanStatus::Failed, PlanStatus::Cancelled};

QJsonArray vectorToJson(const Eigen::VectorXd& v)
{
    QJsonArray a;
    // JSON has no NaN: a value the solver left undefined is written as null and read back as NaN.
    for (Eigen::Index i = 0; i < v.size(); ++i) a.append(std::isfinite(v[i]) ? QJsonValue(v[i]) : QJsonValue(QJsonValue::Null));
    return a;
}

Eigen::VectorXd vectorFromJson(const JsonReader& r, const char* key)
{
    if (!r.has(key)) return {};
    const QJsonArray a = r.array(key);
    Eigen::VectorXd v(a.size());
    for (qsizetype i = 0; i < a.size(); ++i) {
        if (a[i].isNull()) {
            v[i] = std::numeric_limits<double>::quiet_NaN();
        } else if (a[i].isDouble()) {
            v[i] = a[i].toDouble();
        } else {
            throw JsonFieldError(r.field(key) + "[" + std::to_string(i) + "]: expected a number");
        }
    }
    return v;
}

}  // namespace

PlanStatus planStatusFromString(const std::string& name)
{
    for (PlanStatus s : kStatuses)
        if (toString(s) == name) return s;
    throw std::invalid_argument("unknown plan status '" + name + "'");
}

QJsonObject planResultToJson(const PlanResult& r)
{
    QJsonArray history;
    for (const OuterIterationRecord& h : r.history)
        history.append(QJsonObject{{"outer", h.outer}, {"inner", h.inner}, {"evaluations", h.evaluations},
                                   {"objective", h.objective}, {"travel_time", h.travelTime}, {"cost", h.cost}, {"work", h.work},
                                   {"equality_violation", h.equalityViolation}, {"inequality_violation", h.inequalityViolation},
                                   {"penalty", h.penalty}, {"cpu_seconds", h.cpuSeconds}});
    // [solver, inner, objective, equality violation, inequality violation, coarse N] per report:
    // arrays, not objects, as a plan keeps hundreds of them.
    QJsonArray convergence;
    for (const ConvergenceRecord& c : r.convergence)
        convergence.append(QJsonArray{c.solver, c.inner, c.objective, c.equalityViolation, c.inequalityViolation, c.coarseIntervals});
    return QJsonObject{{"status", QString::fromStdString(toString(r.status))},
                       {"message", QString::fromStdString(r.message)},
                       {"method", QString::fromStdString(r.method)},
                       {"objective", r.objective},
                       {"equality_violation", r.equalityViolation},
                       {"inequality_violation", r.inequalityViolation},
                       {"iterations", r.iterations},
                       {"inner_iterations", r.innerIterations},
                       {"seconds", r.seconds},
                       {"final_penalty", r.finalPenalty},
                       {"z", vectorToJson(r.z)},
                       {"constraint_multipliers", vectorToJson(r.constraintMultipliers)},
                       {"bound_multipliers", vectorToJson(r.boundMultipliers)},
                       {"history", history},
                       {"convergence", convergence}};
}

PlanResult planResultFromJson(const QJsonObject& json, const std::string& key)
{
    const JsonReader r(json, key);
    PlanResult p;
    const std::string status = r.string("status");
    try {
        p.status = planStatusFromString(status);
    } catch (const std::invalid_argument& e) {
        throw JsonFieldError(r.field("status") + ": " + e.what());
    }
    p.message = r.string("message", "");
    p.method = r.string("method", "");
    p.objective = r.number("objective");
    p.equalityViolation = r.number("equality_violation", 0.0);
    p.inequalityViolation = r.number("inequality_violation", 0.0);
    p.iterations = r.integer("iterations", 0, 0, 1000000000);
    p.innerIterations = r.integer("inner_iterations", 0, 0, 2000000000);
    p.seconds = r.number("seconds", 0.0);
    p.finalPenalty = r.number("final_penalty", 0.0);
    p.z = vectorFromJson(r, "z");
    if (p.z.size() == 0) throw JsonFieldError(r.field("z") + ": missing (the solution is required)");
    p.constraintMultipliers = vectorFromJson(r, "constraint_multipliers");
    p.boundMultipliers = vectorFromJson(r, "bound_multipliers");
    const QJsonArray history = r.has("history") ? r.array("history") : QJsonArray();
    for (qsizetype i = 0; i < history.size(); ++i) {
        const std::string at = r.field("history") + "[" + std::to_string(i) + "]";
        if (!history[i].isObject()) throw JsonFieldError(at + ": expected an object");
        const JsonReader h(history[i].toObject(), at);
        OuterIterationRecord o;
        o.outer = h.integer("outer", 0, 0, 1000000000);
        o.inner = h.integer("inner", 0, 0, 2000000000);
        o.evaluations = h.integer("evaluations", 0, 0, 2000000000);
        o.objective = h.number("objective", 0.0);
        o.travelTime = h.number("travel_time", 0.0);
        o.cost = h.number("cost", 0.0);
        o.work = h.number("work", 0.0);
        o.equalityViolation = h.number("equality_violation", 0.0);
        o.inequalityViolation = h.number("inequality_violation", 0.0);
        o.penalty = h.number("penalty", 0.0);
        o.cpuSeconds = h.number("cpu_seconds", 0.0);
        h.rejectUnknownKeys();
        p.history.push_back(o);
    }
    const QJsonArray convergence = r.has("convergence") ? r.array("convergence") : QJsonArray();
    for (qsizetype i = 0; i < convergence.size(); ++i) {
        const std::string at = r.field("convergence") + "[" + std::to_string(i) + "]";
        const QJsonArray c = convergence[i].toArray();
        if (!convergence[i].isArray() || c.size() != 6 || !std::all_of(c.begin(), c.end(), [](const QJsonValue& v) { return v.isDouble(); }))
            throw JsonFieldError(at + ": expected [solver, inner, objective, equality violation, inequality violation, coarse N]");
        const int solver = c[0].toInt(-1);
        if (solver < 0 || solver > 2) throw JsonFieldError(at + "[0]: the solver is 0 (AL), 1 (Ipopt) or 2 (interior point)");
        p.convergence.push_back({solver, c[1].toInt(), c[2].toDouble(), c[3].toDouble(), c[4].toDouble(), c[5].toInt()});
    }
    r.rejectUnknownKeys();
    return p;
}

}  // namespace variplan
