// The robot seam (core/robots): every registered robot round-trips its part of the project
// document, rejects a bad field by its key, plans with each solver at a small N and takes its own
// command-line flags; and no file outside the robots' own and the registry names a robot kind, so
// a new robot is its own files and one registry line (issue 21).
#include "project/Project.h"
#include "robots/RobotRegistry.h"
#include "run/ProjectRuns.h"

#include <QDirIterator>
#include <QFile>
#include <QJsonArray>
#include <QRegularExpression>
#include <QtTest>

#include <functional>
#include <map>
#include <set>

using namespace variplan;

namespace {
/// The registered robot's default case as the active robot of a project, small enough to plan
/// quickly under the sanitizers too.
Project smallProject(const std::string& kind, int intervals)
{
    Project p = Project::defaults();
    p.activate(kind);
    p.active().setIntervals(intervals);
    p.planner.al.maxTotalInnerIterations = 2000;
    p.planner.ipopt.maxIterations = 500;
    return p;
}

/// The dotted path of the first number inside `value` ("robot.links[0].length" style keys joined by
/// dots and [i]), or "" when there is none.
std::string firstNumber(const QJsonValue& value, const std::string& path)
{
    if (value.isDouble()) return path;
    if (value.isObject()) {
        const QJsonObject o = value.toObject();
        for (auto it = o.begin(); it != o.end(); ++it)
            if (const std::string found = firstNumber(it.value(), path + "." + it.key().toStdString()); !found.empty()) return found;
    }
    if (value.isArray()) {
        const QJsonArray a = value.toArray();
        for (qsizetype i = 0; i < a.size(); ++i)
            if (const std::string found = firstNumber(a[i], path + "[" + std::to_string(i) + "]"); !found.empty()) return found;
    }
    return {};
}

/// `json` with the number at `path` (as firstNumber writes it) replaced by a string.
QJsonValue withString(const QJsonValue& value, const QString& path)
{
    static const QRegularExpression head(R"(^\.([^.\[]+)|^\[(\d+)\])");
    if (path.isEmpty()) return QJsonValue("not a number");
    const QRegularExpressionMatch m = head.match(path);
    const QString rest = path.mid(m.capturedLength());
    if (!m.captured(1).isEmpty()) {
        QJsonObject o = value.toObject();
        o[m.captured(1)] = withString(o[m.captured(1)], rest);
        return o;
    }
    QJsonArray a = value.toArray();
    const int i = m.captured(2).toInt();
    a[i] = withString(a[i], rest);
    return a;
}

QStringList kinds()
{
    QStringList out;
    for (const RegisteredRobot& r : registeredRobots()) out << QString::fromStdString(r.kind);
    return out;
}
}  // namespace

class TestRobots : public QObject {
    Q_OBJECT
private slots:
    void everyRobot_data()
    {
        QTest::addColumn<QString>("kind");
        for (const QString& k : kinds()) QTest::newRow(qPrintable(k)) << k;
    }

    void everyRobotRoundTripsItsSections_data() { everyRobot_data(); }
    void everyRobotRoundTripsItsSections()
    {
        QFETCH(QString, kind);
        const Project p = smallProject(kind.toStdString(), 7);
        QVERIFY2(validateProject(p).ok(), validateProject(p).text().c_str());
        const QJsonObject json = projectToJson(p);
        QCOMPARE(json.value("robot_kind").toString(), kind);
        for (const std::string& section : p.active().sections()) QVERIFY2(json.contains(QString::fromStdString(section)), section.c_str());
        const Project back = projectFromJson(json);
        QCOMPARE(QString::fromStdString(back.activeKind()), kind);
        QCOMPARE(back.active().intervals(), 7);
        QCOMPARE(projectToJson(back), json);  // the whole document, every robot's sections
        // A copy is deep: editing it leaves the original as it was (undo keeps copies).
        Project copy = p;
        copy.active().setIntervals(9);
        QCOMPARE(p.active().intervals(), 7);
    }

    void everyRobotRejectsABadFieldByItsKey_data() { everyRobot_data(); }
    void everyRobotRejectsABadFieldByItsKey()
    {
        QFETCH(QString, kind);
        const Project p = smallProject(kind.toStdString(), 7);
        QJsonObject json = projectToJson(p);
        const QString section = QString::fromStdString(p.active().sections().front());
        const std::string path = firstNumber(json.value(section), "");
        QVERIFY2(!path.empty(), "the robot's section holds no number");
        json[section] = withString(json.value(section), QString::fromStdString(path));
        std::string key = section.toStdString() + path;  // "serial-arm.robot.links[0].length"
        // An element of a fixed-size array ("centre": [x, y]) is named by its array.
        if (key.back() == ']') key = key.substr(0, key.rfind('['));
        try {
            (void)projectFromJson(json);
            QFAIL(("a string in " + key + " was accepted").c_str());
        } catch (const ScenarioError& e) {
            QVERIFY2(std::string(e.what()).find(key) != std::string::npos, (key + " not named in: " + e.what()).c_str());
        }
    }

