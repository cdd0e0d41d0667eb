#include "cli/KinematicsCommand.h"

#include "cli/CliError.h"
#include "cli/ExitStatus.h"
#include "cli/OptionValues.h"
#include "io/GoughStewartScenario.h"
#include "io/TextFormat.h"

#include <QCommandLineParser>
#include <cmath>
#include <iostream>
#include <numbers>

namespace variplan::cli {

namespace {

/// "a,b,c,..." with exactly n finite numbers, naming the flag otherwise.
Eigen::VectorXd listOption(const QCommandLineParser& p, const char* name, int n)
{
    const QStringList parts = p.value(name).split(',');
    if (parts.size() != n)
        throw CliError(std::string("--") + name + ": expected " + std::to_string(n) + " comma-separated numbers, got '" +
                       p.value(name).toStdString() + "'");
    Eigen::VectorXd v(n);
    for (int i = 0; i < n; ++i) {
        bool ok = false;
        v[i] = parts[i].trimmed().toDouble(&ok);
        if (!ok || !std::isfinite(v[i]))
            throw CliError(std::string("--") + name + ": '" + parts[i].toStdString() + "' is not a finite number");
    }
    return v;
}

std::string angles(const Eigen::Vector3d& a)
{
    // Degrees to four places; one that rounds to zero is 0.0000, not -0.0000 (a -1e-12 rad yaw).
    const auto degrees = [](double rad) {
        const double d = rad * 180.0 / std::numbers::pi;
        return std::abs(d) < 5e-5 ? 0.0 : d;
    };
    return format("%.9g, %.9g, %.9g rad (%.4f, %.4f, %.4f deg)", a[0], a[1], a[2], degrees(a[0]), degrees(a[1]), degrees(a[2]));
}

void printPose(const GoughStewart& h, const Vector6d& pose)
{
    bool zyzSingular = false;
    const Eigen::Vector3d zyz = zyzFromRotation(rotationFromRollPitchYaw(pose.tail<3>()), &zyzSingular);
    std::cout << format("position      %.9g, %.9g, %.9g m\n", pose[0], pose[1], pose[2]);
    std::cout << "roll-pitch-yaw " << angles(pose.tail<3>()) << "\n";
    std::cout << "ZYZ (eq. 1)   " << angles(zyz)
              << (zyzSingular ? "  (theta = 0: the paper's angles are singular here, only phi + psi is defined)" : "") << "\n";
    const Vector6d l = legLengths(h, pose);
    std::cout << "leg lengths   ";
    for (int i = 0; i < 6; ++i) std::cout << format("%s%.9g", i ? ", " : "", l[i]);
    std::cout << format(" m (stroke %.4g .. %.4g m)\n", h.legMin, h.legMax);
    const HexapodSingularity s = singularityMeasures(h, pose);
    std::cout << format("singularity   det J^-1 / det J^-1(home) = %.6g, condition number of J^-1 = %.6g\n", s.relativeDeterminant,
                        s.conditionNumber);
    std::string why;
    for (const std::string& w : workspaceViolations(h, pose)) why += (why.empty() ? "" : "; ") + w;
    std::cout << "workspace     " << (why.empty() ? std::string("inside (pose box, strokes, no singularity crossed)") : "outside: " + why) << "\n";
}

}  // namespace

std::optional<KinematicsRequest> parseKinematicsRequest(const QStringList& arguments)
{
    QCommandLineParser p;
    p.setApplicationDescription(QString::fromStdString(std::string(
        "The Gough-Stewart platform's kinematics (seed 001 eq. 1-13):\n"
        "  kinematics ik --pose X,Y,Z,ROLL,PITCH,YAW     leg lengths of a pose (m, rad; R = Rz(yaw) Ry(pitch) Rx(roll))\n"
        "  kinematics ik --position X,Y,Z --zyz PHI,THETA,PSI   the same with the paper's ZYZ Euler angles\n"
        "  kinematics fk --legs L1,...,L6 [--guess POSE]  the pose of six leg lengths, by Newton from the home pose\n"
        "The geometry is seed001-hexapod's unless --scenario names a hexapod scenario file.\n") + kExitStatusHelp));
    p.addHelpOption();
    p.addPositionalArgument("kinematics", "The command.");
    p.addPositionalArgument("ik|fk", "Inverse (pose -> legs) or forward (legs -> pose) kinematics.");
    p.addOptions({
        {"pose", "Pose x,y,z (m), roll,pitch,yaw (rad).", "POSE"},
        {"position", "Position x,y,z (m), with --zyz.", "XYZ"},
        {"zyz", "Orientation as the paper's ZYZ angles phi,theta,psi (rad), with --position.", "ANGLES"},
        {"legs", "Six leg lengths (m), for fk.", "LENGTHS"},
        {"guess", "fk: Newton's starting pose (default the home pose).", "POSE"},
        {"scenario", "seed001-hexapod (default) or a hexapod scenario file.", "NAME|FILE"},
    });
    if (parseOrShowHelp(p, arguments)) return std::nullopt;
    const QStringList pos = p.positionalArguments();
    if (pos.size() != 2 || (pos[1] != "ik" && pos[1] != "fk"))
        throw CliError("kinematics: expected ik or fk (variplan-cli kinematics --help)");
    KinematicsRequest request;
    request.hexapod = loadGoughStewartCase(p.isSet("scenario") ? p.value("scenario").toStdString() : "hexapod-lift-and-turn").hexapod;
    request.inverse = pos[1] == "ik";
    if (request.inverse) {
        Vector6d& pose = request.pose;
        if (p.isSet("pose")) {
            if (p.isSet("zyz") || p.isSet("position")) throw CliError("kinematics ik: give --pose or --position with --zyz, not both");
            pose = listOption(p, "pose", 6);
        } else if (p.isSet("position") && p.isSet("zyz")) {
            pose << listOption(p, "position", 3), rollPitchYawFromRotation(rotationFromZyz(listOption(p, "zyz", 3)));
        } else {
            throw CliError("kinematics ik: --pose X,Y,Z,ROLL,PITCH,YAW (or --position X,Y,Z with --zyz PHI,THETA,PSI) is required");
        }
        if (std::abs(pose[4]) >= std::numbers::pi / 2)
            throw CliError("--pose: pitch must lie strictly within ±90 deg (roll-pitch-yaw is singular there)");
        return request;
    }
    if (!p.isSet("legs")) throw CliError("kinematics fk: --legs L1,...,L6 is required");
    request.legs = listOption(p, "legs", 6);
    if (p.isSet("guess")) request.guess = Vector6d(listOption(p, "guess", 6));
    return request;
}

int executeKinematics(const KinematicsRequest& request)
{
    const GoughStewart& h = request.hexapod;
    if (request.inverse) {
        printPose(h, request.pose);
        return kSuccess;
    }
    const ForwardKinematicsResult r = forwardKinematics(h, request.legs, request.guess);
    if (!r.converged) {
        std::cerr << "variplan-cli: kinematics fk: " << r.message << "\n";
        return kSolveFailed;
    }
    std::cout << format("newton        converged in %d iterations, residual %.2e m\n", r.iterations, r.residual);
    printPose(h, r.pose);
    return kSuccess;
}

int runKinematics(const QStringList& arguments)
{
    const std::optional<KinematicsRequest> request = parseKinematicsRequest(arguments);
    return request ? executeKinematics(*request) : kSuccess;
}

}  // namespace variplan::cli
