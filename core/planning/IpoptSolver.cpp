#include "planning/IpoptSolver.h"

#include "planning/NonFiniteEvaluation.h"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <thread>
#include <stdexcept>

namespace variplan {

std::string toString(PlanStatus s)
{
    switch (s) {
    case PlanStatus::Optimal: return "optimal";
    case PlanStatus::Acceptable: return "acceptable";
    case PlanStatus::MaxIterations: return "max-iterations";
    case PlanStatus::Infeasible: return "infeasible";
    case PlanStatus::Failed: return "failed";
    case PlanStatus::Cancelled: return "cancelled";
    }
    return "failed";
}

namespace {

using Ipopt::Index;
using Ipopt::Number;

/// problem's objective at z, or `otherwise` where it cannot be evaluated there.
double objectiveOr(const NlpProblem& problem, const Eigen::VectorXd& z, double otherwise)
{
    try {
        return problem.objective(z);
    } catch (const std::exception&) {  // NonFiniteEvaluation, or the model's own failure
        return otherwise;
    }
}

/// ": why" for the returns that say what went wrong ("" for the others).
std::string failureInWords(Ipopt::SolverReturn status)
{
    using Ipopt::SolverReturn;
    switch (status) {
    case SolverReturn::STOP_AT_TINY_STEP: return ": the steps became too small to make progress";
    case SolverReturn::DIVERGING_ITERATES: return ": the iterates diverged";
    case SolverReturn::RESTORATION_FAILURE: return ": its feasibility restoration failed (the problem may be infeasible)";
    case SolverReturn::ERROR_IN_STEP_COMPUTATION: return ": the step could not be computed";
    case SolverReturn::INVALID_NUMBER_DETECTED: return ": the model gave a value that is not finite (inf or NaN)";
    case SolverReturn::TOO_FEW_DEGREES_OF_FREEDOM: return ": too few degrees of freedom";
    default: return "";
    }
}

/// Adapts an NlpProblem to Ipopt's TNLP callbacks (dense vectors in, sparse Jacobian triplets out).
class ProblemAdapter final : public Ipopt::TNLP {
public:
    ProblemAdapter(const NlpProblem& problem, PlanResult& result, const IpoptOptions& options,
                   std::chrono::steady_clock::time_point start)
        : problem_(problem), result_(result), options_(options), start_(start)
    {
    }

    bool intermediate_callback(Ipopt::AlgorithmMode, Index iter, Number objective, Number primalInfeasibility, Number,
                               Number mu, Number, Number, Number, Number, Index, const Ipopt::IpoptData*,
                               Ipopt::IpoptCalculatedQuantities*) override
    {
        if (options_.progress) {
            PlanProgress p;
            p.solver = PlanProgress::Solver::Ipopt;
            p.kind = PlanProgress::Kind::Ipopt;
            p.inner = iter;
            p.merit = objective;
            p.objective = objective;
            p.equalityViolation = primalInfeasibility;
            p.penalty = mu;
            p.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
            options_.progress(p);
        }
        if (!nonFinite_.empty()) return false;  // the model broke down: stop, and say where (finalize_solution)
        return !(options_.cancel && options_.cancel->isCancelled());  // false: Ipopt stops (USER_REQUESTED_STOP)
    }

    bool get_nlp_info(Index& n, Index& m, Index& nnzJac, Index& nnzHess, IndexStyleEnum& style) override
    {
        n = problem_.variableCount();
        m = problem_.constraintCount();
        nnzJac = static_cast<Index>(problem_.jacobianStructure().size());
        nnzHess = problem_.hasHessian() ? static_cast<Index>(problem_.hessianStructure().size()) : 0;
        style = TNLP::C_STYLE;
        return true;
    }

    bool get_bounds_info(Index n, Number* xl, Number* xu, Index m, Number* gl, Number* gu) override
    {
        Eigen::VectorXd zl, zu, cl, cu;
        problem_.variableBounds(zl, zu);
        problem_.constraintBounds(cl, cu);
        auto big = [](double v) { return std::isinf(v) ? (v > 0 ? 2e19 : -2e19) : v; };
        for (Index i = 0; i < n; ++i) { xl[i] = big(zl[i]); xu[i] = big(zu[i]); }
        for (Index i = 0; i < m; ++i) { gl[i] = big(cl[i]); gu[i] = big(cu[i]); }
        return true;
    }

    bool get_starting_point(Index n, bool initX, Number* x, bool, Number*, Number*, Index, bool, Number*) override
    {
        if (initX) Eigen::Map<Eigen::VectorXd>(x, n) = problem_.initialPoint();
        return true;
    }

