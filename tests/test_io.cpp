// CSV and scenario files: exact round trips, atomic saves, and bad files rejected by field name.
#include "io/JointCsv.h"
#include "io/PlanarPkmScenario.h"
#include "io/FiveBarScenario.h"
#include "planning/FiveBarPlanningCase.h"
#include "project/Project.h"
#include "io/ArmScenario.h"
#include "io/ArmScenarioNaming.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QTemporaryDir>
#include "TestSupport.h"
#include "robots/GoughStewartCase.h"
#include "robots/PlanarPkmCase.h"

#include "io/FileIo.h"

#include <QtTest>

using namespace variplan;

namespace {
QJsonObject seedJson() { return armScenarioToJson(loadArmScenario("seed000-square")); }

QString errorFor(const QJsonObject& json)
{
    try {
        armScenarioFromJson(json);
    } catch (const std::exception& e) {
        return e.what();
    }
    return {};
}

QJsonObject setPath(QJsonObject root, const QStringList& keys, const QJsonValue& v)
{
    if (keys.size() == 1) {
        if (v.isUndefined()) root.remove(keys[0]);
        else root[keys[0]] = v;
        return root;
    }
    if (keys[0].startsWith('#')) return root;
    const QJsonValue child = root[keys[0]];
    if (child.isArray()) {
        QJsonArray a = child.toArray();
        const int idx = keys[1].toInt();
        a[idx] = setPath(a[idx].toObject(), keys.mid(2), v);
        root[keys[0]] = a;
    } else {
        root[keys[0]] = setPath(child.toObject(), keys.mid(1), v);
    }
    return root;
}
}  // namespace

class TestIo : public QObject {
    Q_OBJECT
private slots:
    void aFailedWriteSaysWhetherAPreviousFileIsThere()
    {
        // "/proc/x.csv: cannot write (...); the previous file is unchanged" where there was none.
        try {
            writeFileAtomically("/proc/x.csv", "a,b\n");
            QFAIL("written into /proc");
        } catch (const FileFormatError& e) {
            const QString m = e.what();
            QVERIFY2(m.startsWith("/proc/x.csv: cannot write (") && m.endsWith("; nothing was written"), qPrintable(m));
        }
        QVERIFY(QFileInfo::exists("/proc/version"));
        const std::string before = readFileText("/proc/version");
        try {
            writeFileAtomically("/proc/version", "replaced\n");
            QFAIL("written over /proc/version");
        } catch (const FileFormatError& e) {
            QVERIFY2(QString(e.what()).endsWith("; the previous file is unchanged"), e.what());
        }
        QCOMPARE(readFileText("/proc/version"), before);
    }

    void jointCsvRoundTripIsExact()
    {
        ArmScenario s = loadArmScenario("seed000-circle");
        s.method = IkMethod::Newton;
        const Path path = s.buildPath();
        PathIkSolver solver;
        const PathIkResult r = solver.solve(s.arm, path, *s.makeSolver(), s.resolvedTrajectory());
        QTemporaryDir dir;
        const std::string file = dir.filePath("joints.csv").toStdString();
        writeJointCsv(file, path, r);
        const JointCsvContents back = readJointCsv(file);
        QVERIFY(back.hasWorkerColumn);
        QCOMPARE(back.result.size(), r.size());
        QVERIFY((back.result.joints.array() == r.joints.array()).all());  // bit-exact doubles
        for (std::size_t i = 0; i < r.size(); ++i) {
            QCOMPARE(back.path.points[i], path.points[i]);
            QCOMPARE(back.result.points[i].error, r.points[i].error);
            QCOMPARE(statusName(back.result.points[i].status), statusName(r.points[i].status));
            QCOMPARE(back.result.points[i].iterations, r.points[i].iterations);
        }
        QCOMPARE(jointCsvText(back.path, back.result), jointCsvText(path, r));
        QVERIFY(QString::fromStdString(jointCsvText(path, r)).startsWith(
            "index,x_ref,y_ref,q1,q2,q3,x,y,error,iterations,worker,status\n"));
    }

