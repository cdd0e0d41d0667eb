#pragma once
// The parts of the variplan Python module, one file each: the project document, the IK along a
// path, plans, studies. module.cpp calls them in this order (later parts use earlier classes).

#include "project/Project.h"
#include "robots/RobotRuns.h"

#include <pybind11/pybind11.h>

#include <memory>
#include <string>

namespace variplan::python {

/// variplan.Project: the document and the folder it was read from (a path CSV named relative to
/// the file is found there after any edit, which rebuilds the document from JSON).
struct ProjectHandle {
    Project project;
    std::string folder;
};

/// variplan.IkResult: the IK of a robot along its path (held by the plans made along it).
struct IkHandle {
    IkRun run;
};

class BlockingCall;
/// The IK's batches as {'kind': 'ik', 'solved', 'total', 'worker'} events of `call` (none without a callback).
ProgressCallback ikProgress(BlockingCall& call);
/// The IK of the project's robot along its path, off the GIL (progress: batches of solved points).
std::shared_ptr<IkHandle> solveIk(const Project& project, const pybind11::object& progress, const CancelToken* cancel);

/// variplan.Error, CancelToken, Project and the module's functions (robots, scenarios).
void bindProject(pybind11::module_& m);
/// variplan.IkResult and Project.solve_ik.
void bindIk(pybind11::module_& m);
/// variplan.Plan, Project.plan and Project.initial_solution.
void bindPlan(pybind11::module_& m);
/// variplan.Study and Project.study.
void bindStudy(pybind11::module_& m);

}  // namespace variplan::python
