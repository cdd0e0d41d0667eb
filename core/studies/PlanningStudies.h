#pragma once
// Khoukhi et al.'s (2005) parameter studies as parallel jobs: a sweep of the time weight iota (the time-energy
// Pareto front) and a sensitivity to one model parameter (EE mass by default; the payload for the
// serial arm). Each job is one independent planning solve of a project; results are identical for
// any thread count, each is handed to a callback as it finishes, and a CancelToken stops them
// (inside a running solve too).

#include "project/Project.h"
#include "common/CancelToken.h"
#include "planning/PlanResult.h"
#include "run/ProjectRuns.h"

#include <functional>

#include <string>
#include <vector>

namespace variplan {

struct StudyPoint {
    double parameter = 0.0;
    PlanStatus status = PlanStatus::Failed;
    /// The plan's message: why it failed ("nothing bounds the path speed at path point 1: set a
    /// joint speed limit"), what it met when it did not.
    std::string message;
    double travelTime = 0.0;  ///< s
    double cost = 0.0;        ///< weighted time-energy cost (not joules)
    double work = 0.0;        ///< J, actuator work
    double objective = 0.0;
    double maxViolation = 0.0;
    double maxForce = 0.0;  ///< N (PKM) or N m (arm) over all samples
    int iterations = 0;
    int innerIterations = 0;  ///< AL: inner (DDP or L-BFGS) iterations
    bool warmStarted = false;  ///< started from the previous value's plan (StudyOptions::warmStart)
    bool alongPath = false;    ///< the arm timed along its path (PlanRun::alongPath)
    std::vector<OuterIterationRecord> history;  ///< AL: T, cost and work per outer iteration (empty for Ipopt)
};

enum class StudyParameter { Iota, EndEffectorMass, LegMass, SliderMass, TorqueLimit };
StudyParameter studyParameterFromString(const std::string& name);  ///< "iota", "ee-mass", ... ; throws
std::string toString(StudyParameter p);

struct StudyOptions {
    PlannerKind solver = PlannerKind::Ipopt;
    int threads = 0;  ///< 0 = one per core (Ipopt solves still run one at a time: see IpoptSolver.h)
    const CancelToken* cancel = nullptr;
    /// Called after each point with its index and result, serialised, on the thread that solved it
    /// (with warm starts, a chain's points when its last one is done).
    std::function<void(int index, const StudyPoint& point)> done;
    /// AL: each value starts from the plan of the value before it (when that one succeeded), in
    /// chains of kWarmStartChain consecutive values; the chains run in parallel. The chains do not
    /// depend on the thread count, so neither do the results. Off: every value starts from the
    /// kinematic initial solution. Ipopt always starts cold.
    bool warmStart = true;
};

/// Consecutive values of a warm-started study solved one after the other (one job).
inline constexpr int kWarmStartChain = 4;

/// The most values one study takes: each is a whole plan (a --values list of 10^6 was 10^6 solves).
inline constexpr std::size_t kMaxStudyValues = 1000;

/// What the user asks of one study (the window's Study dialog; the CLI's study flags).
struct StudySettings {
    std::string parameter = "iota";  ///< a StudyParameterSpec::id of the robot ("iota", "ee-mass", ...)
    std::vector<double> values;
    PlannerKind solver = PlannerKind::Ipopt;
    bool warmStart = true;  ///< StudyOptions::warmStart (the AL only)
};

/// One study as it was run and what it gave: what the window shows and a project keeps
/// (studies/SavedStudies.h).
struct StudyRun {
    std::string robot;  ///< RobotCase::kind() of the robot studied
    StudySettings settings;
    std::string axis;  ///< the parameter with its unit ("payload mass [kg]"): the plot's axis
    /// The points that finished, in the order of settings.values (all of them unless cancelled).
    std::vector<StudyPoint> points;
    bool cancelled = false;
};

/// Why a study cannot run on `base` ("value -1 of leg-mass: planar-pkm.robot.leg_mass must be > 0",
/// the first value the robot refuses, or the parameter it does not have), "" when it can: what
/// runProjectStudy checks before any work, for the dialog and the CLI to say before running.
/// shownName: the parameter as the asker names it (the window's "platform mass [kg]"; empty: the
/// CLI's word, settings.parameter).
std::string studyValueIssue(const Project& base, const StudySettings& settings, const std::string& shownName = {});

/// The study CSV (`variplan-cli study --out` and the window's File > Export study CSV): a header
/// "PARAMETER,status,travel_time,cost,work,objective,max_force,violation,iterations,inner_iterations"
/// and a row per point, numbers round-tripping (SI: s, J, N or N m).
std::string studyCsvText(const std::string& parameter, const std::vector<StudyPoint>& points);

/// "0.1, 1,10" -> {0.1, 1, 10}. Throws std::invalid_argument naming the entry that is not a finite
/// number ("'1x' is not a number"), and for none or more than kMaxStudyValues.
std::vector<double> parseStudyValues(const std::string& text);
/// The values as parseStudyValues reads them back, shortest exact form ("0.05, 0.1, 2").
std::string formatStudyValues(const std::vector<double>& values);

/// Solves the project once per value of the parameter (the arm takes iota, ee-mass, which is
/// its payload, and torque-limit; leg-mass and slider-mass are the PKM's). The arm is planned along `ik` (null: its
/// IK is solved once here). Every variant is validated first: throws std::invalid_argument with
/// the fields named (and for no values or more than kMaxStudyValues). Points not reached after a cancel keep status Failed and parameter 0.
std::vector<StudyPoint> runProjectStudy(const Project& base, StudyParameter parameter, const std::vector<double>& values,
                                        const StudyOptions& options, const IkRun* ik = nullptr);

}  // namespace variplan
