// `import variplan`: VariPlan's core from Python (docs/python.md). Every call that solves runs off
// the GIL on a thread of its own while the calling thread delivers progress to Python and watches
// for Ctrl+C (BlockingCall), so results are those of variplan-cli, bit for bit.

#include "Bindings.h"

PYBIND11_MODULE(variplan, m)
{
    m.doc() = "VariPlan: inverse kinematics along paths and minimum time-energy planning of robot manipulators "
              "(the serial arm, the planar PKM, the Gough-Stewart platform, the planar five-bar). SI units "
              "throughout (m, rad, s, N, J).";
    m.attr("__version__") = VARIPLAN_VERSION;
    variplan::python::bindProject(m);
    variplan::python::bindIk(m);
    variplan::python::bindPlan(m);
    variplan::python::bindStudy(m);
}
