// variplan.Study: one plan per value of a parameter (the time weight iota, a mass, the arm's torque
// limit) as parallel jobs, the results identical for any thread count: variplan-cli study's table.

#include "Bindings.h"
#include "BlockingCall.h"
#include "PythonValues.h"

#include "studies/PlanningStudies.h"

#include <pybind11/stl.h>

namespace py = pybind11;

namespace variplan::python {

namespace {

struct StudyHandle {
    std::string parameter;
    std::vector<StudyPoint> points;
};

py::dict pointDict(const StudyPoint& p)
{
    py::dict d;
    d["parameter"] = p.parameter;
    d["status"] = toString(p.status);
    d["message"] = p.message;
    d["travel_time"] = p.travelTime;
    d["cost"] = p.cost;
    d["work"] = p.work;
    d["objective"] = p.objective;
    d["max_violation"] = p.maxViolation;
    d["max_force"] = p.maxForce;
    d["iterations"] = p.iterations;
    d["inner_iterations"] = p.innerIterations;
    d["warm_started"] = p.warmStarted;
    return d;
}

StudyHandle runStudy(const ProjectHandle& h, const std::string& parameterName, const py::object& valuesArg, const py::object& solverName,
                     int threads, bool warmStart, const py::object& progress, const CancelToken* cancel)
{
    const StudyParameter parameter = studyParameterFromString(parameterName);
    std::vector<double> values;
    if (valuesArg.is_none()) {
        // The robot's own default sweep (the window's), when it studies this parameter.
        for (const StudyParameterSpec& spec : h.project.active().studyParameters())
            if (spec.id == parameterName) values = spec.values;
        if (values.empty()) raiseError("values: give the values of " + parameterName + " to study");
    } else {
        values = valuesArg.cast<std::vector<double>>();
    }
    if (threads < 0) raiseError("threads: must be >= 0 (0 = one per core)");
    if (!py::isinstance<py::str>(solverName)) raiseError("solver: expected 'ipopt', 'interior-point' or 'al'");
    const std::string solver = solverName.cast<std::string>();
    BlockingCall call(progress, cancel);
    StudyOptions options;
    options.solver = plannerKindFromString(solver);
    options.threads = threads;
    options.warmStart = warmStart;
    options.cancel = &call.token();
    if (call.reportsProgress())
        options.done = [&call, total = values.size()](int index, const StudyPoint& point) {
            call.post([index, point, total] {
                py::dict e = pointDict(point);
                e["kind"] = "study";
                e["index"] = index;
                e["total"] = total;
                return py::object(std::move(e));
            });
        };
    return call.run<StudyHandle>([&] {
        return StudyHandle{parameterName, runProjectStudy(h.project, parameter, values, options)};
    });
}

}  // namespace

void bindStudy(py::module_& m)
{
    py::class_<StudyHandle>(m, "Study", "A parameter study: one plan per value, in the order of the values.")
        .def_readonly("parameter", &StudyHandle::parameter)
        .def_property_readonly("points",
                               [](const StudyHandle& s) {
                                   py::list rows;
                                   for (const StudyPoint& p : s.points) rows.append(pointDict(p));
                                   return rows;
                               },
                               "One dict per value: parameter, status, message (why a plan failed), travel_time (s), cost, work (J), objective, "
                               "max_violation, max_force, iterations.")
        .def_property_readonly("columns",
                               [](const StudyHandle& s) {
                                   py::dict c;
                                   auto column = [&](const char* name, auto field) {
                                       Eigen::VectorXd v(static_cast<Eigen::Index>(s.points.size()));
                                       for (std::size_t i = 0; i < s.points.size(); ++i)
                                           v[static_cast<Eigen::Index>(i)] = field(s.points[i]);
                                       c[name] = toArray(v);
                                   };
                                   column("parameter", [](const StudyPoint& p) { return p.parameter; });
                                   column("travel_time", [](const StudyPoint& p) { return p.travelTime; });
                                   column("cost", [](const StudyPoint& p) { return p.cost; });
                                   column("work", [](const StudyPoint& p) { return p.work; });
                                   column("objective", [](const StudyPoint& p) { return p.objective; });
                                   column("max_violation", [](const StudyPoint& p) { return p.maxViolation; });
                                   column("max_force", [](const StudyPoint& p) { return p.maxForce; });
                                   column("iterations", [](const StudyPoint& p) { return static_cast<double>(p.iterations); });
                                   column("inner_iterations", [](const StudyPoint& p) { return static_cast<double>(p.innerIterations); });
                                   return c;
                               },
                               "The same as arrays, by column.")
        .def_property_readonly("statuses",
                               [](const StudyHandle& s) {
                                   std::vector<std::string> names;
                                   for (const StudyPoint& p : s.points) names.push_back(toString(p.status));
                                   return names;
                               })
        .def("csv", [](const StudyHandle& s) { return studyCsvText(s.parameter, s.points); },
             "The study CSV, byte-identical to variplan-cli study --out's (and the window's File > Export study CSV).")
        .def("__len__", [](const StudyHandle& s) { return s.points.size(); })
        .def("__repr__", [](const StudyHandle& s) {
            return "<variplan.Study of " + s.parameter + ": " + std::to_string(s.points.size()) + " values>";
        });

    auto project = py::reinterpret_borrow<py::class_<ProjectHandle>>(m.attr("Project"));
    project.def("study", &runStudy, py::arg("parameter"), py::arg("values") = py::none(), py::arg("solver") = "ipopt",
                py::arg("threads") = 0, py::arg("warm_start") = true, py::arg("progress") = py::none(), py::arg("cancel") = nullptr,
                "Plans once per value of the parameter: iota, ee-mass, leg-mass, slider-mass or torque-limit (values: None "
                "for the robot's default sweep). progress(event) gets each finished value's dict; cancel or Ctrl+C stop "
                "it (values not reached keep status 'failed').");
}

}  // namespace variplan::python
