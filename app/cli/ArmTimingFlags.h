#pragma once
// The arm's timing flags, shared by `plan` and `study` (one declaration, one parser): --timing,
// --path-objective, --reachability-only, --max-joint-speed, --max-joint-acceleration.

#include "planning/ArmPlanningCase.h"

#include <QCommandLineOption>
#include <QCommandLineParser>
#include <QList>

namespace variplan::cli {

QList<QCommandLineOption> armTimingOptions();
/// True when any of them is set (they apply to serial-arm scenarios only).
bool anyArmTimingFlag(const QCommandLineParser& parser);
/// Applies the set ones; throws CliError naming the flag.
void applyArmTimingFlags(const QCommandLineParser& parser, ArmPlanningOptions& options);

}  // namespace variplan::cli