    void failedSaveKeepsThePreviousFile()
    {
        QTemporaryDir dir;
        const QString file = dir.filePath("scenario.json");
        saveArmScenarioFile(loadArmScenario("seed000-square"), file.toStdString());
        const QByteArray before = [&] { QFile f(file); f.open(QIODevice::ReadOnly); return f.readAll(); }();
        // A folder where the temporary file cannot be created: the save fails, nothing is touched.
        QVERIFY_THROWS_EXCEPTION(ScenarioError, saveArmScenarioFile(loadArmScenario("seed000-circle"),
                                                                 dir.filePath("missing/x.json").toStdString()));
        QVERIFY_THROWS_EXCEPTION(FileFormatError, writeJointCsv(dir.filePath("missing/j.csv").toStdString(), Path{}, PathIkResult{}));
        QFile f(file);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(f.readAll(), before);
    }

    void scenarioRoundTrip()
    {
        QTemporaryDir dir;
        for (const auto& name : armScenarioNames()) {
            ArmScenario s = loadArmScenario(name);
            s.method = IkMethod::Newton;
            s.newton.criterion = SecondaryCriterion::Manipulability;
            s.adaptiveGain.overshootPolicy = OvershootPolicy::Reject;
            s.trajectory.threads = 3;
            const std::string file = dir.filePath(QString::fromStdString(name) + ".json").toStdString();
            saveArmScenarioFile(s, file);
            const ArmScenario back = loadArmScenarioFile(file);
            QCOMPARE(armScenarioToJson(back), armScenarioToJson(s));
            QCOMPARE(back.buildPath().points, s.buildPath().points);
        }
        QCOMPARE(armScenarioNames().size(), std::size_t(3));
    }

    void csvPathScenarioResolvesRelativeFile()
    {
        QTemporaryDir dir;
        QFile csv(dir.filePath("free.csv"));
        QVERIFY(csv.open(QIODevice::WriteOnly));
        csv.write("x,y\n0.5,0.5\n0.6,0.5\n0.6,0.7\n");
        csv.close();
        QJsonObject json = seedJson();
        json["path"] = QJsonObject{{"type", "csv"}, {"file", "free.csv"}, {"points", 31}};
        QFile f(dir.filePath("s.json"));
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(QJsonDocument(json).toJson());
        f.close();
        const Path p = loadArmScenarioFile(f.fileName().toStdString()).buildPath();
        QCOMPARE(p.size(), std::size_t(31));
        QVERIFY((p.points.back() - Point2(0.6, 0.7)).norm() < 1e-15);
    }

    void badScenariosNameTheField_data()
    {
        QTest::addColumn<QString>("keyPath");
        QTest::addColumn<QJsonValue>("value");
        QTest::addColumn<QString>("expected");
        QTest::newRow("format") << "format" << QJsonValue("other") << "format";
        QTest::newRow("future version") << "version" << QJsonValue(99) << "version";
        QTest::newRow("negative length") << "robot/links/1/length" << QJsonValue(-0.5) << "robot.links[1].length";
        QTest::newRow("string mass") << "robot/links/0/mass" << QJsonValue("heavy") << "robot.links[0].mass";
        QTest::newRow("zero mass") << "robot/links/2/mass" << QJsonValue(0) << "robot.links[2].mass";
        QTest::newRow("typo in link") << "robot/links/0/lenght" << QJsonValue(0.5) << "robot.links[0].lenght: unknown field";
        QTest::newRow("one link") << "robot/links" << QJsonValue(QJsonArray{QJsonObject{{"length", 1.0}}}) << "robot.links";
        QTest::newRow("q0 size") << "robot/initial_configuration" << QJsonValue(QJsonArray{0.0, 0.0}) << "robot.initial_configuration";
        QTest::newRow("path type") << "path/type" << QJsonValue("spiral") << "path.type";
        QTest::newRow("path side") << "path/side" << QJsonValue(-1) << "path.side";
        QTest::newRow("path points") << "path/points" << QJsonValue(2.5) << "path.points";
        QTest::newRow("missing centre") << "path/centre" << QJsonValue(QJsonValue::Undefined) << "path.centre";
        QTest::newRow("method") << "solver/method" << QJsonValue("magic") << "solver.method";
        QTest::newRow("decrement") << "solver/adaptive_gain/decrement_factor" << QJsonValue(1.0) << "solver.adaptive_gain";
        QTest::newRow("gain") << "solver/adaptive_gain/initial_gain" << QJsonValue(-3) << "solver.adaptive_gain.initial_gain";
        QTest::newRow("overshoot") << "solver/adaptive_gain/overshoot" << QJsonValue("maybe") << "solver.adaptive_gain.overshoot";
        QTest::newRow("criterion") << "solver/newton/criterion" << QJsonValue("beauty") << "solver.newton.criterion";
        QTest::newRow("threads") << "trajectory/threads" << QJsonValue(-2) << "trajectory.threads";
        QTest::newRow("warm start") << "trajectory/warm_start" << QJsonValue("sideways") << "trajectory.warm_start";
        QTest::newRow("chunk") << "trajectory/chunk_size" << QJsonValue(0) << "trajectory.chunk_size";
        QTest::newRow("unknown top") << "colour" << QJsonValue("red") << "colour: unknown field";
    }
    void badScenariosNameTheField()
    {
        QFETCH(QString, keyPath);
        QFETCH(QJsonValue, value);
        QFETCH(QString, expected);
        const QString message = errorFor(setPath(seedJson(), keyPath.split('/'), value));
        QVERIFY2(!message.isEmpty(), "accepted a bad scenario");
        QVERIFY2(message.contains(expected), qPrintable(message));
    }

