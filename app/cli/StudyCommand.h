#pragma once
// variplan-cli study iota|ee-mass|leg-mass|slider-mass SCENARIO --values a,b,c ...: parameter studies.
// Parsing is apart from the run, so the command line can be checked -- and fuzzed -- without solving.

#include "studies/PlanningStudies.h"

#include <QStringList>
#include <optional>
#include <string>
#include <vector>

namespace variplan::cli {

/// What a study command line asks for, checked.
struct StudyRequest {
    StudyParameter parameter = StudyParameter::Iota;
    Project base;                 ///< the scenario or project with --intervals and the arm's timing flags applied
    std::vector<double> values;   ///< finite numbers (the study checks their count and range)
    PlannerKind solver = PlannerKind::Ipopt;  ///< --solver ipopt (default), interior-point or al
    int threads = 0;
    bool warmStart = true;        ///< AL: from the previous value's plan (--cold-start: off)
    std::string out;              ///< --out CSV, empty when not asked
};

/// Throws CliError naming the flag; nullopt when --help was printed.
std::optional<StudyRequest> parseStudyRequest(const QStringList& arguments);
int executeStudy(const StudyRequest& request);
int runStudy(const QStringList& arguments);

}  // namespace variplan::cli
