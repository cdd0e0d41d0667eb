#pragma once
// The smooth functions the robots' generic kernels use (tanh, sqrt), written so that their
// derivatives stay finite at every nesting depth of Eigen's forward-mode AutoDiffScalar.
//
// Why: Eigen differentiates tanh as 1 / cosh(x)^2. Nested (the planner's exact Hessians), the inner
// cosh is itself an AutoDiffScalar, and once |x| > ~355 cosh overflows: 1 / inf^2 = 0 for the first
// derivative but inf / inf = NaN for the second. A friction smoothing of 1e-3 m/s puts leg speeds
// of 0.36 m/s there, so the hexapod with friction could not be planned at all
// (docs/notebook/2026-12-18-nan-free-kernels-and-option-matrix.md). Here every derivative is
// written in terms of the function's own value (tanh' = 1 - tanh^2, sqrt' = 1 / (2 sqrt)), computed
// recursively one nesting level at a time, so each level's value is a bounded, finite number
// whenever the function's is.
//
// Every kernel templated on its scalar calls these, never std::tanh / std::sqrt directly (a test
// scans the kernels' headers for it).

#include <Eigen/Core>
#include <cmath>
#include <unsupported/Eigen/AutoDiff>

namespace variplan {

/// The plain double inside a (nested) AutoDiffScalar.
inline double valueOf(double x) { return x; }
template <class Der>
double valueOf(const Eigen::AutoDiffScalar<Der>& x)
{
    return valueOf(x.value());
}

inline double stableTanh(double x) { return std::tanh(x); }

/// tanh on an AutoDiffScalar (any nesting depth): value tanh(x), derivative (1 - tanh(x)^2) x'.
/// Finite for every finite x: tanh saturates at +-1 and 1 - t^2 at 0.
template <class Der>
auto stableTanh(const Eigen::AutoDiffScalar<Der>& x)
{
    using Plain = typename Eigen::internal::remove_all<Der>::type::PlainObject;
    using Value = typename Plain::Scalar;  // double, or the next level's AutoDiffScalar
    const Value t = stableTanh(x.value());
    const Value slope = Value(1.0) - t * t;
    Plain derivatives = x.derivatives();
    derivatives *= slope;
    return Eigen::AutoDiffScalar<Plain>(t, derivatives);
}

inline double stableSqrt(double x) { return std::sqrt(x); }

/// sqrt on an AutoDiffScalar (any nesting depth): value r = sqrt(x), derivative x' / (2 r) for
/// r > 0. At x = 0 (r = 0, where sqrt has no derivative) the derivative is taken as 0, the one-sided
/// derivative of sqrt(max(x, 0)) from below, so an argument that reaches 0 with a zero derivative
/// gives 0, not 0 * inf = NaN. A negative argument stays NaN: no such configuration exists, and the
/// planner's evaluation check reports it by stage and quantity.
template <class Der>
auto stableSqrt(const Eigen::AutoDiffScalar<Der>& x)
{
    using Plain = typename Eigen::internal::remove_all<Der>::type::PlainObject;
    using Value = typename Plain::Scalar;
    const Value r = stableSqrt(x.value());
    Plain derivatives = x.derivatives();
    if (valueOf(r) == 0.0) {
        derivatives.setZero();
    } else {  // r > 0, or NaN (then the derivatives are NaN too)
        const Value slope = Value(0.5) / r;
        derivatives *= slope;
    }
    return Eigen::AutoDiffScalar<Plain>(r, derivatives);
}

}  // namespace variplan