    void typeErrorsAndUnknownFieldsAreListedTogether()
    {
        QJsonObject j = seedJson();
        j = setPath(j, {"robot", "links", "1", "length"}, QJsonValue("half a metre"));
        j = setPath(j, {"robot", "links", "2", "mass"}, QJsonValue(true));
        j = setPath(j, {"trajectory", "threads"}, QJsonValue("many"));
        j = setPath(j, {"solver", "adaptive_gain", "decrement_factor"}, QJsonValue(QJsonArray{3.5}));
        j = setPath(j, {"robot", "colour"}, QJsonValue("red"));
        const QString message = errorFor(j);
        for (const char* expected : {"robot.links[1].length: expected a number", "robot.links[2].mass: expected a number",
                                     "trajectory.threads: expected a number", "solver.adaptive_gain.decrement_factor: expected a number",
                                     "robot.colour: unknown field"})
            QVERIFY2(message.contains(expected), qPrintable(message));
        // A value check that would only repeat a type error's default waits for the fix.
        QVERIFY2(!message.contains("must be > 0"), qPrintable(message));
        QCOMPARE(message.count('\n'), 4);
    }

    // Where 0 switches something off, a negative value is an error naming the field (it used to
    // mean "off" too for max_time: -11 planned "optimal"); a switched-off option's fields are
    // checked all the same, so ticking its box never turns a saved file into an invalid one.
    void zeroMeansOffAndNegativeIsAnError_data()
    {
        QTest::addColumn<QString>("robot");
        QTest::addColumn<QString>("key");
        QTest::addColumn<double>("value");
        for (const char* r : {"pkm", "hexapod"}) {
            const QString s = QString(r) == "pkm" ? "planar-pkm" : "gough-stewart";  // the robot's section
            QTest::addRow("%s max_time", r) << QString(r) << s + ".planning.max_time" << -11.0;
            QTest::addRow("%s max_speed", r) << QString(r) << s + ".planning.max_speed" << -1.0;
            QTest::addRow("%s max_acceleration", r) << QString(r) << s + ".planning.max_acceleration" << -1.0;
            QTest::addRow("%s delta", r) << QString(r) << s + ".planning.weights.delta" << -0.1;
            // The option is off in the built-ins: its fields are checked anyway.
            QTest::addRow("%s friction viscous (off)", r) << QString(r) << s + ".robot.friction.viscous" << -10.0;
            QTest::addRow("%s friction coulomb (off)", r) << QString(r) << s + ".robot.friction.coulomb" << -5.0;
            QTest::addRow("%s friction smoothing (off)", r) << QString(r) << s + ".robot.friction.smoothing" << 0.0;
            QTest::addRow("%s actuator pitch (off)", r) << QString(r) << s + ".robot.actuator.pitch" << -0.01;
            QTest::addRow("%s actuator gear ratio (off)", r) << QString(r) << s + ".robot.actuator.gear_ratio" << -2.0;
            QTest::addRow("%s actuator screw inertia (off)", r) << QString(r) << s + ".robot.actuator.screw_inertia" << -1e-4;
            QTest::addRow("%s actuator motor damping (off)", r) << QString(r) << s + ".robot.actuator.motor_damping" << -1e-4;
        }
        QTest::newRow("pkm type1_margin") << "pkm" << "planar-pkm.planning.type1_margin" << -0.05;
        QTest::newRow("pkm type2_margin") << "pkm" << "planar-pkm.planning.type2_margin" << -0.05;
        QTest::newRow("pkm workspace beyond the legs' reach") << "pkm" << "planar-pkm.robot.workspace.x_max" << 2.5;
        QTest::newRow("hexapod singularity_margin") << "hexapod" << "gough-stewart.planning.singularity_margin" << -0.2;
        QTest::newRow("arm max_time") << "arm" << "serial-arm-planning.max_time" << -1.0;
        QTest::newRow("arm threads") << "arm" << "serial-arm.trajectory.threads" << -1.0;
        QTest::newRow("continuation") << "pkm" << "planner.al.continuation_intervals" << -1.0;
        QTest::newRow("inner budget") << "pkm" << "planner.al.max_total_inner_iterations" << -1.0;
    }
    void zeroMeansOffAndNegativeIsAnError()
    {
        QFETCH(QString, robot);
        QFETCH(QString, key);
        QFETCH(double, value);
        Project p = robot == "hexapod" ? Project::of(GoughStewartCase(goughStewartCase("seed001-hexapod")))
                    : robot == "pkm"   ? Project::of(PlanarPkmCase(seed001Case("seed001-line")))
                                       : Project::defaults();
        QVERIFY2(validateProject(p).ok(), validateProject(p).text().c_str());
        const QJsonObject json = setPath(projectToJson(p), key.split('.'), QJsonValue(value));
        QString message;
        try {
            const ValidationReport r = validateProject(projectFromJson(json));
            const FieldIssue* issue = r.find(key.toStdString());
            QVERIFY2(issue, qPrintable(key + " accepted; report: " + QString::fromStdString(r.text())));
            message = QString::fromStdString(issue->message);
        } catch (const ScenarioError& e) {  // refused by the reader's range: the message names the field too
            message = e.what();
            QVERIFY2(message.contains(key), qPrintable(message));
        }
        QVERIFY2(message.contains(key.section('.', -1)), qPrintable(message));
        // A zero where zero means "off" stays legal.
        if (key.endsWith("max_time") || key.endsWith("max_speed") || key.endsWith("margin") || key.endsWith("delta")) {
            const ValidationReport zero = validateProject(projectFromJson(setPath(projectToJson(p), key.split('.'), QJsonValue(0.0))));
            QVERIFY2(!zero.find(key.toStdString()), zero.text().c_str());
        }
    }

