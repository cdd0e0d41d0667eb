// The legal-option matrix: every boolean and enumerated option the project format declares
// (project/ProjectOptions.h) switched one value at a time on each robot's built-in scenario, and all the
// physical options (actuator, friction) on together, planned with each solver at a small N. Each
// run succeeds or ends with an honest, specific status (iteration limit, infeasible), never a
// numeric breakdown (Failed, a non-finite value, an Ipopt error code); a usable plan is finite and
// feasible. A second test checks that the registry is complete: every boolean or named choice in
// the project documents is declared or exempted with a reason.
#include "project/Project.h"
#include "project/ProjectOptions.h"
#include "robots/RobotRegistry.h"
#include "run/ProjectRuns.h"
#include "robots/GoughStewartCase.h"
#include "robots/PlanarPkmCase.h"
#include "robots/SerialArmCase.h"

#include <QJsonArray>
#include <QtTest>

#include <set>

using namespace variplan;
Q_DECLARE_METATYPE(variplan::PlannerKind)
Q_DECLARE_METATYPE(QJsonObject)

namespace {
/// The built-in scenario of each robot, made small: N = 10 (the hexapod 4: its nested-AD kernels
/// cost ~1 ms a stage) and budgets that keep a slow variant bounded (it then ends at its iteration
/// limit, an honest status): the matrix runs in CI under the sanitizers too.
Project smallBuiltIn(const QString& kind)
{
    Project p = Project::defaults();
    p.activate(kind.toStdString());
    // The planar PKM's built-in with passages; the hexapod at N = 4 (its nested-AD kernels cost ~1 ms a stage).
    if (p.isActive<PlanarPkmCase>()) p.setCase(std::make_unique<PlanarPkmCase>(seed001Case("seed001-passage")));
    p.active().setIntervals(p.isActive<GoughStewartCase>() ? 4 : 10);
    p.planner.al.maxTotalInnerIterations = 800;
    p.planner.ipopt.maxIterations = 150;
    return p;
}

/// Every registered robot's kind.
QStringList robotKinds()
{
    QStringList out;
    for (const RegisteredRobot& r : registeredRobots()) out << QString::fromStdString(r.kind);
    return out;
}

/// Which solvers an option is about: the AL's and Ipopt's own options run with that solver alone.
std::vector<PlannerKind> solversFor(const std::string& key)
{
    if (key.rfind("planner.al.", 0) == 0) return {PlannerKind::AugmentedLagrangian};
    if (key.rfind("planner.ipopt.", 0) == 0) return {PlannerKind::Ipopt};
    return {PlannerKind::AugmentedLagrangian, PlannerKind::Ipopt};
}

QString text(const QJsonValue& v)
{
    if (v.isBool()) return v.toBool() ? "true" : "false";
    if (v.isDouble()) return QString::number(v.toDouble());
    return v.toString();
}

/// Every boolean and string leaf of `json` as a dot path (array indices as "*").
void leaves(const QJsonValue& v, const std::string& path, std::set<std::string>& out)
{
    if (v.isObject()) {
        const QJsonObject o = v.toObject();
        for (auto it = o.begin(); it != o.end(); ++it) leaves(it.value(), path.empty() ? it.key().toStdString() : path + "." + it.key().toStdString(), out);
    } else if (v.isArray()) {
        for (const QJsonValue& e : v.toArray()) leaves(e, path + ".*", out);
    } else if (v.isBool() || v.isString()) {
        out.insert(path);
    }
}
}  // namespace

class TestOptionMatrix : public QObject {
    Q_OBJECT
private slots:
    void everyLegalOptionPlansOrFailsHonestly_data()
    {
        QTest::addColumn<QString>("robot");
        QTest::addColumn<QJsonObject>("document");
        QTest::addColumn<PlannerKind>("solver");
        // One robot per process when VARIPLAN_OPTION_MATRIX_ROBOT names it (CTest runs the three side
        // by side: tests/CMakeLists.txt); all three otherwise.
        const QByteArray only = qgetenv("VARIPLAN_OPTION_MATRIX_ROBOT");
        int rows = 0;
        for (const QString& robot : robotKinds()) {
            if (!only.isEmpty() && only != robot.toUtf8()) continue;
            const QJsonObject base = projectToJson(smallBuiltIn(robot));
            auto add = [&](const QString& what, const QJsonObject& doc, const std::vector<PlannerKind>& solvers) {
                for (PlannerKind s : solvers) {
                    QTest::addRow("%s %s %s", qPrintable(robot), qPrintable(what), toString(s).c_str()) << robot << doc << s;
                    ++rows;
                }
            };
            add("defaults", base, {PlannerKind::AugmentedLagrangian, PlannerKind::Ipopt});
            QJsonObject allPhysical = base;
            bool anyPhysical = false;
            for (const ProjectOption& o : projectOptions(smallBuiltIn(robot).active())) {
                if (o.key == "planner.solver") continue;  // each row names its solver
                for (const QJsonValue& value : o.values) {
                    QJsonObject doc = base;
                    for (const auto& [key, v] : o.alongside) doc = withField(doc, key, v);
                    doc = withField(doc, o.key, value);
                    if (doc == base) continue;  // the default value: the "defaults" rows plan it
                    add(QString::fromStdString(o.key) + "=" + text(value), doc, solversFor(o.key));
                }
                if (o.physical) {
                    allPhysical = withField(allPhysical, o.key, QJsonValue(true));
                    anyPhysical = true;
                }
            }
            if (anyPhysical) add("every physical option on", allPhysical, {PlannerKind::AugmentedLagrangian, PlannerKind::Ipopt});
        }
        QVERIFY(rows >= (only.isEmpty() ? 60 : 10));
    }