    void everyRobotPlansWithEachSolver_data()
    {
        QTest::addColumn<QString>("kind");
        QTest::addColumn<int>("solver");
        for (const QString& k : kinds())
            for (PlannerKind s : {PlannerKind::AugmentedLagrangian, PlannerKind::Ipopt})
                QTest::addRow("%s %s", qPrintable(k), toString(s).c_str()) << k << static_cast<int>(s);
    }
    void everyRobotPlansWithEachSolver()
    {
        QFETCH(QString, kind);
        QFETCH(int, solver);
        const Project p = smallProject(kind.toStdString(), 6);
        QVERIFY2(validateProject(p).ok(), validateProject(p).text().c_str());
        const PlanRun run = runPlan(p, static_cast<PlannerKind>(solver));
        QVERIFY2(run.succeeded(), planStatusLine(run).c_str());
        QCOMPARE(QString::fromStdString(run.robot), kind);
        QVERIFY(run.travelTime > 0.0 && std::isfinite(run.cost) && std::isfinite(run.work));
        // Its CSV and summary come from the same robot.
        const std::string csv = planCsvText(p, run);
        QVERIFY(std::count(csv.begin(), csv.end(), '\n') >= 5);
        QVERIFY(planSummaryText(p, run, nullptr).find("travel time") != std::string::npos);
        // The CSV of a run is refused for a project whose active robot is another one.
        for (const QString& other : kinds())
            if (other != kind) {
                Project q = p;
                q.activate(other.toStdString());
                QVERIFY_THROWS_EXCEPTION(std::invalid_argument, planCsvText(q, run));
            }
    }

    void everyRobotTakesItsOwnFlags_data() { everyRobot_data(); }
    void everyRobotTakesItsOwnFlags()
    {
        QFETCH(QString, kind);
        Project p = smallProject(kind.toStdString(), 7);
        // Every declared flag with a value takes a number or one of its choices ("a|b"); a switch, nothing.
        for (const FlagSpec& f : p.active().flags()) {
            QVERIFY2(!f.help.empty(), f.name.c_str());
            Project q = p;
            const std::string value = f.valueName.empty()                          ? ""
                                      : f.valueName.find('|') != std::string::npos ? f.valueName.substr(0, f.valueName.find('|'))
                                                                                    : "1";
            q.active().applyFlags({{f.name, value}});
            QVERIFY2(validateProject(q).ok() || f.name == "passages", (f.name + ": " + validateProject(q).text()).c_str());
            if (!f.valueName.empty() && f.valueName.find('|') == std::string::npos)
                QVERIFY_THROWS_EXCEPTION(std::invalid_argument, q.active().applyFlags({{f.name, "x"}}));
        }
        // The study parameters it lists apply.
        for (const StudyParameterSpec& s : p.active().studyParameters()) {
            QVERIFY(!s.values.empty() && !s.axis.empty());
            p.active().setStudyParameter(s.id, s.values.front());
        }
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, p.active().setStudyParameter("no-such-parameter", 1.0));
    }

    void noFileOutsideTheRobotsNamesAKind()
    {
        // A robot is named by its case class, its kind string or its kKind: only its own files (its
        // model, dynamics, planning robot, file format and case in core; its workbench and fields in
        // the window), the two registries and the tests may.
        // The names come from the registry (kinds) and from core/robots (the RobotCase classes), so a
        // new robot is watched without editing this test.
        const QDir root(VARIPLAN_SOURCE_DIR);
        QStringList classes, kindNames;
        for (const QString& header : QDir(root.filePath("core/robots")).entryList({"*.h"})) {
            QFile f(root.filePath("core/robots/" + header));
            QVERIFY(f.open(QIODevice::ReadOnly));
            static const QRegularExpression robotClass(R"re(class (\w+) final : public RobotCase\b)re");
            for (auto m = robotClass.globalMatch(QString::fromUtf8(f.readAll())); m.hasNext();) classes << m.next().captured(1);
        }
        for (const QString& kind : kinds()) kindNames << QRegularExpression::escape(kind);
        QCOMPARE(classes.size(), kindNames.size());
        const QRegularExpression naming(QString(R"re(\b(%1)\b|"(%2)")re").arg(classes.join('|'), kindNames.join('|')));
        const std::set<QString> robotsOwn{"core/io/ArmScenario.cpp", "core/io/PlanarPkmScenario.cpp", "core/io/GoughStewartScenario.cpp",
                                          "core/io/ArmScenario.h", "core/io/PlanarPkmScenario.h", "core/io/GoughStewartScenario.h",
                                          "core/io/FiveBarScenario.cpp", "core/io/FiveBarScenario.h"};
        std::set<QString> naming_files;
        for (const char* folder : {"core", "app", "widgets", "bench", "examples"}) {
            QDirIterator it(root.filePath(folder), {"*.h", "*.cpp"}, QDir::Files, QDirIterator::Subdirectories);
            while (it.hasNext()) {
                const QString file = root.relativeFilePath(it.next());
                if (file.startsWith("core/robots/") || file.startsWith("app/gui/robots/") || robotsOwn.count(file)) continue;
                QFile f(root.filePath(file));
                QVERIFY(f.open(QIODevice::ReadOnly));
                const QString text = QString::fromUtf8(f.readAll());
                if (text.contains(naming)) naming_files.insert(file);
            }
        }
        for (const QString& file : naming_files)
            QVERIFY2(false, qPrintable(file + " names a robot kind: ask the robot (core/robots/RobotCase.h, app/gui/robots/RobotWorkbench.h) instead"));
    }
};

QTEST_GUILESS_MAIN(TestRobots)
#include "test_robots.moc"