    void aVersion1ProjectStillOpensAndIsToldOfItsOwnFields()
    {
        // Version 2 names each robot's section for its kind; a version 1 file (sections "arm",
        // "arm_planning", "pkm", "hexapod", "five_bar") reads into the same project, and an error
        // in it names the field as that file has it.
        Project p = Project::defaults();
        p.activate(PlanarPkmCase::kKind);
        p.robotCase<PlanarPkmCase>().settings.intervals = 17;
        const QJsonObject now = projectToJson(p);
        QCOMPARE(now.value("version").toInt(), 2);
        QJsonObject before = now;
        before["version"] = 1;
        const std::pair<const char*, const char*> renamed[] = {{"serial-arm", "arm"}, {"serial-arm-planning", "arm_planning"},
                                                              {"planar-pkm", "pkm"}, {"gough-stewart", "hexapod"}, {"five-bar", "five_bar"}};
        for (const auto& [current, former] : renamed) {
            QVERIFY2(now.contains(current), current);
            before[former] = before.take(current);
        }
        const Project read = projectFromJson(before);
        QCOMPARE(QString::fromStdString(projectJsonText(read)), QString::fromStdString(projectJsonText(p)));
        before = setPath(before, {"pkm", "robot", "R"}, QJsonValue("y"));
        before = setPath(before, {"arm_planning", "iota"}, QJsonValue("z"));
        try {
            projectFromJson(before);
            QFAIL("a version 1 project with type errors loaded");
        } catch (const ScenarioError& e) {
            const QString m = e.what();
            QVERIFY2(m.contains("pkm.robot.R: expected a number") && !m.contains("planar-pkm"), qPrintable(m));
            QVERIFY2(m.contains("arm_planning.iota: expected a number"), qPrintable(m));
        }
        // A version 2 file with a version 1 section name: unknown, and said so.
        QJsonObject mixed = now;
        mixed["pkm"] = mixed.value("planar-pkm");
        QVERIFY_THROWS_EXCEPTION(ScenarioError, projectFromJson(mixed));
    }