    void everyLegalOptionPlansOrFailsHonestly()
    {
        QFETCH(QString, robot);
        QFETCH(QJsonObject, document);
        QFETCH(PlannerKind, solver);
        Project p = projectFromJson(document);
        QCOMPARE(QString::fromStdString(p.activeKind()), robot);
        const ValidationReport issues = validateProject(p);
        QVERIFY2(issues.ok(), issues.text().c_str());  // every value in the registry is legal
        std::optional<IkRun> ik;
        if (hasIkPath(p)) {
            ik = runIk(p);
            const PathIkResult& r = ik->result;
            QCOMPARE(r.solvedCount(), r.size());
            for (std::size_t i = 0; i < r.size(); ++i)
                QVERIFY2(r.joints.col(static_cast<Eigen::Index>(i)).allFinite() && std::isfinite(r.points[i].error),
                         qPrintable(QString("IK point %1 is not finite").arg(i)));
            if (r.count(IkStatus::Converged) != r.size()) QSKIP("the IK did not converge at every point (an honest IK status): no arm plan");
        }
        const PlanRun run = runPlan(p, solver, ik ? &*ik : nullptr);
        const PlanResult& r = run.result;
        const QString what = QString::fromStdString(toString(r.status) + ": " + r.message + " [" + r.method + "]");
        qInfo().noquote() << QString("%1 (%2 s, %3 iterations, %4 inner)").arg(what).arg(r.seconds, 0, 'f', 3).arg(r.iterations).arg(r.innerIterations);
        // Honest: solved, or a specific status; never a breakdown.
        QVERIFY2(r.status == PlanStatus::Optimal || r.status == PlanStatus::Acceptable || r.status == PlanStatus::MaxIterations ||
                     r.status == PlanStatus::Infeasible,
                 qPrintable(what));
        for (const char* breakdown : {"non-finite", "return code", "became non-finite", "invalid number"})
            QVERIFY2(!what.contains(breakdown), qPrintable(what));
        QVERIFY2(r.z.allFinite() && std::isfinite(r.objective), qPrintable(what));
        for (const PlannedSample& s : run.samples) QVERIFY2(s.tau.allFinite() && std::isfinite(s.work), qPrintable(what));
        if (run.succeeded()) QVERIFY2(r.equalityViolation <= 1e-5 && r.inequalityViolation <= 1e-5, qPrintable(what));
    }

    void theRegistryDeclaresEveryOptionOfTheFormat()
    {
        // Every boolean or string field of the three robots' project documents is a declared
        // option or exempted with a reason, so a new option cannot slip past the matrix.
        std::set<std::string> declared;
        for (const QString& robot : robotKinds())
            for (const ProjectOption& o : projectOptions(smallBuiltIn(robot).active())) {
                declared.insert(o.key);
                QVERIFY2(o.values.size() >= 2, o.key.c_str());
                // Every declared value loads (with the fields it needs alongside), and something that is none of them does not.
                for (const QJsonValue& v : o.values) {
                    QJsonObject json = projectToJson(smallBuiltIn(robot));
                    for (const auto& [key, value] : o.alongside) json = withField(json, key, value);
                    const Project p = projectFromJson(withField(json, o.key, v));
                    QVERIFY2(validateProject(p).ok(), qPrintable(QString::fromStdString(o.key) + "=" + text(v)));
                }
                if (o.values.front().isString()) {
                    bool refused = false;
                    try {
                        (void)projectFromJson(withField(projectToJson(smallBuiltIn(robot)), o.key, QJsonValue("no-such-choice")));
                    } catch (const std::exception&) {
                        refused = true;
                    }
                    QVERIFY2(refused, o.key.c_str());
                }
            }
        std::set<std::string> exempt;
        for (const auto& [key, why] : projectOptionExemptions()) {
            QVERIFY2(!why.empty(), key.c_str());
            exempt.insert(key);
        }
        for (const QString& robot : robotKinds()) {
            std::set<std::string> found;
            leaves(projectToJson(smallBuiltIn(robot)), "", found);
            for (const std::string& key : found)
                QVERIFY2(declared.count(key) || exempt.count(key), ("not declared in project/ProjectOptions.cpp: " + key).c_str());
        }
    }
};

QTEST_GUILESS_MAIN(TestOptionMatrix)
#include "test_option_matrix.moc"
