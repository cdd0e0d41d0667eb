// variplan-fuzz-seeds DIR: writes each fuzz target's seed inputs under DIR/<target>/ (the
// project's writers make them, so they follow the formats). tests/fuzz/run-fuzzers.sh calls it.

#include "FuzzTargets.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <iostream>

int main(int argc, char** argv)
{
    QCoreApplication app(argc, argv);
    if (argc != 2) {
        std::cerr << "usage: variplan-fuzz-seeds DIR\n";
        return 2;
    }
    for (const variplan::fuzz::FuzzTarget& target : variplan::fuzz::fuzzTargets()) {
        const QString dir = QDir(QString::fromLocal8Bit(argv[1])).filePath(target.name);
        if (!QDir().mkpath(dir)) {
            std::cerr << "variplan-fuzz-seeds: cannot create " << dir.toStdString() << "\n";
            return 2;
        }
        for (const variplan::fuzz::SeedInput& seed : variplan::fuzz::seedInputs(target.name)) {
            QFile f(QDir(dir).filePath(QString::fromStdString(seed.name)));
            if (!f.open(QIODevice::WriteOnly) || f.write(seed.bytes.data(), static_cast<qint64>(seed.bytes.size())) != static_cast<qint64>(seed.bytes.size())) {
                std::cerr << "variplan-fuzz-seeds: cannot write " << f.fileName().toStdString() << "\n";
                return 2;
            }
        }
    }
    return 0;
}