    void aProjectListsTheTypeErrorsOfEverySection()
    {
        QJsonObject j = projectToJson(Project::defaults());
        j = setPath(j, {"serial-arm", "robot", "links", "0", "length"}, QJsonValue("x"));
        j = setPath(j, {"planar-pkm", "robot", "R"}, QJsonValue("y"));
        j = setPath(j, {"planner", "al", "initial_penalty"}, QJsonValue("z"));
        try {
            projectFromJson(j);
            QFAIL("a project with type errors loaded");
        } catch (const ScenarioError& e) {
            const QString m = e.what();
            for (const char* expected : {"serial-arm.robot.links[0].length: expected a number", "planar-pkm.robot.R: expected a number",
                                         "planner.al.initial_penalty: expected a number"})
                QVERIFY2(m.contains(expected), qPrintable(m));
        }
    }

    void planningScenarioRoundTrip()
    {
        PlanarPkmPlanningCase c = seed001Case("seed001-passage");
        c.pkm.actuator.enabled = true;
        c.pkm.friction.enabled = true;
        c.settings.weights.U(0, 1) = c.settings.weights.U(1, 0) = 2e-5;
        c.settings.passages[1].sample = 12;
        QTemporaryDir dir;
        const std::string file = dir.filePath("p.json").toStdString();
        savePlanarPkmCaseFile(c, file);
        const PlanarPkmPlanningCase back = loadPlanarPkmCase(file);
        QCOMPARE(planarPkmCaseToJson(back), planarPkmCaseToJson(c));
        QCOMPARE(back.settings.passages.size(), std::size_t(3));
        QCOMPARE(back.settings.passages[1].sample, 12);
        // Bad fields are named.
        QJsonObject json = planarPkmCaseToJson(c);
        QJsonObject robot = json["robot"].toObject();
        robot["leg_mass"] = -1.0;
        json["robot"] = robot;
        try {
            planarPkmCaseFromJson(json);
            QFAIL("accepted");
        } catch (const std::exception& e) {
            QVERIFY2(QString(e.what()).contains("leg_mass"), e.what());
        }
        json = planarPkmCaseToJson(c);
        QJsonObject planning = json["planning"].toObject();
        planning["targett"] = QJsonArray{0.0, -1.0};
        json["planning"] = planning;
        try {
            planarPkmCaseFromJson(json);
            QFAIL("accepted");
        } catch (const std::exception& e) {
            QVERIFY2(QString(e.what()).contains("planning.targett: unknown field"), e.what());
        }
        QVERIFY_THROWS_EXCEPTION(ScenarioError, loadPlanarPkmCase("seed001-nowhere"));
    }