    // Ipopt asks for f, its gradient, g and the Jacobian at the same x in separate callbacks; the
    // gradient and the Jacobian share the robot's force derivatives, so both come from one
    // evaluateWithDerivatives per point (the AL's merit uses the same kernel: a fair comparison).
    // Values alone at a line-search trial point stay cheap (no derivatives).
    // Each evaluation that finds a NaN or an Inf (NonFiniteEvaluation), or throws, answers false,
    // which Ipopt takes as an invalid number; the message is kept, and the next intermediate_callback stops.
    bool eval_f(Index n, const Number* x, bool newX, Number& f) override
    {
        return guarded([&] {
            if (newX) derivativesAtX_ = false;
            f = derivativesAtX_ ? f_ : problem_.objective(Eigen::Map<const Eigen::VectorXd>(x, n));
            return std::isfinite(f);
        });
    }

    bool eval_grad_f(Index n, const Number* x, bool newX, Number* g) override
    {
        return guarded([&] {
            evaluateDerivatives(n, x, newX);
            Eigen::Map<Eigen::VectorXd>(g, n) = grad_;
            return grad_.allFinite();
        });
    }

    bool eval_g(Index n, const Number* x, bool newX, Index m, Number* g) override
    {
        return guarded([&] {
            if (newX) derivativesAtX_ = false;
            if (!derivativesAtX_) problem_.constraints(Eigen::Map<const Eigen::VectorXd>(x, n), values_);
            Eigen::Map<Eigen::VectorXd>(g, m) = values_;
            return values_.allFinite();
        });
    }

    bool eval_jac_g(Index n, const Number* x, bool newX, Index, Index nnz, Index* rows, Index* cols, Number* values) override
    {
        if (!values) {
            const auto& s = problem_.jacobianStructure();
            for (Index e = 0; e < nnz; ++e) { rows[e] = s[static_cast<std::size_t>(e)].row; cols[e] = s[static_cast<std::size_t>(e)].col; }
            return true;
        }
        return guarded([&] {
            evaluateDerivatives(n, x, newX);
            Eigen::Map<Eigen::VectorXd>(values, nnz) = jac_;
            return jac_.allFinite();
        });
    }

    bool eval_h(Index n, const Number* x, bool, Number sigma, Index m, const Number* lambda, bool, Index nnz,
                Index* rows, Index* cols, Number* values) override
    {
        if (!problem_.hasHessian()) return false;
        if (!values) {
            const auto& s = problem_.hessianStructure();
            for (Index e = 0; e < nnz; ++e) { rows[e] = s[static_cast<std::size_t>(e)].row; cols[e] = s[static_cast<std::size_t>(e)].col; }
            return true;
        }
        return guarded([&] {
            problem_.hessianValues(Eigen::Map<const Eigen::VectorXd>(x, n), sigma, Eigen::Map<const Eigen::VectorXd>(lambda, m), hess_);
            Eigen::Map<Eigen::VectorXd>(values, nnz) = hess_;
            return hess_.allFinite();
        });
    }

    void finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x, const Number*, const Number*, Index,
                           const Number*, const Number*, Number obj, const Ipopt::IpoptData*,
                           Ipopt::IpoptCalculatedQuantities*) override
    {
        result_.z = Eigen::Map<const Eigen::VectorXd>(x, n);
        result_.objective = obj;
        using Ipopt::SolverReturn;
        switch (status) {
        case SolverReturn::SUCCESS: result_.status = PlanStatus::Optimal; result_.message = "optimal solution found"; break;
        case SolverReturn::STOP_AT_ACCEPTABLE_POINT: result_.status = PlanStatus::Acceptable; result_.message = "acceptable point"; break;
        case SolverReturn::MAXITER_EXCEEDED:
        case SolverReturn::CPUTIME_EXCEEDED: result_.status = PlanStatus::MaxIterations; result_.message = "iteration limit reached"; break;
        case SolverReturn::USER_REQUESTED_STOP: result_.status = PlanStatus::Cancelled; result_.message = "cancelled"; break;
        case SolverReturn::LOCAL_INFEASIBILITY: result_.status = PlanStatus::Infeasible; result_.message = "converged to a point of local infeasibility: the constraints cannot be met"; break;
        default:
            result_.status = PlanStatus::Failed;
            result_.message = "Ipopt stopped" + failureInWords(status) + " (return code " + std::to_string(static_cast<int>(status)) + ")";
            break;
        }
        if (!nonFinite_.empty()) {
            result_.status = PlanStatus::Failed;
            result_.message = nonFinite_;
        }
        // Ipopt's obj is of its last evaluated iterate, 0 where it stopped before one (measured: "objective
        // 0" printed and tabled for a plan whose cost was infinite): the objective of the point returned.
        if (result_.status != PlanStatus::Optimal && result_.status != PlanStatus::Acceptable) {
            result_.objective = objectiveOr(problem_, result_.z, std::numeric_limits<double>::infinity());
        }
    }

