#pragma once
// A first-order forward-mode scalar of fixed width: a value and its N directional derivatives. The
// stage kernels' weighted Hessians run their hand-written reverse sweeps on it (reverse over forward:
// dynamics/AffineAccelerationHessian.h), where it replaces Eigen's AutoDiffScalar.
//
// Why not AutoDiffScalar<Matrix<double, N, 1>>: measured on the hexapod's sweeps (`variplan-bench
// kernels`, docs/notebook/2026-12-24-a-tangent-scalar.md), its forward sweep over 12 directions cost
// 50x the double one, where the arithmetic is 13x: its expression templates build a temporary
// derivative vector for every partial sum and evaluate the products' derivatives through generic
// CwiseBinaryOps. Here each operation is one fused loop over the N derivatives (a * b: a.d b.v + b.d a.v,
// in that order), written once, which the compiler vectorises.
//
// Interface: what the kernels and GenericLinearSolve.h use of AutoDiffScalar (value(), derivatives(),
// the (value, count, index) seed), the arithmetic with doubles on either side, sin, cos, sqrt and the stable
// functions of StableMath.h. Eigen's matrices hold it through the NumTraits below.

#include "model/StableMath.h"

#include <Eigen/Core>
#include <cmath>

namespace variplan {

template <int N>
class Tangent {
public:
    using Derivatives = Eigen::Matrix<double, N, 1>;

    Tangent() : v_(0.0) { fill(0.0); }
    // Implicit from a double, as AutoDiffScalar: a constant (zero derivatives).
    Tangent(double value) : v_(value) { fill(0.0); }  // NOLINT(google-explicit-constructor)
    Tangent(double value, const Derivatives& derivatives) : v_(value) { derivativeMap() = derivatives; }
    /// The independent variable `index` of `count` (= N): derivative 1 in that direction.
    Tangent(double value, int count, int index) : v_(value)
    {
        (void)count;
        fill(0.0);
        d_[index] = 1.0;
    }

    double value() const { return v_; }
    Eigen::Map<const Derivatives> derivatives() const { return Eigen::Map<const Derivatives>(d_); }

    Tangent operator-() const
    {
        Tangent r(v_ * -1.0, NoInit{});
        for (int i = 0; i < N; ++i) r.d_[i] = -d_[i];
        return r;
    }
    Tangent& operator+=(const Tangent& b)
    {
        v_ += b.v_;
        for (int i = 0; i < N; ++i) d_[i] += b.d_[i];
        return *this;
    }
    Tangent& operator-=(const Tangent& b)
    {
        v_ -= b.v_;
        for (int i = 0; i < N; ++i) d_[i] -= b.d_[i];
        return *this;
    }
    Tangent& operator*=(const Tangent& b) { return *this = *this * b; }
    Tangent& operator/=(const Tangent& b) { return *this = *this / b; }
    Tangent& operator+=(double b)
    {
        v_ += b;
        return *this;
    }
    Tangent& operator-=(double b)
    {
        v_ -= b;
        return *this;
    }
    Tangent& operator*=(double b)
    {
        v_ *= b;
        for (int i = 0; i < N; ++i) d_[i] *= b;
        return *this;
    }
    Tangent& operator/=(double b)
    {
        v_ /= b;
        for (int i = 0; i < N; ++i) d_[i] /= b;
        return *this;
    }

