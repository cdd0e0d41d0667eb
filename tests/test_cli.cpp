// End-to-end: the variplan-cli binary as a user runs it (exit codes, files, messages).
#include "io/JointCsv.h"

#include <QElapsedTimer>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QThread>
#include <QDir>
#include "io/FileIo.h"
#include "project/Project.h"
#include "robots/FiveBarCase.h"
#include "robots/GoughStewartCase.h"
#include "robots/PlanarPkmCase.h"
#include "robots/SerialArmCase.h"

#include <QtTest>
#include <csignal>
#include <sys/stat.h>

using namespace variplan;

namespace {
struct Run {
    int code;
    QString out, err;
};
Run cli(const QStringList& args, const QString& dir = {}, const QProcessEnvironment& env = QProcessEnvironment::systemEnvironment())
{
    QProcess p;
    p.setProcessEnvironment(env);
    if (!dir.isEmpty()) p.setWorkingDirectory(dir);
    p.start(VARIPLAN_CLI, args);
    p.waitForFinished(120000);
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, p.readAllStandardOutput(), p.readAllStandardError()};
}
}  // namespace

class TestCli : public QObject {
    Q_OBJECT
private slots:
    void anotherRobotsBrokenSectionIsSaidWhereItWasNot()
    {
        // A project with the hexapod active and the arm's link 2 at -1 m: `plan` planned the hexapod
        // without a word of the arm, `solve` solved the broken arm (the robot with an IK path).
        QTemporaryDir dir;
        Project p;
        p.activate(GoughStewartCase::kKind);
        p.robotCase<GoughStewartCase>().settings.intervals = 4;
        p.robotCase<SerialArmCase>().scenario.arm.links[1].length = -1.0;
        const QString file = dir.filePath("broken-arm.json");
        saveProjectFile(p, file.toStdString());
        const Run plan = cli({"plan", file, "--out", dir.filePath("plan.csv")});
        QCOMPARE(plan.code, 0);
        QVERIFY2(plan.err.contains("warning: " + file + ": not run here, so not checked: the serial arm: serial-arm.robot.links[1].length must be > 0"),
                 qPrintable(plan.err));
        const Run solve = cli({"solve", file, "--out", dir.filePath("ik.csv")});
        QCOMPARE(solve.code, 2);
        QVERIFY2(solve.err.contains("serial-arm.robot.links[1].length must be > 0"), qPrintable(solve.err));
        QVERIFY(!QFile::exists(dir.filePath("ik.csv")));
        // The other way round: the hexapod broken beside a sound arm stops no IK of the arm (solve
        // refused it for the hexapod it does not run), and is warned of.
        p.robotCase<SerialArmCase>().scenario.arm.links[1].length = 0.5;
        p.robotCase<GoughStewartCase>().settings.weights.iota = -1.0;
        saveProjectFile(p, file.toStdString());
        const Run arm = cli({"solve", file, "--out", dir.filePath("ik.csv")});
        QVERIFY2(arm.code == 0, qPrintable(arm.err));
        QVERIFY2(arm.err.contains("warning: " + file + ": not run here, so not checked: the Gough-Stewart platform: gough-stewart.planning.weights.iota must be >= 0"),
                 qPrintable(arm.err));
        QVERIFY(QFile::exists(dir.filePath("ik.csv")));
        p.robotCase<GoughStewartCase>().settings.weights.iota = 1.0;
        // Mended, no warning.
        saveProjectFile(p, file.toStdString());
        const Run clean = cli({"plan", file, "--out", dir.filePath("plan.csv")});
        QCOMPARE(clean.code, 0);
        QVERIFY2(!clean.err.contains("warning"), qPrintable(clean.err));
    }

    void aCountOutOfRangeInARobotNotRunIsAWarning()
    {
        // A five-bar project with the PKM's N at -3 (a tenth user's session): the load refused the
        // whole file ("planar-pkm.planning.intervals: must be in 2 .. 100000", exit 2), where another
        // robot's negative length is a warning.
        QTemporaryDir dir;
        Project p;
        p.activate(FiveBarCase::kKind);
        p.robotCase<FiveBarCase>().settings.intervals = 6;
        p.robotCase<PlanarPkmCase>().settings.intervals = -3;
        const QString file = dir.filePath("pkm-broken.json");
        saveProjectFile(p, file.toStdString());
        const Run plan = cli({"plan", file, "--out", dir.filePath("plan.csv")});
        QVERIFY2(plan.code == 0, qPrintable(plan.err));
        QVERIFY2(plan.err.contains("warning: " + file + ": not run here, so not checked: the planar PKM: planar-pkm.planning.intervals must be in 2 .. 100000"),
                 qPrintable(plan.err));
        // The robot run: refused, with every problem of its sections at once (its planning's beside
        // its robot's: h_min was said only once the distal length was mended).
        p.activate(PlanarPkmCase::kKind);
        p.robotCase<PlanarPkmCase>().pkm.legLength = -1.0;
        p.robotCase<PlanarPkmCase>().settings.hMin = -1.0;
        saveProjectFile(p, file.toStdString());
        const Run refused = cli({"plan", file, "--out", dir.filePath("plan.csv")});
        QCOMPARE(refused.code, 2);
        for (const char* field : {"planar-pkm.robot.", "planar-pkm.planning.intervals must be in 2 .. 100000", "planar-pkm.planning.h_min must be > 0 s"})
            QVERIFY2(refused.err.contains(field), qPrintable(field + (": " + refused.err)));
        QVERIFY2(!refused.err.contains("sample"), qPrintable(refused.err));  // no sample judged against N = -3
    }

