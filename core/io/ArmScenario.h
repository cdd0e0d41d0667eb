#pragma once
// A scenario: robot + path + solver settings, stored as versioned JSON (SI units throughout).
// Every field is validated on load; errors name the field ("robot.links[1].length: ...").
// Schema (version 1):
// {
//   "format": "variplan-serial-arm" ("variplan-scenario" before 2026-12-23, still read), "version": 1, "name": "...", "description": "...",
//   "robot": { "type": "serial-arm", "links": [ {"length": m, "mass": kg, "com": m, "inertia": kg m^2,
//              "joint_min": rad, "joint_max": rad}, ... ], "initial_configuration": [rad, ...],
//              "payload_mass": kg, "gravity": m/s^2 },
//   "path": { "type": "square" | "lozenge" | "circle" | "line" | "polyline" | "csv", ... },
//   "solver": { "method": "adaptive-gain" | "newton" ("seed": the adaptive gain's former name, still read),
//               "adaptive_gain": { (or "seed", its former name) "initial_gain": SI, "decrement_factor", "max_error": m, "max_iterations",
//                           "gain_policy": "reset"|"carry", "overshoot": "keep"|"reject",
//                           "objective": "distance"|"squared-error",
//                           "criterion": as newton's (g inside the descent, eq. 3-4), "criterion_weight": lambda,
//                           "criterion_tolerance": rad },
//               "newton": { "tolerance": m, "max_iterations", "damping_bias": m^2,
//                           "criterion": "none"|"joint-centre"|"manipulability"|"potential-energy",
//                           "criterion_weight", "criterion_tolerance": rad } },
//   "trajectory": { "threads": 0, "scheme": "chunked"|"point-by-point" ("seed-dynamic", its former name),
//                   "warm_start": "auto"|"previous"|"initial", "chunk_size": 50, "anchor_stride": 10,
//                   "report_interval": 32, "iteration_budget_per_point": 50000 }
// }

#include "ik/IkSolver.h"
#include "ik/NewtonSolver.h"
#include "ik/AdaptiveGainDescent.h"
#include "io/PathCsv.h"
#include "parallel/PathIkSolver.h"
#include "path/Path.h"

#include <QJsonObject>
#include <memory>
#include <string>
#include <vector>

namespace variplan {

/// A path as the user described it (kept so a saved scenario round-trips), plus its points.
struct PathSpec {
    std::string type = "circle";
    Point2 centre{0.3, 0.5};      ///< square, lozenge, circle
    double size = 0.2;            ///< side (square, lozenge) or radius (circle), m
    double startAngle = 0.0;      ///< circle, rad
    Point2 from{0, 0}, to{0, 0};  ///< line
    std::vector<Point2> vertices; ///< polyline
    bool closed = false;          ///< polyline, csv
    std::string file;             ///< csv, relative to the scenario file's folder
    std::size_t count = 1000;     ///< points after resampling; 0 = keep polyline/csv points as given
};

enum class IkMethod { AdaptiveGain, Newton };
std::string toString(IkMethod m);
IkMethod ikMethodFromString(const std::string& name);  ///< throws on unknown

struct ArmScenario {
    static constexpr int kVersion = 1;
    std::string name = "untitled";
    std::string description;
    SerialArm arm = SerialArm::seed000();
    PathSpec pathSpec;
    IkMethod method = IkMethod::AdaptiveGain;
    AdaptiveGainOptions adaptiveGain;
    NewtonSolverOptions newton;
    PathIkOptions trajectory;
    /// "auto" resolves per method: the seed solver starts every point from the initial
    /// configuration (this reproduces Tables I-II best), Newton warm-starts from the previous point.
    bool warmStartAuto = true;
    std::string baseDirectory;  ///< folder of the file it came from (for relative csv paths)

    /// Builds the path's points (reads the CSV for csv paths). Throws FileFormatError/ScenarioError.
    Path buildPath() const;
    std::unique_ptr<IkSolver> makeSolver() const;
    /// Trajectory options with the warm start resolved for the chosen method.
    PathIkOptions resolvedTrajectory() const;
};

class ScenarioError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// validateValues = false leaves the range checks to the caller (a project lists them all at once
/// with validateProject); syntax and type errors still throw.
ArmScenario armScenarioFromJson(const QJsonObject& json, bool validateValues = true);
QJsonObject armScenarioToJson(const ArmScenario& scenario);
/// Loads a file; messages start with the file name. Throws ScenarioError.
ArmScenario loadArmScenarioFile(const std::string& fileName);
/// Atomic save (QSaveFile). Throws ScenarioError.
void saveArmScenarioFile(const ArmScenario& scenario, const std::string& fileName);

/// Names of the scenarios shipped in resources/scenarios (compiled in).
std::vector<std::string> armScenarioNames();
/// The built-in scenarios, in armScenarioNames()' order, read once (the window renames a dragged path
/// on every move and reads a chosen shape's built-in on every choice).
const std::vector<ArmScenario>& builtInArmScenarios();
/// The names the parallel variational-IK paper's paths had before the built-ins were named for what they are (alias, name):
/// "seed000-circle" loads "arm-circle".
const std::vector<std::pair<std::string, std::string>>& armScenarioAliases();
/// True for a built-in arm scenario or a file whose "format" is "variplan-serial-arm" (an arm
/// scenario); false otherwise, unreadable files included (their loader reports why).
bool isArmScenario(const std::string& nameOrFile);
/// A built-in name or a file name. Throws ScenarioError.
ArmScenario loadArmScenario(const std::string& nameOrFile);

}  // namespace variplan