    /// The first failed (non-finite or throwing) evaluation's message (empty: none).
    const std::string& nonFinite() const { return nonFinite_; }

private:
    const NlpProblem& problem_;
    PlanResult& result_;
    const IpoptOptions& options_;
    std::chrono::steady_clock::time_point start_;
    /// f, gradient, g and Jacobian at x, once per point.
    void evaluateDerivatives(Index n, const Number* x, bool newX)
    {
        if (newX) derivativesAtX_ = false;
        if (derivativesAtX_) return;
        problem_.evaluateWithDerivatives(Eigen::Map<const Eigen::VectorXd>(x, n), f_, grad_, values_, jac_);
        derivativesAtX_ = true;
    }

    template <class Evaluate>
    bool guarded(Evaluate&& evaluate)
    {
        try {
            return evaluate();
        } catch (const NonFiniteEvaluation& e) {
            if (nonFinite_.empty()) nonFinite_ = e.what();
        } catch (const std::exception& e) {  // Ipopt would swallow it, and its message with it
            if (nonFinite_.empty()) nonFinite_ = std::string("the evaluation failed: ") + e.what();
        }
        derivativesAtX_ = false;
        return false;
    }

    std::string nonFinite_;
    Eigen::VectorXd grad_, values_, jac_, hess_;
    double f_ = 0.0;
    bool derivativesAtX_ = false;  ///< f_, grad_, values_, jac_ hold the current x's
};

}  // namespace

void IpoptOptions::validate() const
{
    if (!(tolerance > 0)) throw std::invalid_argument("ipopt.tolerance: must be > 0");
    if (!(constraintTolerance > 0)) throw std::invalid_argument("ipopt.constraint_tolerance: must be > 0");
    if (maxIterations < 1) throw std::invalid_argument("ipopt.max_iterations: must be >= 1");
    if (printLevel < 0 || printLevel > 12) throw std::invalid_argument("ipopt.print_level: must be 0 .. 12");
}

PlanResult solveWithIpopt(const NlpProblem& problem, const IpoptOptions& options)
{
    options.validate();
    // Debian's Ipopt 3.11 uses the sequential MUMPS build, whose Fortran state is global: two
    // solves at once crash (measured: segmentation faults in a 2-thread study). One at a time;
    // a solve waiting for its turn can still be cancelled.
    // (try_lock and a 5 ms sleep, not try_lock_for: that one waits in pthread_mutex_clocklock,
    // which ThreadSanitizer cannot see, and it then reports every unlock as wrong.)
    static std::mutex ipoptMutex;
    const auto t0 = std::chrono::steady_clock::now();
    PlanResult result;
    result.method = options.limitedMemoryHessian ? "Ipopt (limited-memory Hessian)" : "Ipopt (exact Hessian)";
    std::unique_lock lock(ipoptMutex, std::defer_lock);
    for (; !lock.try_lock(); std::this_thread::sleep_for(std::chrono::milliseconds(5)))
        if (options.cancel && options.cancel->isCancelled()) {
            result.status = PlanStatus::Cancelled;
            result.message = "cancelled while waiting for another Ipopt solve";
            result.z = problem.initialPoint();
            result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            return result;
        }
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
    app->Options()->SetIntegerValue("print_level", options.printLevel);
    app->Options()->SetStringValue("sb", "yes");
    if (!problem.hasHessian() || options.limitedMemoryHessian)
        app->Options()->SetStringValue("hessian_approximation", "limited-memory");
    app->Options()->SetNumericValue("tol", options.tolerance);
    app->Options()->SetNumericValue("constr_viol_tol", options.constraintTolerance);
    app->Options()->SetIntegerValue("max_iter", options.maxIterations);
    if (app->Initialize() != Ipopt::Solve_Succeeded) {
        result.message = "Ipopt failed to initialise";
        return result;
    }
    auto* adapter = new ProblemAdapter(problem, result, options, t0);
    Ipopt::SmartPtr<Ipopt::TNLP> nlp = adapter;
    const Ipopt::ApplicationReturnStatus st = app->OptimizeTNLP(nlp);
    if (result.z.size() == 0) {
        result.status = PlanStatus::Failed;
        result.message = adapter->nonFinite().empty()
                             ? "Ipopt returned status " + std::to_string(static_cast<int>(st)) + " before a solution"
                             : adapter->nonFinite();
        result.z = problem.initialPoint();
        result.objective = objectiveOr(problem, result.z, std::numeric_limits<double>::infinity());
    }
    if (auto stats = app->Statistics(); Ipopt::IsValid(stats)) result.iterations = stats->IterationCount();
    try {
        const Violation v = constraintViolation(problem, result.z);
        result.equalityViolation = v.equality;
        result.inequalityViolation = std::max(v.inequality, v.bounds);
    } catch (const NonFiniteEvaluation&) {  // the point it stopped at is where the model broke down
        result.equalityViolation = result.inequalityViolation = std::numeric_limits<double>::infinity();
    }
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return result;
}

}  // namespace variplan
