// variplan.Plan: a minimum time-energy plan of the project's robot with any of the three solvers:
// its CSV's columns as NumPy arrays (the same doubles as variplan-cli plan's file), its summary and
// its convergence history as plain Python objects.

#include "Bindings.h"
#include "BlockingCall.h"
#include "PythonValues.h"

#include "run/ProjectRuns.h"

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

namespace py = pybind11;

namespace variplan::python {

namespace {

struct PlanHandle {
    Project project;  ///< as planned: the CSV's and the summary's robot
    bool initial = false;  ///< the kinematic initial solution, not a solver's plan
    PlanRun run;
    std::shared_ptr<IkHandle> ik;  ///< the path it was planned along (the arm), or null
    /// One entry per solver iteration (AL: per outer iteration), as the solver reported it.
    std::vector<PlanProgress> convergence;
};

std::string kindName(PlanProgress::Kind k)
{
    switch (k) {
    case PlanProgress::Kind::Inner: return "inner";
    case PlanProgress::Kind::Outer: return "outer";
    case PlanProgress::Kind::Ipopt: return "ipopt";
    case PlanProgress::Kind::InteriorPoint: return "interior-point";
    }
    return "?";
}

py::dict progressDict(const PlanProgress& p)
{
    py::dict d;
    d["kind"] = kindName(p.kind);
    d["outer"] = p.outer;
    d["iteration"] = p.inner;
    d["merit"] = p.merit;
    d["objective"] = p.objective;
    if (p.solver == PlanProgress::Solver::AugmentedLagrangian) {  // the others do not report them per iteration
        d["travel_time"] = p.travelTime;
        d["cost"] = p.cost;
    }
    d["equality_violation"] = p.equalityViolation;
    d["inequality_violation"] = p.inequalityViolation;
    d["penalty"] = p.penalty;
    d["seconds"] = p.seconds;
    d["coarse_intervals"] = p.coarseIntervals;
    return d;
}

py::dict outerDict(const OuterIterationRecord& r)
{
    py::dict d;
    d["outer"] = r.outer;
    d["inner"] = r.inner;
    d["evaluations"] = r.evaluations;
    d["objective"] = r.objective;
    d["travel_time"] = r.travelTime;
    d["cost"] = r.cost;
    d["work"] = r.work;
    d["equality_violation"] = r.equalityViolation;
    d["inequality_violation"] = r.inequalityViolation;
    d["penalty"] = r.penalty;
    d["cpu_seconds"] = r.cpuSeconds;
    return d;
}

py::dict planSummary(const PlanHandle& h)
{
    const PlanRun& run = h.run;
    py::dict d;
    d["robot"] = run.robot;
    d["solver"] = h.initial ? std::string("initial") : solverLabel(run);
    d["method"] = run.result.method;
    d["status"] = h.initial ? std::string("not-optimised") : toString(run.result.status);
    d["message"] = run.result.message;
    d["travel_time"] = run.travelTime;
    d["cost"] = run.cost;
    d["work"] = run.work;
    d["peak_force"] = run.peakForce;
    d["force_unit"] = h.project.active().forceUnit();
    d["objective"] = run.result.objective;
    d["equality_violation"] = run.result.equalityViolation;
    d["inequality_violation"] = run.result.inequalityViolation;
    d["iterations"] = run.result.iterations;
    d["inner_iterations"] = run.result.innerIterations;
    d["seconds"] = run.result.seconds;
    d["intervals"] = h.project.active().intervals();
    d["along_path"] = run.alongPath();
    d["warm_started"] = run.warmStarted;
    if (h.ik) d["path_offset"] = run.pathOffset;
    return d;
}

/// Plans (or, `initial`, gives the kinematic initial solution of) the project's robot.
PlanHandle makePlan(const ProjectHandle& project, const py::object& solverName, std::shared_ptr<IkHandle> ik,
                    const py::object& progress, const CancelToken* cancel, const py::object& warmStart, bool initial)
{
    const Project& p = project.project;
    if (const ValidationReport r = validateProject(p); !r.ok()) raiseError(r.text());
    if (!solverName.is_none() && !py::isinstance<py::str>(solverName))
        raiseError("solver: expected 'interior-point', 'al' or 'ipopt' (or None: the project's planner)");
    const PlannerKind solver = solverName.is_none() ? p.planner.solver : plannerKindFromString(solverName.cast<std::string>());
    std::optional<Eigen::VectorXd> start;
    if (!warmStart.is_none()) {
        if (solver == PlannerKind::Ipopt) raiseError("warm_start: Ipopt starts cold (the AL and the interior point take one)");
        try {
            start = warmStart.cast<Eigen::VectorXd>();
        } catch (const py::cast_error&) {
            raiseError("warm_start: expected a vector of numbers (a plan's z)");
        }
    }
    if (ik && !hasIkPath(p)) raiseError("ik: " + p.active().title() + " is not planned along an IK path");
    std::string why;
    if (ik && !ikMatchesProject(ik->run, p, &why)) raiseError("ik: this IK does not solve the project's path (" + why + ")");

    BlockingCall call(progress, cancel);
    const CancelToken& token = call.token();
    return call.run<PlanHandle>([&] {
        PlanHandle h{p, initial, {}, ik, {}};
        if (hasIkPath(p) && !h.ik) {
            h.ik = std::make_shared<IkHandle>();
            runIkInto(p, h.ik->run, ikProgress(call), &token);
            if (h.ik->run.result.cancelled)
                throw std::runtime_error("cancelled while solving the IK path (" + std::to_string(h.ik->run.result.solvedCount()) +
                                         " of " + std::to_string(h.ik->run.result.size()) + " points): no plan");
        }
        const IkRun* path = h.ik ? &h.ik->run : nullptr;
        if (initial) {
            h.run = initialSolutionRun(p, path);
            return h;
        }
        const PlanProgressCallback onIteration = [&](const PlanProgress& e) {
            if (e.kind != PlanProgress::Kind::Inner && e.coarseIntervals == 0) {
                h.convergence.push_back(e);
                h.convergence.back().iterate = nullptr;  // valid during the call only
            }
            if (call.reportsProgress()) {
                PlanProgress copy = e;
                copy.iterate = nullptr;
                call.post([copy] { return py::object(progressDict(copy)); });
            }
        };
        h.run = runPlan(p, solver, path, onIteration, &token, start ? &*start : nullptr);
        return h;
    });
}

}  // namespace

void bindPlan(py::module_& m)
{
    py::class_<PlanHandle, std::shared_ptr<PlanHandle>>(m, "Plan",
                                                       "A minimum time-energy plan: columns of its CSV as arrays (SI units), "
                                                       "its summary and convergence history.")
        .def_property_readonly("robot", [](const PlanHandle& h) { return h.run.robot; })
        .def_property_readonly("solver", [](const PlanHandle& h) { return h.initial ? std::string("initial") : solverLabel(h.run); },
                               "al, interior-point or ipopt; along the arm's path barrier, ipopt or topp-ra; 'initial' for "
                               "the kinematic initial solution.")
        .def_property_readonly("status",
                               [](const PlanHandle& h) { return h.initial ? std::string("not-optimised") : toString(h.run.result.status); })
        .def_property_readonly("succeeded", [](const PlanHandle& h) { return h.run.succeeded(); })
        .def_property_readonly("message", [](const PlanHandle& h) { return h.run.result.message; })
        .def_property_readonly("travel_time", [](const PlanHandle& h) { return h.run.travelTime; }, "s")
        .def_property_readonly("cost", [](const PlanHandle& h) { return h.run.cost; }, "the weighted time-energy cost (not joules)")
        .def_property_readonly("work", [](const PlanHandle& h) { return h.run.work; }, "J, actuator work")
        .def_property_readonly("peak_force", [](const PlanHandle& h) { return h.run.peakForce; }, "N or N m (force_unit)")
        .def_property_readonly("objective", [](const PlanHandle& h) { return h.run.result.objective; })
        .def_property_readonly("iterations", [](const PlanHandle& h) { return h.run.result.iterations; })
        .def_property_readonly("seconds", [](const PlanHandle& h) { return h.run.result.seconds; })
        .def_property_readonly("z", [](const PlanHandle& h) { return toArray(h.run.result.z); },
                               "The solution vector (a warm start for a neighbouring plan: Project.plan(warm_start=...)).")
        .def_property_readonly("columns", [](const PlanHandle& h) { return csvColumns(planCsvText(h.project, h.run)); },
                               "The plan CSV's columns by header name (k, t, h, coordinates, velocities, forces, cost, "
                               "power, work, ...), one entry per sample.")
        .def("csv", [](const PlanHandle& h) { return planCsvText(h.project, h.run); }, "The plan CSV, byte-identical to variplan-cli plan's.")
        .def_property_readonly("summary", &planSummary)
        .def_property_readonly("summary_text",
                               [](const PlanHandle& h) { return planSummaryText(h.project, h.run, h.ik ? &h.ik->run : nullptr); },
                               "The summary variplan-cli plan prints.")
        .def_property_readonly("history",
                               [](const PlanHandle& h) {
                                   py::list rows;
                                   for (const OuterIterationRecord& r : h.run.result.history) rows.append(outerDict(r));
                                   return rows;
                               },
                               "AL: one row per outer iteration (seed 001's Table 2 columns); empty for the other solvers.")
        .def_property_readonly("convergence",
                               [](const PlanHandle& h) {
                                   py::list rows;
                                   for (const PlanProgress& p : h.convergence) rows.append(progressDict(p));
                                   return rows;
                               },
                               "One dict per iteration as the solver reported it (AL: per outer iteration): objective, "
                               "violations, penalty or barrier parameter, seconds.")
        .def_property_readonly("ik", [](const PlanHandle& h) { return h.ik; }, "The IK path it was planned along (the arm), or None.")
        .def("__repr__", [](const PlanHandle& h) { return "<variplan.Plan: " + planStatusLine(h.run) + ">"; });

    auto project = py::reinterpret_borrow<py::class_<ProjectHandle>>(m.attr("Project"));
    project.def(
        "plan",
        [](const ProjectHandle& h, const py::object& solver, std::shared_ptr<IkHandle> ik, const py::object& progress,
           const CancelToken* cancel, const py::object& warmStart) {
            auto plan = std::make_shared<PlanHandle>(makePlan(h, solver, std::move(ik), progress, cancel, warmStart, false));
            // A start of another size (N changed) is not used: the plan starts cold, and says so.
            if (!warmStart.is_none() && !plan->run.warmStarted &&
                PyErr_WarnEx(PyExc_RuntimeWarning, "warm_start not used: its size is not this problem's (another N?); planned from the kinematic start", 1) < 0)
                throw py::error_already_set();
            return plan;
        },
        py::arg("solver") = py::none(), py::arg("ik") = nullptr, py::arg("progress") = py::none(), py::arg("cancel") = nullptr,
        py::arg("warm_start") = py::none(),
        "Plans the active robot: solver 'interior-point', 'al' or 'ipopt' (None: the project's planner). ik: the "
        "IkResult to plan the arm along (None: solved first). progress(event) gets one dict per iteration; Ctrl+C "
        "or cancel stop the solver (Plan.status 'cancelled', its last iterate). warm_start (AL): a neighbouring "
        "plan's z.");
    project.def(
        "initial_solution",
        [](const ProjectHandle& h, std::shared_ptr<IkHandle> ik) {
            return std::make_shared<PlanHandle>(makePlan(h, py::none(), std::move(ik), py::none(), nullptr, py::none(), true));
        },
        py::arg("ik") = nullptr, "The planner's start: the kinematic (trapezoidal) initial solution, as a Plan.");
}

}  // namespace variplan::python