    void aScenarioFileListsEveryErrorAtOnce()
    {
        // The five-bar's, the PKM's and the arm's files named their first error only (the README says
        // every one, as a project's reading and the hexapod's file do). A section with a type error
        // gets no value checks (its fallback is not the value typed).
        const auto message = [](auto&& read) {
            try {
                read();
            } catch (const std::exception& e) {
                return QString(e.what());
            }
            return QString();
        };
        QJsonObject bar = fiveBarCaseToJson(fiveBarCase("five-bar-pick"));
        QJsonObject barRobot = bar["robot"].toObject(), barPlanning = bar["planning"].toObject();
        barRobot["proximal_length"] = -0.2;
        barRobot["distal_mass"] = -1.0;
        barPlanning["intervals"] = 1;
        bar["robot"] = barRobot;
        bar["planning"] = barPlanning;
        const QString b = message([&] { fiveBarCaseFromJson(bar); });
        QVERIFY2(b.contains("robot.proximal_length") && b.contains("robot.distal_mass") && b.contains("planning.intervals"), qPrintable(b));
        barRobot["proximal_length"] = "abc";
        bar["robot"] = barRobot;
        const QString t = message([&] { fiveBarCaseFromJson(bar); });
        QVERIFY2(t.contains("robot.proximal_length: expected a number") && t.count("proximal_length") == 1 && t.contains("planning.intervals"), qPrintable(t));

        QJsonObject pkm = planarPkmCaseToJson(loadPlanarPkmCase("seed001-line"));
        QJsonObject pkmRobot = pkm["robot"].toObject(), pkmPlanning = pkm["planning"].toObject();
        pkmRobot["L"] = -1.0;
        pkmPlanning["intervals"] = 1;
        pkm["robot"] = pkmRobot;
        pkm["planning"] = pkmPlanning;
        const QString k = message([&] { planarPkmCaseFromJson(pkm); });
        QVERIFY2(k.contains("robot.L must be > 0") && k.contains("planning.intervals must be in 2 .. 100000"), qPrintable(k));
        // A type error's field named once, no check of a value never typed (h_max against h_min, max_time
        // against the default h_min).
        pkm = planarPkmCaseToJson(loadPlanarPkmCase("seed001-line"));
        pkmPlanning = pkm["planning"].toObject();
        pkmPlanning["h_max"] = "2";
        pkmPlanning["h_min"] = 1.0;
        pkm["planning"] = pkmPlanning;
        const QString once = message([&] { planarPkmCaseFromJson(pkm); });
        QVERIFY2(once.contains("planning.h_max: expected a number") && once.count("h_max") == 1, qPrintable(once));
        pkmPlanning["h_max"] = 0.7;
        pkmPlanning["h_min"] = "0.001";
        pkmPlanning["max_time"] = 0.1;
        pkm["planning"] = pkmPlanning;
        const QString fallback = message([&] { planarPkmCaseFromJson(pkm); });
        QVERIFY2(fallback.contains("planning.h_min: expected a number") && !fallback.contains("max_time"), qPrintable(fallback));

        QJsonObject arm = armScenarioToJson(loadArmScenario("arm-circle"));
        QJsonObject armRobot = arm["robot"].toObject();
        QJsonArray links = armRobot["links"].toArray();
        QJsonObject link1 = links[1].toObject(), link2 = links[2].toObject();
        link1["length"] = -0.1;
        link2["mass"] = -3.0;
        links[1] = link1;
        links[2] = link2;
        armRobot["links"] = links;
        arm["robot"] = armRobot;
        QJsonObject solver = arm["solver"].toObject(), gain = solver["adaptive_gain"].toObject();
        gain["decrement_factor"] = 0.5;
        solver["adaptive_gain"] = gain;
        arm["solver"] = solver;
        const QString a = message([&] { armScenarioFromJson(arm); });
        QVERIFY2(a.contains("robot.links[1].length") && a.contains("robot.links[2].mass") && a.contains("decrement_factor"), qPrintable(a));
        // A circle that reaches beyond ±1e6 m (its centre and radius each within it) is named by its radius.
        QJsonObject far = armScenarioToJson(loadArmScenario("arm-circle"));
        QJsonObject path = far["path"].toObject();
        path["centre"] = QJsonArray{9e5, 0.0};
        path["radius"] = 9e5;
        far["path"] = path;
        const QString c = message([&] { armScenarioFromJson(far); });
        QVERIFY2(c.contains("path.radius: the circle reaches beyond ±1e6 m"), qPrintable(c));
    }

    void brokenFilesAreRejected()
    {
        QTemporaryDir dir;
        QFile f(dir.filePath("broken.json"));
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("{ \"format\": ");
        f.close();
        try {
            loadArmScenarioFile(f.fileName().toStdString());
            QFAIL("accepted");
        } catch (const ScenarioError& e) {
            QVERIFY2(QString(e.what()).contains("broken.json") && QString(e.what()).contains("invalid JSON"), e.what());
        }
        QVERIFY_THROWS_EXCEPTION(ScenarioError, loadArmScenario("no-such-scenario"));
        QVERIFY_THROWS_EXCEPTION(FileFormatError, parseJointCsv("index,x_ref,y_ref,q1,x,y,error,iterations,status\n1,2\n", "j.csv"));
    }

