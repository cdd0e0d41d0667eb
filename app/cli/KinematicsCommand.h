#pragma once
// variplan-cli kinematics ik|fk ...: the Gough-Stewart platform's inverse and forward kinematics
// from a shell (leg lengths of a pose, the pose of leg lengths by Newton), with the singularity
// measures and the workspace verdict, so the model can be checked by hand. Parsing is apart from
// the computation, so the command line can be checked -- and fuzzed -- on its own.

#include "model/GoughStewart.h"

#include <QStringList>
#include <optional>

namespace variplan::cli {

/// What a kinematics command line asks for, checked.
struct KinematicsRequest {
    GoughStewart hexapod;           ///< seed001-hexapod's geometry or --scenario's
    bool inverse = true;            ///< ik (pose -> legs) or fk (legs -> pose)
    Vector6d pose = Vector6d::Zero();  ///< ik: x, y, z, roll, pitch (|pitch| < 90 deg), yaw
    Vector6d legs = Vector6d::Zero();  ///< fk: six leg lengths
    std::optional<Vector6d> guess;  ///< fk: Newton's start
};

/// Throws CliError / ScenarioError naming the flag or field; nullopt when --help was printed.
std::optional<KinematicsRequest> parseKinematicsRequest(const QStringList& arguments);
int executeKinematics(const KinematicsRequest& request);
int runKinematics(const QStringList& arguments);

}  // namespace variplan::cli