    friend Tangent operator+(const Tangent& a, const Tangent& b)
    {
        Tangent r(a.v_ + b.v_, NoInit{});
        for (int i = 0; i < N; ++i) r.d_[i] = a.d_[i] + b.d_[i];
        return r;
    }
    friend Tangent operator-(const Tangent& a, const Tangent& b)
    {
        Tangent r(a.v_ - b.v_, NoInit{});
        for (int i = 0; i < N; ++i) r.d_[i] = a.d_[i] - b.d_[i];
        return r;
    }
    friend Tangent operator*(const Tangent& a, const Tangent& b)
    {
        Tangent r(a.v_ * b.v_, NoInit{});
        for (int i = 0; i < N; ++i) r.d_[i] = a.d_[i] * b.v_ + b.d_[i] * a.v_;
        return r;
    }
    // (a/b)' = (a' - (a/b) b') / b: no b^2, which could overflow or underflow where a/b does not.
    friend Tangent operator/(const Tangent& a, const Tangent& b)
    {
        const double q = a.v_ / b.v_;
        Tangent r(q, NoInit{});
        for (int i = 0; i < N; ++i) r.d_[i] = (a.d_[i] - b.d_[i] * q) / b.v_;
        return r;
    }
    friend Tangent operator+(const Tangent& a, double b) { return a.withValue(a.v_ + b); }
    friend Tangent operator+(double a, const Tangent& b) { return b.withValue(a + b.v_); }
    friend Tangent operator-(const Tangent& a, double b) { return a.withValue(a.v_ - b); }
    friend Tangent operator-(double a, const Tangent& b) { return (-b).withValue(a - b.v_); }
    friend Tangent operator*(const Tangent& a, double b) { return a.scaled(a.v_ * b, b); }
    friend Tangent operator*(double a, const Tangent& b) { return b.scaled(a * b.v_, a); }
    friend Tangent operator/(const Tangent& a, double b)
    {
        Tangent r(a.v_ / b, NoInit{});
        for (int i = 0; i < N; ++i) r.d_[i] = a.d_[i] / b;
        return r;
    }
    friend Tangent operator/(double a, const Tangent& b)
    {
        const double q = a / b.v_;
        return b.scaled(q, -q / b.v_);
    }

    friend bool operator<(const Tangent& a, const Tangent& b) { return a.v_ < b.v_; }
    friend bool operator>(const Tangent& a, const Tangent& b) { return a.v_ > b.v_; }
    friend bool operator==(const Tangent& a, const Tangent& b) { return a.v_ == b.v_; }
    friend bool operator!=(const Tangent& a, const Tangent& b) { return a.v_ != b.v_; }

    friend Tangent sin(const Tangent& x) { return x.scaled(std::sin(x.v_), std::cos(x.v_)); }
    friend Tangent cos(const Tangent& x) { return x.scaled(std::cos(x.v_), -std::sin(x.v_)); }
    /// tanh' = 1 - tanh^2: finite for every finite x (StableMath.h says why that matters).
    friend Tangent stableTanh(const Tangent& x)
    {
        const double t = stableTanh(x.v_);
        return x.scaled(t, 1.0 - t * t);
    }
    /// sqrt' = 1 / (2 sqrt), taken as 0 where sqrt is 0 (StableMath.h's convention).
    friend Tangent stableSqrt(const Tangent& x)
    {
        const double r = stableSqrt(x.v_);
        return r == 0.0 ? Tangent(r) : x.scaled(r, 0.5 / r);
    }
    /// sqrt' = 1 / (2 sqrt), as AutoDiffScalar's (infinite at 0; NaN for a negative argument).
    friend Tangent sqrt(const Tangent& x)
    {
        const double r = std::sqrt(x.v_);
        return x.scaled(r, 0.5 / r);
    }
    friend double valueOf(const Tangent& x) { return x.v_; }

private:
    struct NoInit {};
    Tangent(double value, NoInit) : v_(value) {}
    void fill(double x)
    {
        for (int i = 0; i < N; ++i) d_[i] = x;
    }
    Eigen::Map<Derivatives> derivativeMap() { return Eigen::Map<Derivatives>(d_); }
    /// This tangent's derivatives times `factor`, with the value `value` (the chain rule's step).
    Tangent scaled(double value, double factor) const
    {
        Tangent r(value, NoInit{});
        for (int i = 0; i < N; ++i) r.d_[i] = d_[i] * factor;
        return r;
    }
    Tangent withValue(double value) const
    {
        Tangent r(*this);
        r.v_ = value;
        return r;
    }

    double v_;
    double d_[N];
};

}  // namespace variplan

namespace Eigen {

template <int N>
struct NumTraits<variplan::Tangent<N>> : NumTraits<double> {
    using Real = variplan::Tangent<N>;
    using NonInteger = variplan::Tangent<N>;
    using Nested = variplan::Tangent<N>;
    using Literal = double;
    enum { IsComplex = 0, RequireInitialization = 1, ReadCost = N + 1, AddCost = N + 1, MulCost = 2 * N + 1 };
};

// Products and sums of a tangent matrix with a double one (R * a, a constant vector) are tangents.
template <int N, typename BinaryOp>
struct ScalarBinaryOpTraits<variplan::Tangent<N>, double, BinaryOp> {
    using ReturnType = variplan::Tangent<N>;
};
template <int N, typename BinaryOp>
struct ScalarBinaryOpTraits<double, variplan::Tangent<N>, BinaryOp> {
    using ReturnType = variplan::Tangent<N>;
};

}  // namespace Eigen