    void anArmScenarioIsNamedAfterItsPath()
    {
        // Each built-in's own path gives its name back; any other path names the scenario by its kind.
        for (const std::string& name : armScenarioNames()) {
            ArmScenario s = loadArmScenario("arm-circle");
            s.pathSpec = loadArmScenario(name).pathSpec;
            nameAfterItsPath(s);
            QCOMPARE(s.name, name);
            QCOMPARE(s.description, loadArmScenario(name).description);
        }
        ArmScenario s = loadArmScenario("arm-lozenge");
        s.pathSpec.type = "csv";
        s.pathSpec.file = "/data/cell 4/seam.csv";
        nameAfterItsPath(s);
        QCOMPARE(s.name, std::string("CSV path (seam.csv)"));
        QCOMPARE(s.description, std::string("imported from /data/cell 4/seam.csv"));
        s.pathSpec.type = "line";
        s.pathSpec.from = {0.2, 0.8};
        s.pathSpec.to = {0.8, 0.25};
        nameAfterItsPath(s);
        QCOMPARE(s.name, std::string("line path"));
        QCOMPARE(s.description, std::string("a line from (200, 800) mm to (800, 250) mm, 1000 points"));
        // The same circle resampled otherwise is no longer the built-in.
        s.pathSpec = loadArmScenario("arm-circle").pathSpec;
        s.pathSpec.count = 500;
        nameAfterItsPath(s);
        QCOMPARE(s.name, std::string("circle path"));
        s.name = "mine";
        s.pathSpec.count = 1000;
        nameAfterItsPath(s);
        QCOMPARE(s.name, std::string("mine"));
        // A project named after its scenario (opened from a built-in) follows it; one of its own does not.
        s = loadArmScenario("arm-circle");
        s.pathSpec.type = "polyline";
        s.pathSpec.vertices = {{0.2, 0.6}, {0.6, 0.7}};
        std::string project = "arm-circle", own = "weld cell";
        ArmScenario t = s;
        nameAfterItsPath(s, &project);
        nameAfterItsPath(t, &own);
        QCOMPARE(project, std::string("drawn path"));
        QCOMPARE(own, std::string("weld cell"));
        // The built-ins' former names and the loader's default are VariPlan's too.
        for (const char* given : {"seed000-circle", "untitled"}) {
            s.name = given;
            nameAfterItsPath(s);
            QCOMPARE(s.name, std::string("drawn path"));
        }
    }

    void jointCsvIntegerColumnsAreChecked()
    {
        // Found by fuzz_joint-csv: a worker of 5e8 was cast to int16 (undefined behaviour).
        const std::string header = "index,x_ref,y_ref,q1,q2,x,y,error,iterations,worker,status\n";
        auto message = [&](const std::string& row) {
            try {
                parseJointCsv(header + row, "j.csv");
            } catch (const FileFormatError& e) {
                return QString(e.what());
            }
            return QString("accepted");
        };
        QCOMPARE(message("0,0.5,0.5,0.1,0.2,0.5,0.5,0,3,521442809,converged\n"),
                 QString("j.csv:2: column 'worker' must be a whole number in -1 .. 32767, got 521442809"));
        QCOMPARE(message("0,0.5,0.5,0.1,0.2,0.5,0.5,0,2.5,0,converged\n"),
                 QString("j.csv:2: column 'iterations' must be a whole number in 0 .. 2147483647, got 2.5"));
        QCOMPARE(message("0,0.5,0.5,0.1,0.2,0.5,0.5,0,-1,0,converged\n"),
                 QString("j.csv:2: column 'iterations' must be a whole number in 0 .. 2147483647, got -1"));
        QCOMPARE(parseJointCsv(header + "0,0.5,0.5,0.1,0.2,0.5,0.5,0,7,-1,not-solved\n", "j.csv").result.points[0].worker, std::int16_t(-1));
    }
};

QTEST_GUILESS_MAIN(TestIo)
#include "test_io.moc"
