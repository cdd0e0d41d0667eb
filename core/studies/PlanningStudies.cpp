#include "studies/PlanningStudies.h"

#include "io/CsvNumber.h"
#include "parallel/JobRunner.h"

#include <QLocale>
#include <QStringList>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace variplan {

StudyParameter studyParameterFromString(const std::string& name)
{
    for (auto p : {StudyParameter::Iota, StudyParameter::EndEffectorMass, StudyParameter::LegMass, StudyParameter::SliderMass,
                   StudyParameter::TorqueLimit})
        if (toString(p) == name) return p;
    throw std::invalid_argument("unknown study parameter '" + name + "' (iota, ee-mass, leg-mass, slider-mass, torque-limit)");
}

std::string toString(StudyParameter p)
{
    switch (p) {
    case StudyParameter::Iota: return "iota";
    case StudyParameter::EndEffectorMass: return "ee-mass";
    case StudyParameter::LegMass: return "leg-mass";
    case StudyParameter::SliderMass: return "slider-mass";
    case StudyParameter::TorqueLimit: return "torque-limit";
    }
    return "iota";
}

std::vector<double> parseStudyValues(const std::string& text)
{
    std::vector<double> values;
    for (const QString& entry : QString::fromStdString(text).split(',')) {
        const QString v = entry.trimmed();
        bool ok = false;
        const double x = v.toDouble(&ok);
        if (!ok || !std::isfinite(x)) throw std::invalid_argument("'" + v.toStdString() + "' is not a number");
        values.push_back(x);
    }
    if (values.size() > kMaxStudyValues)
        throw std::invalid_argument("at most " + std::to_string(kMaxStudyValues) + " values (each is a whole plan), got " +
                                    std::to_string(values.size()));
    return values;
}

std::string formatStudyValues(const std::vector<double>& values)
{
    QStringList out;
    for (const double v : values) out << QString::number(v, 'g', QLocale::FloatingPointShortest);
    return out.join(", ").toStdString();
}

namespace {
void applyParameter(Project& p, StudyParameter parameter, double v) { p.active().setStudyParameter(toString(parameter), v); }
}  // namespace

std::string studyValueIssue(const Project& base, const StudySettings& settings, const std::string& shownName)
{
    if (settings.values.empty() || settings.values.size() > kMaxStudyValues)
        return "a study takes 1 .. " + std::to_string(kMaxStudyValues) + " values, got " + std::to_string(settings.values.size());
    for (const double v : settings.values) {
        Project p = base;
        try {
            p.active().setStudyParameter(settings.parameter, v);
        } catch (const std::invalid_argument& e) {
            return e.what();
        }
        if (const ValidationReport r = validateProject(p); !r.ok())
            return "value " + QString::number(v, 'g', QLocale::FloatingPointShortest).toStdString() + " of " + (shownName.empty() ? settings.parameter : shownName) + ": " +
                   r.issues().front().message;
    }
    return {};
}