    void solveRunsTheArmsIkWhateverItsPlanningsN()
    {
        // An arm project with its planning's N at 1: solve refused it (exit 2, "serial-arm-planning.
        // intervals must be in 2 .. 100000"), though the IK does not use N; it solves, warning of it.
        QTemporaryDir dir;
        Project p;
        p.robotCase<SerialArmCase>().scenario.pathSpec.count = 50;
        p.robotCase<SerialArmCase>().planning.intervals = 1;
        const QString file = dir.filePath("arm-n1.json");
        saveProjectFile(p, file.toStdString());
        const Run solve = cli({"solve", file, "--out", dir.filePath("joints.csv")});
        QVERIFY2(solve.code == 0, qPrintable(solve.err));
        QVERIFY2(solve.err.contains("warning: " + file + ": not used by solve: serial-arm-planning.intervals must be in 2 .. 100000"),
                 qPrintable(solve.err));
        QVERIFY2(solve.out.contains("50: 50 converged"), qPrintable(solve.out));
        // The arm's own problem still refuses it.
        p.robotCase<SerialArmCase>().scenario.arm.links[0].length = -1.0;
        saveProjectFile(p, file.toStdString());
        const Run refused = cli({"solve", file, "--out", dir.filePath("joints.csv")});
        QCOMPARE(refused.code, 2);
        QVERIFY2(refused.err.contains("serial-arm.robot.links[0].length"), qPrintable(refused.err));
    }

    void aHugeValueIsPrintedInExponentFormAndSolveNamesAnotherRobotsBuiltIn()
    {
        // --ee-mass 1e300 printed its work and peak torque as 300-digit numbers.
        const Run huge = cli({"plan", "five-bar-pick", "--ee-mass", "1e300", "--intervals", "6", "--out", "-"});
        QCOMPARE(huge.code, 1);
        QVERIFY2(huge.err.contains("EE mass 1.00e+300 kg"), qPrintable(huge.err));
        QVERIFY2(!huge.err.contains(QRegularExpression("[0-9]{16}")), qPrintable(huge.err));
        // `solve five-bar-pick`: "no such file and no built-in of that name", as for a typo.
        const Run solve = cli({"solve", "five-bar-pick"});
        QCOMPARE(solve.code, 2);
        QVERIFY2(solve.err.contains("'five-bar-pick' is a built-in of the planar five-bar, which has no IK path") &&
                     solve.err.contains("variplan-cli plan five-bar-pick plans it"),
                 qPrintable(solve.err));
        // The study table's largest force to four significant digits (the five-bar's 0.73 N m read "0.7").
        const Run study = cli({"study", "ee-mass", "five-bar-pick", "--values", "0.25", "--intervals", "6"});
        QCOMPARE(study.code, 0);
        QVERIFY2(study.out.contains(QRegularExpression(" 0\\.\\d{4} ")), qPrintable(study.out));
        // `kinematics fk` names every limit a pose is past, the legs' strokes with the pose box.
        const Run fk = cli({"kinematics", "fk", "--legs", "2,2,2,2,2,2"});
        QVERIFY2(fk.out.contains("z is outside the pose box") && fk.out.contains("legs 1, 2, 3, 4, 5, 6 would be 2.000000"), qPrintable(fk.out));
    }

    void anAlFlagAPlanDoesNotUseIsSaidToDoNothing()
    {
        // `plan pkm-line --continuation 5` with the default interior point: taken without a word.
        QTemporaryDir dir;
        const Run ipm = cli({"plan", "pkm-line", "--intervals", "6", "--continuation", "5", "--out", dir.filePath("a.csv")});
        QCOMPARE(ipm.code, 0);
        QVERIFY2(ipm.err.contains("warning: --continuation applies to --solver al with --inner ddp or lbfgs; not used by this plan (--solver interior-point)"),
                 qPrintable(ipm.err));
        const Run used = cli({"plan", "pkm-line", "--intervals", "6", "--solver", "al", "--inner", "ddp", "--continuation", "5", "--out", dir.filePath("b.csv")});
        QCOMPARE(used.code, 0);
        QVERIFY2(!used.err.contains("warning"), qPrintable(used.err));
        // --history with Ipopt printed the AL's table empty, and nothing said why.
        const Run history = cli({"plan", "five-bar-pick", "--intervals", "6", "--solver", "ipopt", "--history", "--out", dir.filePath("c.csv")});
        QCOMPARE(history.code, 0);
        QVERIFY2(history.err.contains("warning: --history applies to --solver al (the AL's outer iterations); not used by this plan (--solver ipopt)"),
                 qPrintable(history.err));
        QVERIFY2(!history.out.contains("APEq"), qPrintable(history.out));  // the table's header
        const Run alHistory = cli({"plan", "five-bar-pick", "--intervals", "6", "--solver", "al", "--history", "--out", dir.filePath("d.csv")});
        QCOMPARE(alHistory.code, 0);
        QVERIFY2(!alHistory.err.contains("warning") && alHistory.out.contains("APEq"), qPrintable(alHistory.out + alHistory.err));
    }

    void aFlagsValueOutOfRangeIsNamedByItsFlag()
    {
        // `plan pkm-line --iota -1` said "planar-pkm.planning.weights.iota must be >= 0": a key the
        // user never typed.
        for (const QStringList& args : {QStringList{"plan", "pkm-line", "--iota", "-1"}, QStringList{"study", "ee-mass", "pkm-line", "--iota", "-1"}}) {
            const Run r = cli(args);
            QCOMPARE(r.code, 2);
            QVERIFY2(r.err.contains("--iota -1: planar-pkm.planning.weights.iota must be >= 0"), qPrintable(r.err));
        }
    }

