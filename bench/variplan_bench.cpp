// variplan-bench: the figures of docs/benchmarks.md, one section per file (BenchSections.h lists them).
#include "BenchSections.h"
#include "studies/Seed000Tables.h"

#include <QCoreApplication>
#include <QThread>
#include <algorithm>
#include <cstdio>

using namespace variplan;
using namespace variplan::bench;

int main(int argc, char** argv)
{
    QCoreApplication app(argc, argv);
    const int cores = std::max(1, QThread::idealThreadCount());
    std::printf("variplan-bench on %d cores\n\n", cores);
    // variplan-bench [ik|planning|arm|path|hexapod|five-bar-pick|study|ensemble|all] [--large] [--sizes N,N,...]
    const QStringList args = app.arguments();
    const bool large = args.contains("--large");
    const bool hexapodOnly = args.contains("hexapod");
    if (args.contains("arm")) {
        armPlanning({10, 30, 100});
        return 0;
    }
    if (args.contains("study")) {
        studyWarmStart();
        return 0;
    }
    if (args.contains("path")) {
        pathTiming();
        return 0;
    }
    if (args.contains("five-bar-pick")) {
        fiveBarPlanning({10, 30, 100});
        return 0;
    }
    if (args.contains("kernels")) {
        kernels();
        return 0;
    }
    if (args.contains("ensemble")) {  // ~8 min on 2 cores
        // --solvers ipm,al-ddp,... and --cases pkm-passage,arm-circle,...: a part of the table
        auto listAfter = [&](const char* flag) {
            std::vector<std::string> names;
            const qsizetype at = args.indexOf(flag);
            if (at >= 0 && at + 1 < args.size())
                for (const QString& v : args[at + 1].split(',', Qt::SkipEmptyParts)) names.push_back(v.toStdString());
            return names;
        };
        ensembles(6, listAfter("--solvers"), listAfter("--cases"));
        return 0;
    }
    const bool ik = !args.contains("planning") && !hexapodOnly, plan = !args.contains("ik");
    if (ik) {
        const std::vector<ArmScenario> scenarios = seed000Scenarios();
        solverCostPerPoint(scenarios);
        parallelEfficiency(scenarios[2], 2 * cores);
        scaling(scenarios[2]);
    }
    if (plan) {
        std::vector<int> sizes = large ? std::vector<int>{10, 30, 100, 300, 1000} : std::vector<int>{10, 30, 100};
        // --sizes 300,1000: only these N (the large sizes take many minutes)
        const qsizetype at = args.indexOf("--sizes");
        if (at >= 0 && at + 1 < args.size()) {
            sizes.clear();
            for (const QString& v : args[at + 1].split(',')) {
                bool ok = false;
                const int n = v.toInt(&ok);
                if (!ok || n < 2) {
                    std::fprintf(stderr, "--sizes: expected a comma-separated list of N >= 2, got '%s'\n", qPrintable(v));
                    return 2;
                }
                sizes.push_back(n);
            }
        }
        if (hexapodOnly) {
            // variplan-bench hexapod [--sizes ...]: N = 10, 30 by default; --sizes 100 adds the row the
            // issue asks for, but the AL spent its budget there (docs/benchmarks.md, "Planning the Gough-Stewart platform").
            hexapodPlanning(at < 0 ? std::vector<int>{10, 30} : sizes);
            return 0;
        }
        planning(sizes, large);
        if (at < 0) {
            armPlanning({10, 30, 100});
            hexapodPlanning({10, 30});
            fiveBarPlanning({10, 30, 100});
            studyWarmStart();
            pathTiming();
        }
    }
    return 0;
}