std::vector<StudyPoint> runProjectStudy(const Project& base, StudyParameter parameter, const std::vector<double>& values,
                                        const StudyOptions& options, const IkRun* ik)
{
    // Validate every variant up front, so a bad value fails before any work starts.
    if (values.empty() || values.size() > kMaxStudyValues)
        throw std::invalid_argument("a study takes 1 .. " + std::to_string(kMaxStudyValues) + " values, got " + std::to_string(values.size()));
    StudySettings asked;
    asked.parameter = toString(parameter);
    asked.values = values;
    if (const std::string issue = studyValueIssue(base, asked); !issue.empty()) throw std::invalid_argument(issue);
    std::vector<Project> variants;
    for (double v : values) {
        Project p = base;
        applyParameter(p, parameter, v);
        variants.push_back(std::move(p));
    }
    IkRun own;
    if (hasIkPath(base) && !ik && !variants.empty()) {
        own = runIk(base, {}, options.cancel);  // the parameters studied leave the IK path as it is
        ik = &own;
    }
    auto solve = [&](int i, const Eigen::VectorXd* warm) {
        const PlanRun run = runPlan(variants[static_cast<std::size_t>(i)], options.solver, ik, {}, options.cancel, warm);
        StudyPoint pt;
        pt.parameter = values[static_cast<std::size_t>(i)];
        pt.status = run.result.status;
        pt.message = run.result.message;
        pt.travelTime = run.travelTime;
        pt.cost = run.cost;
        pt.work = run.work;
        pt.objective = run.result.objective;
        pt.maxViolation = std::max(run.result.equalityViolation, run.result.inequalityViolation);
        pt.maxForce = run.peakForce;
        pt.iterations = run.result.iterations;
        pt.innerIterations = run.result.innerIterations;
        pt.alongPath = run.alongPath();
        pt.warmStarted = run.warmStarted;  // runPlan's word: along the arm's path there is no warm start
        pt.history = run.result.history;
        return std::make_pair(pt, run.succeeded() ? run.result.z : Eigen::VectorXd());
    };
    const int count = static_cast<int>(variants.size());
    JobRunner runner;
    if (!options.warmStart || options.solver != PlannerKind::AugmentedLagrangian) {
        return runner.run<StudyPoint>(count, [&](int i) { return solve(i, nullptr).first; }, options.threads, options.cancel,
                                      [&](int i, int, const StudyPoint& pt) {
                                          if (options.done) options.done(i, pt);
                                      });
    }
    // Warm-started: chains of kWarmStartChain consecutive values, each value from its predecessor's
    // plan (measured on seed001-line N = 30, iota 1 ... 1.61 in steps of 10 %: cold solves of three
    // of the six values spent the whole inner budget, 10000 iterations, at a worse objective; started
    // from the neighbour's plan every value took 8-600).
    const int chains = (count + kWarmStartChain - 1) / kWarmStartChain;
    const std::vector<std::vector<StudyPoint>> parts = runner.run<std::vector<StudyPoint>>(chains, [&](int c) {
        std::vector<StudyPoint> points;
        Eigen::VectorXd previous;
        for (int i = c * kWarmStartChain; i < std::min(count, (c + 1) * kWarmStartChain); ++i) {
            if (options.cancel && options.cancel->isCancelled()) break;
            auto [pt, z] = solve(i, previous.size() > 0 ? &previous : nullptr);
            points.push_back(pt);
            previous = z;
        }
        return points;
    }, options.threads, options.cancel, [&](int c, int, const std::vector<StudyPoint>& points) {
        if (options.done)
            for (std::size_t j = 0; j < points.size(); ++j) options.done(c * kWarmStartChain + static_cast<int>(j), points[j]);
    });
    std::vector<StudyPoint> out(static_cast<std::size_t>(count));
    for (int c = 0; c < chains; ++c)
        for (std::size_t j = 0; j < parts[static_cast<std::size_t>(c)].size(); ++j)
            out[static_cast<std::size_t>(c * kWarmStartChain) + j] = parts[static_cast<std::size_t>(c)][j];
    return out;
}

std::string studyCsvText(const std::string& parameter, const std::vector<StudyPoint>& points)
{
    std::string csv = parameter + ",status,travel_time,cost,work,objective,max_force,violation,iterations,inner_iterations\n";
    for (const StudyPoint& pt : points)
        csv += formatDouble(pt.parameter) + "," + toString(pt.status) + "," + formatDouble(pt.travelTime) + "," + formatDouble(pt.cost) + "," +
               formatDouble(pt.work) + "," + formatDouble(pt.objective) + "," + formatDouble(pt.maxForce) + "," + formatDouble(pt.maxViolation) +
               "," + std::to_string(pt.iterations) + "," + std::to_string(pt.innerIterations) + "\n";
    return csv;
}

}  // namespace variplan