    void aGigabyteFileIsRefusedBeforeItIsRead()
    {
        // A 1 GiB path file (sparse: no disk used) is refused by its size, naming it, exit 2.
        QTemporaryDir dir;
        QFile huge(dir.filePath("huge.csv"));
        QVERIFY(huge.open(QIODevice::WriteOnly));
        QVERIFY(huge.resize(qint64(1) << 30));
        huge.close();
        QFile base(QString(VARIPLAN_BAD_INPUT_DIR) + "/path-nan.json");
        QVERIFY(base.open(QIODevice::ReadOnly));
        QFile scenario(dir.filePath("huge.json"));
        QVERIFY(scenario.open(QIODevice::WriteOnly));
        scenario.write(base.readAll().replace("path-nan.csv", "huge.csv"));
        scenario.close();
        const Run r = cli({"solve", scenario.fileName(), "--out", dir.filePath("out.csv")});
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains("huge.csv: 1024 MiB is larger than the 256 MiB a VariPlan file may have"), qPrintable(r.err));
    }

    void aPathFarBeyondAnyArmIsRefusedNotACrash()
    {
        // A coordinate of 1e155 m or more overflowed the resampling's segment lengths into NaN
        // points: the IK's workers crashed (exit 134-139). Refused, naming the line or the field.
        QTemporaryDir dir;
        QFile csv(dir.filePath("far.csv"));
        QVERIFY(csv.open(QIODevice::WriteOnly));
        csv.write("0.5,0.8\n1e300,0.7\n0.6,0.9\n");
        csv.close();
        QFile base(QString(VARIPLAN_BAD_INPUT_DIR) + "/path-nan.json");
        QVERIFY(base.open(QIODevice::ReadOnly));
        const QByteArray text = base.readAll();
        QFile scenario(dir.filePath("far.json"));
        QVERIFY(scenario.open(QIODevice::WriteOnly));
        scenario.write(QByteArray(text).replace("path-nan.csv", "far.csv"));
        scenario.close();
        const Run r = cli({"solve", scenario.fileName(), "--out", dir.filePath("out.csv")});
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains("far.csv:2: point lies beyond ±1e6 m"), qPrintable(r.err));
        const Run plan = cli({"plan", scenario.fileName(), "--out", dir.filePath("out.csv")});
        QCOMPARE(plan.code, 2);
        QVERIFY2(plan.err.contains("far.csv:2: point lies beyond ±1e6 m"), qPrintable(plan.err));
    }

    void aPipeOrDeviceIsRefusedWithoutBlocking()
    {
        // A FIFO with no writer would block open() for ever, /dev/zero would be read without end:
        // both are refused at once as "not a regular file", exit 2, as a scenario or as its path CSV
        // (a hang would end in cli()'s 120 s wait with code -1).
        QTemporaryDir dir;
        const QString fifo = dir.filePath("pipe.json");
        QCOMPARE(::mkfifo(QFile::encodeName(fifo).constData(), 0600), 0);
        const Run r = cli({"plan", fifo, "--out", dir.filePath("out.csv")});
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains("pipe.json: not a regular file"), qPrintable(r.err));
        QFile base(QString(VARIPLAN_BAD_INPUT_DIR) + "/path-nan.json");
        QVERIFY(base.open(QIODevice::ReadOnly));
        QFile scenario(dir.filePath("zero-path.json"));
        QVERIFY(scenario.open(QIODevice::WriteOnly));
        scenario.write(base.readAll().replace("path-nan.csv", "/dev/zero"));
        scenario.close();
        const Run z = cli({"solve", scenario.fileName(), "--out", dir.filePath("out.csv")});
        QCOMPARE(z.code, 2);
        QVERIFY2(z.err.contains("/dev/zero: not a regular file"), qPrintable(z.err));
    }

    void aKilledSaveLeavesThePreviousFileIntact()
    {
        // SIGKILL at several moments of a run that ends in a large save (4 x 10^5 points, ~64 MB
        // of CSV): the output is always the previous file or the complete new one, never a part
        // (QSaveFile writes a temporary, on Linux an unnamed one, and renames it when complete).
        QTemporaryDir dir;
        const QString out = dir.filePath("joints.csv");
        auto read = [&] {
            QFile f(out);
            return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
        };
        auto restore = [&](const QByteArray& bytes) {
            QFile f(out);
            QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
            f.write(bytes);
        };
        QVERIFY(cli({"solve", "seed000-square", "--out", out}).code == 0);
        const QByteArray previous = read();
        QFile base(QString(VARIPLAN_BAD_INPUT_DIR) + "/base-arm.json");
        QVERIFY(base.open(QIODevice::ReadOnly));
        QJsonObject doc = QJsonDocument::fromJson(base.readAll()).object();
        QJsonObject path = doc["path"].toObject();
        path["points"] = 400000;
        doc["path"] = path;
        QFile big(dir.filePath("big.json"));
        QVERIFY(big.open(QIODevice::WriteOnly));
        big.write(QJsonDocument(doc).toJson());
        big.close();
        const QStringList args{"solve", big.fileName(), "--method", "newton", "--no-worker-column", "--out", out};  // bytes that repeat
        QElapsedTimer t;
        t.start();
        QVERIFY(cli(args).code == 0);
        const qint64 full = t.elapsed();
        const QByteArray complete = read();
        QVERIFY(complete.size() > 10 * 1000 * 1000);
        int killedBeforeTheEnd = 0;
        for (double fraction : {0.3, 0.6, 0.8, 0.9, 0.95, 0.99}) {
            restore(previous);
            QProcess p;
            p.start(VARIPLAN_CLI, args);
            QVERIFY(p.waitForStarted());
            p.waitForFinished(static_cast<int>(fraction * static_cast<double>(full)));
            const bool running = p.state() != QProcess::NotRunning;
            if (running) {
                p.kill();  // SIGKILL
                p.waitForFinished();
                ++killedBeforeTheEnd;
            }
            const QByteArray now = read();
            QVERIFY2(now == previous || now == complete,
                     qPrintable(QString("killed at %1 of the run: %2 bytes, neither file").arg(fraction).arg(now.size())));
        }
        QVERIFY(killedBeforeTheEnd >= 1);
    }

    void solveWritesCsvAndSummary()
    {
        QTemporaryDir dir;
        const QString out = dir.filePath("c.csv");
        const Run r = cli({"solve", "seed000-circle", "--method", "newton", "--threads", "2", "--out", out});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY(r.out.contains("1000: 1000 converged"));
        QVERIFY(r.out.contains("largest step"));
        QVERIFY(r.out.contains("wall time"));
        const auto c = variplan::readJointCsv(out.toStdString());
        QCOMPARE(c.result.size(), std::size_t(1000));
        QVERIFY(c.result.worstError() <= 1e-9);
    }

    void planTimesTheArmAlongItsPath()
    {
        // The drawn path itself timed: one CSV row per path point, the end effector on the path, the
        // time-optimal T below the time-energy one; limits that cannot be met name the path point.
        QTemporaryDir dir;
        const QString energy = dir.filePath("e.csv"), fastest = dir.filePath("f.csv");
        const Run e = cli({"plan", "seed000-circle", "--timing", "path", "--out", energy});
        QVERIFY2(e.code == 0, qPrintable(e.out + e.err));
        QVERIFY(e.out.contains("timed along its IK path"));
        const double offset = e.out.mid(e.out.indexOf("path offset") + 11).trimmed().section(' ', 0, 0).toDouble();
        QVERIFY2(offset > 0 && offset < 1e-12, qPrintable(e.out));  // on the path points to round-off
        const QStringList rows = QString::fromStdString(variplan::readFileText(energy.toStdString())).split('\n', Qt::SkipEmptyParts);
        QCOMPARE(rows.size(), 1001);
        QVERIFY(rows[0].startsWith("k,t,h,q1,q2,q3,qd1"));
        const Run f = cli({"plan", "seed000-circle", "--path-objective", "time-optimal", "--out", fastest});
        QVERIFY2(f.code == 0, qPrintable(f.out + f.err));
        auto travel = [](const QString& summary) {
            const qsizetype at = summary.indexOf("travel time");
            return summary.mid(at + 11).trimmed().section(' ', 0, 0).toDouble();
        };
        QVERIFY2(travel(f.out) > 0 && travel(f.out) < travel(e.out), qPrintable(f.out));
        // The fast mode: TOPP-RA's profile alone, never faster than the optimum and within 0.1 % of it.
        const Run fast = cli({"plan", "seed000-circle", "--reachability-only", "--out", dir.filePath("r.csv")});
        QVERIFY2(fast.code == 0 && fast.out.contains("solver        topp-ra"), qPrintable(fast.out + fast.err));
        QVERIFY(travel(fast.out) >= travel(f.out) && travel(fast.out) < 1.001 * travel(f.out));
        const Run mixed = cli({"plan", "seed000-circle", "--path-objective", "time-energy", "--reachability-only"});
        QVERIFY(mixed.code == 2 && mixed.err.contains("reachability_only"));
        const Run solver = cli({"plan", "seed000-circle", "--reachability-only", "--solver", "ipopt"});
        QVERIFY(solver.code == 2 && solver.err.contains("--reachability-only"));
        // Flags of the joint-space plan do nothing along the path: refused, not ignored.
        for (const char* flag : {"--intervals", "--passages"}) {
            const Run r = cli({"plan", "seed000-circle", "--timing", "path", flag, "3"});
            QVERIFY2(r.code == 2 && r.err.contains(flag) && r.err.contains("along the path"), qPrintable(r.err));
        }
        const Run weak = cli({"plan", "seed000-circle", "--timing", "path", "--torque-limit", "10", "--out", dir.filePath("w.csv")});
        QCOMPARE(weak.code, 1);
        QVERIFY2(weak.out.contains("infeasible") && weak.out.contains("at path point"), qPrintable(weak.out));
        const Run bad = cli({"plan", "seed000-circle", "--timing", "along"});
        QVERIFY(bad.code != 0 && (bad.err + bad.out).contains("--timing"));
        // A study over the torque limit along the path: one row per value, a higher limit never slower.
        const Run study = cli({"study", "torque-limit", "seed000-circle", "--timing", "path", "--values", "60,100",
                               "--out", dir.filePath("s.csv")});
        QVERIFY2(study.code == 0 && study.out.contains("along the path"), qPrintable(study.out + study.err));
        const QStringList srows = QString::fromStdString(variplan::readFileText(dir.filePath("s.csv").toStdString())).split('\n', Qt::SkipEmptyParts);
        QCOMPARE(srows.size(), 3);
        QVERIFY(srows[1].section(',', 2, 2).toDouble() > srows[2].section(',', 2, 2).toDouble());
        const Run pkm = cli({"plan", "seed001-line", "--timing", "path"});
        QVERIFY(pkm.code != 0 && (pkm.err + pkm.out).contains("--timing: applies to the serial arm only"));
    }

    void defaultOutputNameAndThreadIndependence()
    {
        QTemporaryDir dir;
        QCOMPARE(cli({"solve", "seed000-square", "--threads", "1", "--no-worker-column"}, dir.path()).code, 0);
        QFile a(dir.filePath("arm-square-joints.csv"));  // seed000-square is arm-square's former name: the output takes the name
        QVERIFY(a.open(QIODevice::ReadOnly));
        const QByteArray one = a.readAll();
        QCOMPARE(cli({"solve", "seed000-square", "--threads", "8", "--no-worker-column", "--out", "b.csv"}, dir.path()).code, 0);
        QFile b(dir.filePath("b.csv"));
        QVERIFY(b.open(QIODevice::ReadOnly));
        QCOMPARE(b.readAll(), one);
    }

    void savedScenarioRunsAgain()
    {
        QTemporaryDir dir;
        const QString file = dir.filePath("mine.json");
        QCOMPARE(cli({"export-scenario", "seed000-lozenge", file}).code, 0);
        const Run r = cli({"solve", file, "--method", "newton", "--out", dir.filePath("l.csv")});
        QVERIFY2(r.code == 0, qPrintable(r.err));
    }

    void badInputIsNamed_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("expected");
        QTest::newRow("no command") << QStringList{} << "no command";
        QTest::newRow("unknown command") << QStringList{"fly"} << "unknown command 'fly'";
        QTest::newRow("unknown flag") << QStringList{"solve", "seed000-circle", "--speed", "3"} << "speed";
        QTest::newRow("bad method") << QStringList{"solve", "seed000-circle", "--method", "magic"} << "--method";
        QTest::newRow("bad threads") << QStringList{"solve", "seed000-circle", "--threads", "two"} << "--threads";
        QTest::newRow("negative threads") << QStringList{"solve", "seed000-circle", "--threads", "-1"} << "--threads";
        QTest::newRow("bad k0") << QStringList{"solve", "seed000-circle", "--k0-mm", "-1"} << "initial_gain";
        QTest::newRow("bad criterion") << QStringList{"solve", "seed000-circle", "--criterion", "x"} << "--criterion";
        QTest::newRow("no scenario") << QStringList{"solve"} << "SCENARIO";
        QTest::newRow("missing scenario") << QStringList{"solve", "nowhere.json"} << "nowhere.json";
        QTest::newRow("bad table") << QStringList{"reproduce", "table9"} << "table9";
        QTest::newRow("bad repeats") << QStringList{"reproduce", "table3", "--repeats", "0"} << "--repeats";
    }
    void badInputIsNamed()
    {
        QFETCH(QStringList, args);
        QFETCH(QString, expected);
        const Run r = cli(args);
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains(expected), qPrintable(r.err));
    }

    void badScenarioFileNamesFieldAndFile()
    {
        QTemporaryDir dir;
        const QString file = dir.filePath("bad.json");
        QCOMPARE(cli({"export-scenario", "seed000-circle", file}).code, 0);
        QFile f(file);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QByteArray json = f.readAll();
        f.close();
        json.replace("\"radius\": 0.2", "\"radius\": \"big\"");
        QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
        f.write(json);
        f.close();
        const Run r = cli({"solve", file});
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains("bad.json") && r.err.contains("path.radius"), qPrintable(r.err));
    }

    void failedWriteKeepsTheOldCsv()
    {
        QTemporaryDir dir;
        const Run r = cli({"solve", "seed000-circle", "--out", dir.filePath("no/such/dir/x.csv")});
        QCOMPARE(r.code, 2);
        QVERIFY(r.err.contains("x.csv"));
    }

    void planWritesTrajectoryAndSummary()
    {
        QTemporaryDir dir;
        const QString out = dir.filePath("line.csv");
        const Run r = cli({"plan", "seed001-line", "--solver", "ipopt", "--intervals", "12", "--out", out});
        QVERIFY2(r.code == 0, qPrintable(r.err + r.out));
        QVERIFY(r.out.contains("ipopt: optimal"));
        QVERIFY(r.out.contains("travel time"));
        QFile f(out);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QList<QByteArray> lines = f.readAll().split('\n');
        QVERIFY(lines[0].startsWith("k,t,h,x,y,vx,vy,ax,ay,tau1,tau2,cost,power,work,slider1,slider2,manipulability"));
        QCOMPARE(lines.size(), 12 + 3);  // header, N + 1 samples, trailing newline
        QVERIFY(!f.fileName().isEmpty() && !lines[5].contains("nan"));
        // cost and work so far: 0 on row 0 (cost held interval 0's own), rising, the printed cost on row N.
        const int costColumn = 11, workColumn = 13;
        QCOMPARE(lines[1].split(',')[costColumn].toDouble(), 0.0);
        QCOMPARE(lines[1].split(',')[workColumn].toDouble(), 0.0);
        QVERIFY(lines[2].split(',')[costColumn].toDouble() > 0.0);
        QVERIFY(lines[12].split(',')[costColumn].toDouble() < lines[13].split(',')[costColumn].toDouble());
        const QString printed = r.out.split('\n').filter("cost    ").value(0).section(' ', 1, -1, QString::SectionSkipEmpty).section(' ', 0, 0);
        QVERIFY2(std::abs(lines[13].split(',')[costColumn].toDouble() - printed.toDouble()) <= 1e-6 * printed.toDouble(), qPrintable(printed));
    }

    void aNanInTheModelIsReportedByStageAndExitsOne_data()
    {
        QTest::addColumn<QString>("solver");
        QTest::addColumn<QString>("inner");
        QTest::newRow("ipopt") << "ipopt" << "ddp";
        QTest::newRow("al ddp") << "al" << "ddp";
        QTest::newRow("al lbfgs") << "al" << "lbfgs";
    }
    void aNanInTheModelIsReportedByStageAndExitsOne()
    {
        // A poisoned kernel (InjectedFault.h: the force Hessian NaN at stage 3 of the initial path)
        // stops the solve with the stage, the quantity, the robot and the state, and exit 1; the
        // output file is not written (the failed iterate goes beside it).
        QFETCH(QString, solver);
        QFETCH(QString, inner);
        QTemporaryDir dir;
        const QString out = dir.filePath("plan.csv");
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert("VARIPLAN_INJECT_NAN_HESSIAN_AT_STAGE", "3");
        const Run r = cli({"plan", "seed001-line", "--intervals", "10", "--solver", solver, "--inner", inner, "--out", out}, {}, env);
        QCOMPARE(r.code, 1);
        QVERIFY2(r.out.contains("failed (non-finite force Hessian at stage 3 of 10 of the planar PKM 'seed001-pkm': q = ("), qPrintable(r.out));
        QVERIFY2(r.out.contains("accelerations = (") && r.out.contains(", h = "), qPrintable(r.out));
        QVERIFY(!QFile::exists(out));
        // Without the fault the same command plans (the hook is off unless the environment names a stage).
        QCOMPARE(cli({"plan", "seed001-line", "--intervals", "10", "--solver", solver, "--inner", inner, "--out", out}).code, 0);
    }

    void aFailedRunNeverReplacesTheOutputFile()
    {
        // A good plan, then the same --out with force limits the machine cannot hold: exit 1,
        // the good file untouched, the failed iterate beside it under a name the summary gives.
        QTemporaryDir dir;
        const QString out = dir.filePath("plan.csv");
        QCOMPARE(cli({"plan", "seed001-line", "--out", out}).code, 0);
        QFile good(out);
        QVERIFY(good.open(QIODevice::ReadOnly));
        const QByteArray before = good.readAll();
        good.close();
        const QString bad = dir.filePath("weak.json");
        QCOMPARE(cli({"export-scenario", "seed001-line", bad}).code, 0);
        QFile f(bad);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QJsonObject doc = QJsonDocument::fromJson(f.readAll()).object();
        f.close();
        QJsonObject robot = doc["robot"].toObject();
        robot["force_max"] = QJsonArray{1.0, 1.0};
        robot["force_min"] = QJsonArray{-1.0, -1.0};
        doc["robot"] = robot;
        QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
        f.write(QJsonDocument(doc).toJson());
        f.close();
        const Run r = cli({"plan", bad, "--out", out});
        QCOMPARE(r.code, 1);
        QVERIFY2(r.out.contains("plan.failed.csv") && r.out.contains("--out left as it was"), qPrintable(r.out));
        QVERIFY(good.open(QIODevice::ReadOnly));
        QCOMPARE(good.readAll(), before);
        QVERIFY(QFile::exists(dir.filePath("plan.failed.csv")));
        // A solve with points out of reach: exit 1, the same rule.
        const QString far = dir.filePath("far.json");
        QCOMPARE(cli({"export-scenario", "seed000-circle", far}).code, 0);
        QFile farFile(far);
        QVERIFY(farFile.open(QIODevice::ReadOnly));
        doc = QJsonDocument::fromJson(farFile.readAll()).object();
        farFile.close();
        QJsonObject path = doc["path"].toObject();
        path["centre"] = QJsonArray{1.3, 0.5};  // the circle leaves the 1.5 m reach
        doc["path"] = path;
        QVERIFY(farFile.open(QIODevice::WriteOnly | QIODevice::Truncate));
        farFile.write(QJsonDocument(doc).toJson());
        farFile.close();
        const QString joints = dir.filePath("joints.csv");
        QCOMPARE(cli({"solve", "seed000-circle", "--method", "newton", "--out", joints}).code, 0);
        QFile j(joints);
        QVERIFY(j.open(QIODevice::ReadOnly));
        const QByteArray goodJoints = j.readAll();
        j.close();
        const Run s = cli({"solve", far, "--method", "newton", "--out", joints});
        QCOMPARE(s.code, 1);
        QVERIFY2(s.out.contains("FAILED") && s.out.contains("joints.failed.csv"), qPrintable(s.out));
        QVERIFY(j.open(QIODevice::ReadOnly));
        QCOMPARE(j.readAll(), goodJoints);
    }

    void ctrlCCancelsALongPlanWithExitStatusThree()
    {
        QTemporaryDir dir;
        QProcess p;
        p.setWorkingDirectory(dir.path());
        // The hexapod at N = 30 takes the AL's DDP inner loop ~35 s (the default interior point, and
        // the AL on it, plan it in under a second: too close to the signal).
        p.start(VARIPLAN_CLI, {"plan", "seed001-hexapod", "--intervals", "30", "--solver", "al", "--inner", "ddp", "--out", "long.csv"});
        QVERIFY(p.waitForStarted());
        QTest::qWait(800);
        QVERIFY(p.state() == QProcess::Running);
        ::kill(static_cast<pid_t>(p.processId()), SIGINT);
        QElapsedTimer t;
        t.start();
        QVERIFY(p.waitForFinished(20000));
        // About a second in a release build; sanitizer builds run several times slower (6.4 s
        // under ASan on the 2-core CI machine), so the bound only catches a run that ignores the signal.
        QVERIFY2(t.elapsed() < 15000, qPrintable(QString::number(t.elapsed())));
        QCOMPARE(p.exitStatus(), QProcess::NormalExit);
        QCOMPARE(p.exitCode(), 3);
        QVERIFY(!QFile::exists(dir.filePath("long.csv")));
        QVERIFY(QFile::exists(dir.filePath("long.cancelled.csv")));
        QVERIFY(QString(p.readAllStandardOutput()).contains("cancelled"));
    }

    void badInputCorpus_data()
    {
        // tests/data/bad/cases.txt: exit status, message fragment, arguments (docs/reliability.md).
        QTest::addColumn<int>("code");
        QTest::addColumn<QString>("fragment");
        QTest::addColumn<QStringList>("args");
        QFile f(QStringLiteral(VARIPLAN_BAD_INPUT_DIR) + "/cases.txt");
        QVERIFY(f.open(QIODevice::ReadOnly | QIODevice::Text));
        int n = 0;
        while (!f.atEnd()) {
            const QString line = QString::fromUtf8(f.readLine()).chopped(1);
            if (line.isEmpty() || line.startsWith('#')) continue;
            const QStringList fields = line.split('\t');
            QVERIFY2(fields.size() == 3, qPrintable(line));
            const QStringList args = fields[2].split(' ', Qt::SkipEmptyParts);
            QTest::newRow(qPrintable(QStringLiteral("%1: %2").arg(++n).arg(fields[2].left(60)))) << fields[0].toInt() << fields[1] << args;
        }
        QVERIFY2(n >= 60, "the corpus holds at least 60 cases");
    }

    void badInputCorpus()
    {
        QFETCH(int, code);
        QFETCH(QString, fragment);
        QFETCH(QStringList, args);
        QTemporaryDir scratch;
        const QString out = scratch.filePath("out.csv");
        for (QString& a : args)
            if (a == "OUT") a = out;
        const Run r = cli(args, QStringLiteral(VARIPLAN_BAD_INPUT_DIR));
        QVERIFY2(r.code == code, qPrintable(QString("exit %1, expected %2\n%3%4").arg(r.code).arg(code).arg(r.err, r.out)));
        QVERIFY2((r.err + r.out).contains(fragment), qPrintable(QString("'%1' not in:\n%2%3").arg(fragment, r.err, r.out)));
        QVERIFY2(!QFile::exists(out), "a failed run wrote --out");  // exit 1 writes out.failed.csv, 2 nothing
        if (code == 2) QVERIFY2(r.err.startsWith("variplan-cli:"), qPrintable(r.err));
    }

    void theFiveBarIsListedExportedAndPlannedFromItsFile()
    {
        // The fourth robot through the CLI alone: listed, exported as an editable file, planned from
        // it with either solver (they agree), its torques and margins in the CSV; a name that is no
        // built-in is refused by name.
        QTemporaryDir dir;
        QVERIFY(cli({"scenarios"}).out.contains("five-bar-pick  (the planar five-bar: variplan-cli plan)"));
        QVERIFY(cli({"plan", "--help"}).out.contains("the planar five-bar: five-bar-pick, or a variplan-five-bar file"));
        const QString file = dir.filePath("five-bar.json");
        QCOMPARE(cli({"export-scenario", "five-bar-pick", file}).code, 0);
        // The default planner (the interior point), the AL and Ipopt.
        const Run ipm = cli({"plan", file, "--intervals", "12", "--out", dir.filePath("ipm.csv")});
        const Run al = cli({"plan", file, "--intervals", "12", "--solver", "al", "--out", dir.filePath("al.csv")});
        const Run ipopt = cli({"plan", file, "--intervals", "12", "--solver", "ipopt", "--out", dir.filePath("ipopt.csv")});
        QVERIFY2(ipm.code == 0 && ipm.out.contains("interior-point: optimal") && ipm.out.contains("planar five-bar, working mode +-"),
                 qPrintable(ipm.err + ipm.out));
        QVERIFY2(al.code == 0 && al.out.contains("al: optimal") && al.out.contains("planar five-bar, working mode +-"), qPrintable(al.err + al.out));
        QVERIFY2(ipopt.code == 0 && ipopt.out.contains("ipopt: optimal") && ipopt.out.contains("peak torque"), qPrintable(ipopt.err + ipopt.out));
        auto objective = [](const Run& r) { return r.out.split('\n').filter("objective").value(0).section(' ', -1).toDouble(); };
        QVERIFY(std::abs(objective(al) - objective(ipopt)) < 1e-4 * objective(ipopt));
        QVERIFY(std::abs(objective(ipm) - objective(ipopt)) < 1e-6 * objective(ipopt));
        QFile f(dir.filePath("al.csv"));
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QList<QByteArray> lines = f.readAll().split('\n');
        QCOMPARE(lines[0], QByteArray("k,t,h,x,y,vx,vy,ax,ay,tau1,tau2,cost,power,work,theta1,theta2,type1_1,type1_2,type2"));
        QCOMPARE(lines.size(), 13 + 2);
        const Run bad = cli({"export-scenario", "five-bar-nope", dir.filePath("x.json")});
        QVERIFY2(bad.code == 2 && bad.err.contains("'five-bar-nope' is not a built-in"), qPrintable(bad.err));
    }

    void planTheHexapodAndCheckItsKinematicsFromTheShell()
    {
        // seed001-hexapod plans (Ipopt, a short N), its CSV carries the six legs and forces, the saved
        // scenario plans again with the AL, and the kinematics commands invert each other.
        QTemporaryDir dir;
        const QString out = dir.filePath("hex.csv");
        const Run r = cli({"plan", "seed001-hexapod", "--solver", "ipopt", "--intervals", "8", "--out", out});
        QVERIFY2(r.code == 0, qPrintable(r.err + r.out));
        QVERIFY(r.out.contains("6-leg Gough-Stewart platform") && r.out.contains("ipopt: optimal") && r.out.contains("largest leg force"));
        QFile f(out);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QList<QByteArray> lines = f.readAll().split('\n');
        QVERIFY(lines[0].startsWith("k,t,h,x,y,z,roll,pitch,yaw,") && lines[0].contains("l6,f1,f2,f3,f4,f5,f6,cost,power,work"));
        QCOMPARE(lines.size(), 8 + 3);
        const QString file = dir.filePath("gough-stewart.json");
        QCOMPARE(cli({"export-scenario", "seed001-hexapod", file}).code, 0);
        const Run again = cli({"plan", file, "--intervals", "4", "--out", dir.filePath("plan.csv")});
        QVERIFY2(again.code == 0 && again.out.contains("interior-point: optimal"), qPrintable(again.err + again.out));  // the default planner
        QVERIFY(cli({"scenarios"}).out.contains("seed001-hexapod"));

        const Run ik = cli({"kinematics", "ik", "--pose", "-0.1,0.05,1.1,0.1,-0.05,0.3"});
        QVERIFY2(ik.code == 0, qPrintable(ik.err));
        const QString legLine = ik.out.split('\n').filter("leg lengths").value(0);
        const QString legs = legLine.mid(QString("leg lengths   ").size()).section(" m", 0, 0).remove(' ');
        QCOMPARE(legs.count(','), 5);
        const Run fk = cli({"kinematics", "fk", "--legs", legs});
        QVERIFY2(fk.code == 0, qPrintable(fk.err));
        // The legs went through 9 printed digits: the pose comes back to ~1e-8.
        auto numbersOn = [&](const QString& prefix) {
            const QString line = fk.out.split('\n').filter(prefix).value(0).mid(prefix.size());
            QList<double> v;
            for (const QString& part : line.section(" m", 0, 0).section(" rad", 0, 0).split(',')) v.append(part.trimmed().toDouble());
            return v;
        };
        const QList<double> position = numbersOn("position      "), angles = numbersOn("roll-pitch-yaw ");
        const QList<double> expected{-0.1, 0.05, 1.1, 0.1, -0.05, 0.3};
        QCOMPARE(position.size() + angles.size(), 6);
        for (int i = 0; i < 6; ++i) QVERIFY2(std::abs((position + angles)[i] - expected[i]) < 1e-7, qPrintable(fk.out));
        QVERIFY(fk.out.contains("converged in"));
        // The level home pose back from its legs: angles of 1e-16 rad read 0.0000 deg, not -0.0000.
        const Run home = cli({"kinematics", "fk", "--legs", "1.21866003,1.21866003,1.21866003,1.21866003,1.21866003,1.21866003"});
        QVERIFY2(home.code == 0 && home.out.contains("(0.0000, 0.0000, 0.0000 deg)") && !home.out.contains("-0.0000"), qPrintable(home.out));
        // The paper's ZYZ angles in, the same legs out; the level pose is flagged as ZYZ-singular.
        const Run level = cli({"kinematics", "ik", "--position", "0,0,1", "--zyz", "0,0,0"});
        QVERIFY(level.out.contains("theta = 0: the paper's angles are singular here"));
        QVERIFY(level.out.contains("workspace     inside"));
        const Run outside = cli({"kinematics", "ik", "--pose", "0,0,1.6,0,0,0"});
        QVERIFY(outside.out.contains("workspace     outside: z is outside the pose box"));
    }

    void planExportsTheKinematicInitialSolution()
    {
        // --initial: the trapezoidal profile the planner starts from (Fig. 7), as a plan CSV, so it can
        // be plotted beside the optimum; slower than the optimum, same columns.
        QTemporaryDir dir;
        const QString init = dir.filePath("init.csv"), opt = dir.filePath("opt.csv");
        const Run r = cli({"plan", "seed001-line", "--initial", "--intervals", "12", "--out", init});
        QVERIFY2(r.code == 0, qPrintable(r.err + r.out));
        QVERIFY(r.out.contains("kinematic initial solution") && r.out.contains("not optimised"));
        QCOMPARE(cli({"plan", "seed001-line", "--solver", "ipopt", "--intervals", "12", "--out", opt}).code, 0);
        auto lastTime = [](const QString& file) {
            QFile f(file);
            if (!f.open(QIODevice::ReadOnly)) return -1.0;
            const QList<QByteArray> lines = f.readAll().trimmed().split('\n');
            return lines.size() == 14 ? lines.back().split(',')[1].toDouble() : -1.0;  // header + 13 samples
        };
        const double tInit = lastTime(init), tOpt = lastTime(opt);
        QVERIFY2(tInit > tOpt && tOpt > 0, qPrintable(QString("%1 vs %2").arg(tInit).arg(tOpt)));
        QFile a(init), b(opt);
        QVERIFY(a.open(QIODevice::ReadOnly) && b.open(QIODevice::ReadOnly));
        QCOMPARE(a.readLine(), b.readLine());  // the same header
        // The hexapod's too (its 6-DOF CSV), and the help names the flag.
        QCOMPARE(cli({"plan", "seed001-hexapod", "--initial", "--out", dir.filePath("h.csv")}).code, 0);
        QVERIFY(cli({"plan", "--help"}).out.contains("--initial"));
    }

    void planRunsASavedScenario()
    {
        QTemporaryDir dir;
        const QString file = dir.filePath("line.json");
        QCOMPARE(cli({"export-scenario", "seed001-line", file}).code, 0);
        const Run r = cli({"plan", file, "--solver", "ipopt", "--intervals", "10", "--out", dir.filePath("l.csv")});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY(r.out.contains("optimal"));
    }

    void planTimesTheSerialArmAlongItsIkPath()
    {
        QTemporaryDir dir;
        const QString out = dir.filePath("serial-arm.csv");
        const Run r = cli({"plan", "seed000-circle", "--solver", "ipopt", "--intervals", "10", "--passages", "2", "--out", out});
        QVERIFY2(r.code == 0, qPrintable(r.err + r.out));
        QVERIFY(r.out.contains("3-joint arm in joint space"));
        QVERIFY(r.out.contains("ipopt: optimal"));
        QVERIFY(r.out.contains("path offset"));
        QFile f(out);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QList<QByteArray> lines = f.readAll().split('\n');
        QCOMPARE(lines[0], QByteArray("k,t,h,q1,q2,q3,qd1,qd2,qd3,qdd1,qdd2,qdd3,tau1,tau2,tau3,cost,power,work,x,y"));
        QCOMPARE(lines.size(), 10 + 3);
        // The first sample is the IK solution at the circle's first point, (0.5, 0.5) m, at rest.
        const QList<QByteArray> first = lines[1].split(',');
        QVERIFY(std::abs(first[18].toDouble() - 0.5) < 1e-6 && std::abs(first[19].toDouble() - 0.5) < 1e-6);
        QCOMPARE(first[6].toDouble(), 0.0);
        // An exported arm scenario file plans the same way.
        const QString file = dir.filePath("circle.json");
        QCOMPARE(cli({"export-scenario", "seed000-circle", file}).code, 0);
        const Run fromFile = cli({"plan", file, "--solver", "ipopt", "--intervals", "10", "--passages", "2", "--out", out});
        QVERIFY2(fromFile.code == 0, qPrintable(fromFile.err));
    }

    void planRejectsBadInput_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("expected");
        QTest::newRow("scenario") << QStringList{"plan", "seed001-circle"} << "seed001-circle";
        QTest::newRow("scenario file") << QStringList{"plan", "/nonexistent/plan.json"} << "plan.json";
        QTest::newRow("solver") << QStringList{"plan", "seed001-line", "--solver", "magic"} << "--solver";
        QTest::newRow("weight") << QStringList{"plan", "seed001-line", "--iota", "-1"} << "weights.iota";
        QTest::newRow("mass") << QStringList{"plan", "seed001-line", "--ee-mass", "0"} << "end_effector_mass";
        QTest::newRow("intervals") << QStringList{"plan", "seed001-line", "--intervals", "1"} << "intervals";
        QTest::newRow("arm delta") << QStringList{"plan", "seed000-circle", "--delta", "1"} << "--delta";
        QTest::newRow("pkm torque limit") << QStringList{"plan", "seed001-line", "--torque-limit", "5"} << "--torque-limit";
        QTest::newRow("arm passages") << QStringList{"plan", "seed000-circle", "--passages", "40"} << "passages";
        QTest::newRow("arm torque limit") << QStringList{"plan", "seed000-circle", "--torque-limit", "-3"} << "torque_limit";
        QTest::newRow("preconditioner") << QStringList{"plan", "seed001-line", "--preconditioner", "magic"} << "--preconditioner";
        QTest::newRow("study parameter") << QStringList{"study", "colour", "seed001-line"} << "colour";
        QTest::newRow("study values") << QStringList{"study", "iota", "seed001-line", "--values", "1,x"} << "--values";
        QTest::newRow("study negative") << QStringList{"study", "iota", "seed001-line", "--values", "-1"} << "weights.iota";
    }
    void planRejectsBadInput()
    {
        QFETCH(QStringList, args);
        QFETCH(QString, expected);
        const Run r = cli(args);
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains(expected), qPrintable(r.err));
    }

    void reproduceTableOnePrintsBothColumns()
    {
        const Run r = cli({"reproduce", "table1"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY(r.out.contains("11312173"));  // the paper's figure
        QVERIFY(r.out.contains("our iterations"));
        QVERIFY(r.out.contains("Settings"));
    }
};

QTEST_GUILESS_MAIN(TestCli)
#include "test_cli.moc"
