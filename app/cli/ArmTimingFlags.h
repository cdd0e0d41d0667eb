#pragma once
// The arm's timing flags, shared by `plan` and `study` (one declaration, one parser): --timing,
// --path-objective, --reachability-only, --max-joint-speed, --max-joint-acceleration.

#include "planning/ArmPlanningCase.h"

#include <QCommandLineOption>
#include <QCommandLineParser>
#include <QList>
#include <initializer_list>

namespace variplan::cli {

QList<QCommandLineOption> armTimingOptions();
/// True when any of them is set (they apply to serial-arm scenarios only).
bool anyArmTimingFlag(const QCommandLineParser& parser);
/// Applies the set ones; throws CliError naming the flag. Along the path, a flag of the joint-space
/// plan among `jointSpaceOnly` ("intervals", "passages", ...) is refused: it would do nothing.
void applyArmTimingFlags(const QCommandLineParser& parser, ArmPlanningOptions& options,
                         std::initializer_list<const char*> jointSpaceOnly = {});

}  // namespace variplan::cli
