#include "planning/FixedPatternLdlt.h"

#include <stdexcept>

namespace variplan {

void FixedPatternLdlt::analyse(const Eigen::SparseMatrix<double>& upper)
{
    if (upper.rows() != upper.cols() || !upper.isCompressed())
        throw std::invalid_argument("FixedPatternLdlt: the matrix must be square and compressed");
    size_ = static_cast<int>(upper.cols());
    const int* outer = upper.outerIndexPtr();
    const int* inner = upper.innerIndexPtr();
    const auto n = static_cast<size_t>(size_);

    // The elimination tree and each column's count in L (row k of L reaches, from each of its
    // entries in A, up the tree to the first node this row has visited).
    std::vector<int> parent(n, -1), count(n, 0), visited(n, -1);
    for (int k = 0; k < size_; ++k) {
        visited[static_cast<size_t>(k)] = k;
        for (int p = outer[k]; p < outer[k + 1]; ++p)
            for (int i = inner[p]; i < k && visited[static_cast<size_t>(i)] != k; i = parent[static_cast<size_t>(i)]) {
                if (parent[static_cast<size_t>(i)] == -1) parent[static_cast<size_t>(i)] = k;
                ++count[static_cast<size_t>(i)];
                visited[static_cast<size_t>(i)] = k;
            }
    }
    columnStart_.assign(n + 1, 0);
    for (size_t j = 0; j < n; ++j) columnStart_[j + 1] = columnStart_[j] + count[j];
    row_.assign(static_cast<size_t>(columnStart_[n]), 0);
    value_.assign(row_.size(), 0.0);

    // Each row's work in the order the up-looking algorithm does it: A's entries scattered, then the
    // columns of its pattern in topological order (a path up the tree is reversed onto a stack).
    scatterStart_.assign(1, 0);
    scatterSlot_.clear();
    scatterIndex_.clear();
    updateStart_.assign(1, 0);
    updates_.clear();
    countBelowDiagonal_ = 0;
    factorised_ = false;
    std::vector<int> filled(n, 0), stack(n), path(n);
    std::fill(visited.begin(), visited.end(), -1);
    for (int k = 0; k < size_; ++k) {
        visited[static_cast<size_t>(k)] = k;
        size_t top = n;
        for (int p = outer[k]; p < outer[k + 1]; ++p) {
            int i = inner[p];
            if (i > k) {  // not the upper triangle: ignored, as Eigen's factorisation does
                ++countBelowDiagonal_;
                continue;
            }
            scatterSlot_.push_back(p);
            scatterIndex_.push_back(i);
            size_t length = 0;
            for (; visited[static_cast<size_t>(i)] != k; i = parent[static_cast<size_t>(i)]) {
                path[length++] = i;
                visited[static_cast<size_t>(i)] = k;
            }
            while (length > 0) stack[--top] = path[--length];
        }
        for (; top < n; ++top) {
            const int j = stack[top];
            const int begin = columnStart_[static_cast<size_t>(j)];
            const int end = begin + filled[static_cast<size_t>(j)]++;
            updates_.push_back({j, begin, end});
            row_[static_cast<size_t>(end)] = k;
        }
        scatterStart_.push_back(static_cast<int>(scatterSlot_.size()));
        updateStart_.push_back(static_cast<int>(updates_.size()));
    }
    pivots_.setZero(size_);
    inversePivots_.setZero(size_);
    work_.setZero(size_);
}

bool FixedPatternLdlt::factorise(const Eigen::SparseMatrix<double>& upper)
{
    if (upper.cols() != size_ || upper.nonZeros() != scatterStart_.back() + countBelowDiagonal_)
        throw std::invalid_argument("FixedPatternLdlt: the matrix is not of the analysed pattern");
    factorised_ = false;
    const double* a = upper.valuePtr();
    double* y = work_.data();
    double* d = pivots_.data();
    double* l = value_.data();
    const int* rows = row_.data();
    for (int k = 0; k < size_; ++k) {
        for (int s = scatterStart_[static_cast<size_t>(k)]; s < scatterStart_[static_cast<size_t>(k) + 1]; ++s)
            y[scatterIndex_[static_cast<size_t>(s)]] += a[scatterSlot_[static_cast<size_t>(s)]];
        double pivot = y[k];
        y[k] = 0.0;
        // Row k of L by a sparse triangular solve over its pattern; each entry's column updates the
        // entries still to come, and the pivot loses l_kj * y_j.
        for (int u = updateStart_[static_cast<size_t>(k)]; u < updateStart_[static_cast<size_t>(k) + 1]; ++u) {
            const RowUpdate& e = updates_[static_cast<size_t>(u)];
            const double yj = y[e.column];
            y[e.column] = 0.0;
            const double lkj = yj / d[e.column];
            for (int p = e.begin; p < e.end; ++p) y[rows[p]] -= l[p] * yj;
            pivot -= lkj * yj;
            l[e.end] = lkj;
        }
        d[k] = pivot;
        // Every entry a row scatters into is consumed (set back to zero) by its own solve, so work_
        // is clean for the next factorisation even after this early exit.
        if (pivot == 0.0) return false;
        // The solves scale by 1/D (Eigen's D^-1 * x): taken here once, not at every solve.
        inversePivots_[k] = 1.0 / pivot;
    }
    factorised_ = true;
    return true;
}

void FixedPatternLdlt::solveInPlace(Eigen::VectorXd& x) const
{
    if (!factorised_ || x.size() != size_) throw std::logic_error("FixedPatternLdlt: solve without a factorisation of its size");
    // L z = x, then D, then L^T: in the orders (and with the products) Eigen's solve uses.
    const double* l = value_.data();
    const int* rows = row_.data();
    for (int j = 0; j < size_; ++j) {
        const double xj = x[j];
        if (xj == 0.0) continue;
        for (int p = columnStart_[static_cast<size_t>(j)]; p < columnStart_[static_cast<size_t>(j) + 1]; ++p)
            x[rows[p]] -= xj * l[p];
    }
    for (int i = 0; i < size_; ++i) x[i] = inversePivots_[i] * x[i];
    for (int i = size_ - 1; i >= 0; --i) {
        double xi = x[i];
        for (int p = columnStart_[static_cast<size_t>(i)]; p < columnStart_[static_cast<size_t>(i) + 1]; ++p)
            xi -= l[p] * x[rows[p]];
        x[i] = xi;
    }
}

Eigen::SparseMatrix<double> FixedPatternLdlt::lowerFactor() const
{
    std::vector<Eigen::Triplet<double>> t;
    t.reserve(value_.size());
    for (int j = 0; j < size_; ++j)
        for (int p = columnStart_[static_cast<size_t>(j)]; p < columnStart_[static_cast<size_t>(j) + 1]; ++p)
            t.emplace_back(row_[static_cast<size_t>(p)], j, value_[static_cast<size_t>(p)]);
    Eigen::SparseMatrix<double> m(size_, size_);
    m.setFromTriplets(t.begin(), t.end());
    return m;
}

}  // namespace variplan
