#include "io/PlannerSettings.h"

#include <stdexcept>

namespace variplan {

std::string toString(PlannerKind k)
{
    switch (k) {
    case PlannerKind::AugmentedLagrangian: return "al";
    case PlannerKind::InteriorPoint: return "interior-point";
    case PlannerKind::Ipopt: break;
    }
    return "ipopt";
}
std::string displayName(PlannerKind k)
{
    switch (k) {
    case PlannerKind::AugmentedLagrangian: return "AL";
    case PlannerKind::InteriorPoint: return "interior point";
    case PlannerKind::Ipopt: break;
    }
    return "Ipopt";
}
PlannerKind plannerKindFromString(const std::string& name)
{
    if (name == "al") return PlannerKind::AugmentedLagrangian;
    if (name == "interior-point") return PlannerKind::InteriorPoint;
    if (name == "ipopt") return PlannerKind::Ipopt;
    throw std::invalid_argument("unknown planner '" + name + "' (al, interior-point, ipopt)");
}
std::string toString(AugmentedLagrangianOptions::Preconditioner p)
{
    using P = AugmentedLagrangianOptions::Preconditioner;
    return p == P::Newton ? "newton" : (p == P::Diagonal ? "diagonal" : "none");
}
AugmentedLagrangianOptions::Preconditioner preconditionerFromString(const std::string& name)
{
    using P = AugmentedLagrangianOptions::Preconditioner;
    if (name == "newton") return P::Newton;
    if (name == "diagonal") return P::Diagonal;
    if (name == "none") return P::None;
    throw std::invalid_argument("unknown preconditioner '" + name + "' (newton, diagonal, none)");
}


PlannerSettings plannerSettingsFromJson(const JsonReader& r)
{
    PlannerSettings s;
    const std::string solver = r.string("solver", toString(s.solver));
    try {
        s.solver = plannerKindFromString(solver);
    } catch (const std::invalid_argument& e) {
        r.fail("solver", e.what());
    }
    const JsonReader a = r.objectOrEmpty("al");
    AugmentedLagrangianOptions& al = s.al;
    al.initialPenalty = a.number("initial_penalty", al.initialPenalty);
    al.penaltyIncrease = a.number("penalty_increase", al.penaltyIncrease);
    al.maxPenalty = a.number("max_penalty", al.maxPenalty);
    al.feasibilityTolerance = a.number("feasibility_tolerance", al.feasibilityTolerance);
    al.optimalityTolerance = a.number("optimality_tolerance", al.optimalityTolerance);
    al.maxOuterIterations = a.integer("max_outer_iterations", al.maxOuterIterations, -1000000, 1000000);
    al.inner.maxIterations = a.integer("max_inner_iterations", al.inner.maxIterations, -1000000, 100000000);
    al.inner.memory = a.integer("lbfgs_memory", al.inner.memory, -1000, 1000);
    al.stagewiseMaxIterations = a.integer("max_stagewise_iterations", al.stagewiseMaxIterations, -1000000, 100000000);
    al.maxTotalInnerIterations = a.integer("max_total_inner_iterations", al.maxTotalInnerIterations, -1000000, 1000000000);
    al.continuationIntervals = a.integer("continuation_intervals", al.continuationIntervals, -1000000, 100000000);
    const std::string innerName = a.string("inner", toString(al.innerSolver));
    try {
        al.innerSolver = innerSolverFromString(innerName);
    } catch (const std::invalid_argument& e) {
        a.fail("inner", e.what());
    }
    const std::string pre = a.string("preconditioner", toString(al.preconditioner));
    try {
        al.preconditioner = preconditionerFromString(pre);
    } catch (const std::invalid_argument& e) {
        a.fail("preconditioner", e.what());
    }
    a.rejectUnknownKeys();
    const JsonReader ipm = r.objectOrEmpty("interior_point");
    InteriorPointOptions& interior = s.interiorPoint;
    interior.tolerance = ipm.number("tolerance", interior.tolerance);
    interior.constraintTolerance = ipm.number("constraint_tolerance", interior.constraintTolerance);
    interior.maxIterations = ipm.integer("max_iterations", interior.maxIterations, -1000000, 100000000);
    ipm.rejectUnknownKeys();
    const JsonReader i = r.objectOrEmpty("ipopt");
    IpoptOptions& ip = s.ipopt;
    ip.tolerance = i.number("tolerance", ip.tolerance);
    ip.constraintTolerance = i.number("constraint_tolerance", ip.constraintTolerance);
    ip.maxIterations = i.integer("max_iterations", ip.maxIterations, -1000000, 100000000);
    ip.limitedMemoryHessian = i.boolean("limited_memory_hessian", ip.limitedMemoryHessian);
    i.rejectUnknownKeys();
    r.rejectUnknownKeys();
    return s;
}

QJsonObject plannerSettingsToJson(const PlannerSettings& s)
{
    const AugmentedLagrangianOptions& al = s.al;
    const IpoptOptions& ip = s.ipopt;
    return {{"solver", QString::fromStdString(toString(s.solver))},
            {"al", QJsonObject{{"initial_penalty", al.initialPenalty}, {"penalty_increase", al.penaltyIncrease},
                               {"max_penalty", al.maxPenalty}, {"feasibility_tolerance", al.feasibilityTolerance},
                               {"optimality_tolerance", al.optimalityTolerance},
                               {"max_outer_iterations", al.maxOuterIterations},
                               {"inner", QString::fromStdString(toString(al.innerSolver))},
                               {"max_stagewise_iterations", al.stagewiseMaxIterations},
                               {"max_total_inner_iterations", al.maxTotalInnerIterations},
                               {"continuation_intervals", al.continuationIntervals},
                               {"max_inner_iterations", al.inner.maxIterations}, {"lbfgs_memory", al.inner.memory},
                               {"preconditioner", QString::fromStdString(toString(al.preconditioner))}}},
            {"interior_point", QJsonObject{{"tolerance", s.interiorPoint.tolerance},
                                           {"constraint_tolerance", s.interiorPoint.constraintTolerance},
                                           {"max_iterations", s.interiorPoint.maxIterations}}},
            {"ipopt", QJsonObject{{"tolerance", ip.tolerance}, {"constraint_tolerance", ip.constraintTolerance},
                                  {"max_iterations", ip.maxIterations},
                                  {"limited_memory_hessian", ip.limitedMemoryHessian}}}};
}

}  // namespace variplan
