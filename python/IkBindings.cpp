// variplan.IkResult: the IK along the arm's path as NumPy arrays (one row per path point), the
// same doubles variplan-cli solve writes, and its joints CSV byte for byte.

#include "Bindings.h"
#include "BlockingCall.h"
#include "PythonValues.h"

#include "io/JointCsv.h"
#include "run/ProjectRuns.h"

#include <pybind11/stl.h>

#include <string_view>

namespace py = pybind11;

namespace variplan::python {

namespace {

py::array_t<double> pathArray(const Path& path)
{
    py::array_t<double> a({static_cast<py::ssize_t>(path.points.size()), py::ssize_t{2}});
    auto w = a.mutable_unchecked<2>();
    for (std::size_t i = 0; i < path.points.size(); ++i) {
        w(i, 0) = path.points[i].x();
        w(i, 1) = path.points[i].y();
    }
    return a;
}

template <class Field>
auto recordArray(const PathIkResult& r, Field field)
{
    using T = decltype(field(r.points.front()));
    py::array_t<T> a(static_cast<py::ssize_t>(r.size()));
    T* out = a.mutable_data();
    for (const PointRecord& p : r.points) *out++ = field(p);
    return a;
}

py::dict ikSummary(const IkRun& run)
{
    const PathIkResult& r = run.result;
    py::dict d;
    d["solver"] = run.solverName;
    d["scheme"] = toString(run.options.scheme);
    d["warm_start"] = toString(run.options.warmStart);
    d["threads"] = r.threads;
    d["points"] = r.size();
    d["converged"] = r.count(IkStatus::Converged);
    d["max_iterations"] = r.count(IkStatus::MaxIterations);
    d["unreachable"] = r.count(IkStatus::Unreachable);
    d["not_solved"] = r.count(IkStatus::NotSolved);
    d["worst_error"] = r.worstError();
    std::ptrdiff_t at = -1;
    d["largest_step"] = r.largestJointStep(&at);
    d["largest_step_at"] = at;
    d["iterations"] = r.totalIterations();
    d["cancelled"] = r.cancelled;
    d["budget_exhausted"] = r.budgetExhausted;
    d["wall_seconds"] = r.wallSeconds;
    return d;
}

}  // namespace

ProgressCallback ikProgress(BlockingCall& call)
{
    if (!call.reportsProgress()) return {};
    return [&call](const ProgressBatch& b) {
        call.post([solved = b.solved, total = b.total, worker = b.worker] {
            py::dict e;
            e["kind"] = "ik";
            e["solved"] = solved;
            e["total"] = total;
            e["worker"] = worker;
            return py::object(std::move(e));
        });
    };
}

std::shared_ptr<IkHandle> solveIk(const Project& project, const py::object& progress, const CancelToken* cancel)
{
    if (!hasIkPath(project)) raiseError(project.active().title() + " has no IK path (its plans are in its own coordinates)");
    if (const ValidationReport r = validateProject(project); !r.ok()) raiseError(r.text());
    BlockingCall call(progress, cancel);
    const ProgressCallback onBatch = ikProgress(call);
    const CancelToken& token = call.token();
    return call.run<std::shared_ptr<IkHandle>>([&] {
        auto h = std::make_shared<IkHandle>();
        runIkInto(project, h->run, onBatch, &token);
        return h;
    });
}

void bindIk(py::module_& m)
{
    py::class_<IkHandle, std::shared_ptr<IkHandle>>(m, "IkResult",
                                                   "The IK along a path: arrays with one row per path point (m, rad).")
        .def_property_readonly("path", [](const IkHandle& h) { return pathArray(h.run.path); }, "Reference points, N x 2 (m).")
        .def_property_readonly("joints", [](const IkHandle& h) { return toRowsArray(h.run.result.joints); },
                               "Joint angles, N x dof (rad); NaN rows where a point was not solved.")
        .def_property_readonly("reached",
                               [](const IkHandle& h) {
                                   Eigen::MatrixXd xy(2, static_cast<Eigen::Index>(h.run.result.size()));
                                   for (std::size_t i = 0; i < h.run.result.size(); ++i)
                                       xy.col(static_cast<Eigen::Index>(i)) = h.run.result.points[i].reached;
                                   return toRowsArray(xy);
                               },
                               "End-effector positions the solved joints reach, N x 2 (m).")
        .def_property_readonly("errors", [](const IkHandle& h) { return recordArray(h.run.result, [](const PointRecord& p) { return p.error; }); },
                               "Distance from each reference point (m).")
        .def_property_readonly("iterations",
                               [](const IkHandle& h) { return recordArray(h.run.result, [](const PointRecord& p) { return p.iterations; }); })
        .def_property_readonly("workers",
                               [](const IkHandle& h) {
                                   return recordArray(h.run.result, [](const PointRecord& p) { return static_cast<std::int32_t>(p.worker); });
                               },
                               "The worker that solved each point (scheduling, not a result: may differ between runs).")
        .def_property_readonly("statuses",
                               [](const IkHandle& h) {
                                   py::list names;
                                   for (const PointRecord& p : h.run.result.points) names.append(std::string(toString(p.status)));
                                   return py::module_::import("numpy").attr("array")(names);
                               },
                               "Each point's status: converged, max-iterations, unreachable or not-solved.")
        .def_property_readonly("converged", [](const IkHandle& h) { return h.run.result.count(IkStatus::Converged) == h.run.result.size(); },
                               "True when every point converged.")
        .def_property_readonly("cancelled", [](const IkHandle& h) { return h.run.result.cancelled; })
        .def_property_readonly("wall_seconds", [](const IkHandle& h) { return h.run.result.wallSeconds; })
        .def_property_readonly("summary", [](const IkHandle& h) { return ikSummary(h.run); })
        .def_property_readonly("status_line", [](const IkHandle& h) { return ikStatusLine(h.run); })
        .def(
            "csv", [](const IkHandle& h, bool workerColumn) {
                JointCsvOptions o;
                o.workerColumn = workerColumn;
                return jointCsvText(h.run.path, h.run.result, o);
            },
            py::arg("worker_column") = true, "The joints CSV, byte-identical to variplan-cli solve's.")
        .def("__len__", [](const IkHandle& h) { return h.run.result.size(); })
        .def("__repr__", [](const IkHandle& h) { return "<variplan.IkResult: " + ikStatusLine(h.run) + ">"; });

    py::class_<ProjectHandle> project = py::reinterpret_borrow<py::class_<ProjectHandle>>(m.attr("Project"));
    project.def(
        "solve_ik",
        [](const ProjectHandle& h, const py::object& progress, const CancelToken* cancel) { return solveIk(h.project, progress, cancel); },
        py::arg("progress") = py::none(), py::arg("cancel") = nullptr,
        "The IK of the active robot along its path (the serial arm's), with its workers; progress(event) gets "
        "{'kind': 'ik', 'solved', 'total', 'worker'} per batch; Ctrl+C or cancel stop it (IkResult.cancelled).");
}

}  // namespace variplan::python
