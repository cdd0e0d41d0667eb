// The fuzz targets (tests/fuzz) as a regression suite: every target accepts its seeds (valid
// documents written by the project's own writers, which also pass the save-load-again and
// initial-solution checks), and no input the fuzzers ever found -- tests/data/fuzz/<target>/, one
// file per finding, named after what it broke -- nor any bad-input file of tests/data/bad/ gives
// a finding (a crash, an unexpected exception, a broken property) any more.
#include "FuzzTargets.h"

#include <QDir>
#include <QFile>
#include <QtTest>

using variplan::fuzz::FuzzTarget;

namespace {

const FuzzTarget& target(const QString& name)
{
    for (const FuzzTarget& t : variplan::fuzz::fuzzTargets())
        if (name == t.name) return t;
    qFatal("no fuzz target %s", qPrintable(name));
}

QByteArray fileBytes(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

/// Runs `input` through the target; the finding's message, empty when there is none.
QString findingOf(const FuzzTarget& t, const QByteArray& input, bool* accepted = nullptr)
{
    try {
        const bool ok = t.run(std::string_view(input.constData(), static_cast<std::size_t>(input.size())));
        if (accepted) *accepted = ok;
        return {};
    } catch (const std::exception& e) {
        return QString::fromStdString(e.what());
    } catch (...) {
        return "a non-standard exception";
    }
}

/// tests/data/bad/cases.txt's argument lists as command-line inputs (one argument per line).
QList<QByteArray> badCommandLines()
{
    QList<QByteArray> lines;
    for (const QByteArray& line : fileBytes(QStringLiteral(VARIPLAN_BAD_INPUT_DIR) + "/cases.txt").split('\n')) {
        if (line.isEmpty() || line.startsWith('#')) continue;
        const QList<QByteArray> fields = line.split('\t');
        if (fields.size() == 3) lines << fields[2].split(' ').join('\n');
    }
    return lines;
}

}  // namespace

class TestFuzzRegressions : public QObject {
    Q_OBJECT
private slots:
    void initTestCase()
    {
        // The bad-input cases name their files relative to their folder, as test_cli runs them.
        QVERIFY(QDir::setCurrent(QStringLiteral(VARIPLAN_BAD_INPUT_DIR)));
    }

    void everyTargetAcceptsItsSeeds_data()
    {
        QTest::addColumn<QString>("target");
        QTest::addColumn<QByteArray>("input");
        for (const FuzzTarget& t : variplan::fuzz::fuzzTargets()) {
            const auto seeds = variplan::fuzz::seedInputs(t.name);
            QVERIFY2(!seeds.empty(), t.name);
            for (const auto& seed : seeds)
                QTest::newRow(qPrintable(QString("%1/%2").arg(t.name, QString::fromStdString(seed.name))))
                    << QString(t.name) << QByteArray::fromStdString(seed.bytes);
        }
    }
    void everyTargetAcceptsItsSeeds()
    {
        QFETCH(QString, target);
        QFETCH(QByteArray, input);
        bool accepted = false;
        const QString finding = findingOf(::target(target), input, &accepted);
        QVERIFY2(finding.isEmpty(), qPrintable(finding));
        QVERIFY2(accepted, "a valid document written by the program is rejected");
    }

    void noFindingFromAnyKnownInput_data()
    {
        QTest::addColumn<QString>("target");
        QTest::addColumn<QByteArray>("input");
        int findings = 0;
        for (const FuzzTarget& t : variplan::fuzz::fuzzTargets()) {
            const QDir dir(QStringLiteral(VARIPLAN_FUZZ_DATA_DIR) + "/" + t.name);
            for (const QString& f : dir.entryList(QDir::Files)) {
                QTest::newRow(qPrintable(QString("%1/%2").arg(t.name, f))) << QString(t.name) << fileBytes(dir.filePath(f));
                ++findings;
            }
            const QString name = t.name;
            const QDir bad(QStringLiteral(VARIPLAN_BAD_INPUT_DIR));
            if (name.endsWith("-json"))
                for (const QString& f : bad.entryList({"*.json"}, QDir::Files))
                    QTest::newRow(qPrintable(QString("%1 <- bad/%2").arg(t.name, f))) << name << fileBytes(bad.filePath(f));
            if (name.endsWith("-csv"))
                for (const QString& f : bad.entryList({"*.csv"}, QDir::Files))
                    QTest::newRow(qPrintable(QString("%1 <- bad/%2").arg(t.name, f))) << name << fileBytes(bad.filePath(f));
            if (name == "command-line") {
                int n = 0;
                for (const QByteArray& args : badCommandLines())
                    QTest::newRow(qPrintable(QString("command-line <- cases.txt %1").arg(++n))) << name << args;
                QVERIFY(n >= 60);
            }
        }
        qInfo("%d fuzz findings kept as regressions", findings);
    }
    void noFindingFromAnyKnownInput()
    {
        QFETCH(QString, target);
        QFETCH(QByteArray, input);
        const QString finding = findingOf(::target(target), input);
        QVERIFY2(finding.isEmpty(), qPrintable(finding));
    }

    void aCaseOfTheCorpusIsRejectedNotAccepted()
    {
        // The targets tell a rejection from an acceptance: the corpus's command lines are all bad.
        const FuzzTarget& cli = ::target("command-line");
        int accepted = 0;
        for (const QByteArray& args : badCommandLines()) {
            bool ok = false;
            QVERIFY(findingOf(cli, args, &ok).isEmpty());
            if (ok) ++accepted;
        }
        // A few cases are bad only when run (an unreachable path, a force limit the solve finds too low).
        QVERIFY2(accepted < 30, qPrintable(QString("%1 bad command lines accepted by the check").arg(accepted)));
    }
};

QTEST_GUILESS_MAIN(TestFuzzRegressions)
#include "test_fuzz_regressions.moc"
