#pragma once
// The sparse LDL^T of the interior point's KKT matrix (InteriorPointKkt.h), for a pattern that stays
// the same over a whole solve.
//
// Eigen's SimplicialLDLT (Davis' up-looking LDL) rediscovers, row by row at every factorisation, what
// only the pattern decides: each row's nonzeros in L by walking the elimination tree, where each
// entry lands, which of A's entries to scatter. On the KKT systems of the time-energy problems that
// bookkeeping costs more than the arithmetic (seed001-line N = 30: 658 unknowns, ~4400 multiply-adds
// a factorisation, ~29 us in Eigen's; docs/notebook/2026-12-25-d-fixed-pattern-ldlt.md). Here it is
// done once by analyse(), which records each row's work as flat lists; factorise() then runs only the
// arithmetic. The operations and their order are those of the up-looking algorithm, so L and D are
// bit-identical to Eigen's (the tests compare them), and so are the solves.
//
// No pivoting: the order of the unknowns is the caller's (KktEliminationOrder.h keeps the pivots away
// from zero); the inertia is read from D's signs.

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <vector>

namespace variplan {

class FixedPatternLdlt {
public:
    /// The symbolic work for `upper`'s pattern: the upper triangle of a symmetric matrix, compressed
    /// columns, in elimination order (the values are not read).
    void analyse(const Eigen::SparseMatrix<double>& upper);
    /// L D L^T = the symmetric matrix whose upper triangle `upper` is (the analysed pattern, new
    /// values; std::invalid_argument for another size or count of entries). False when a pivot is
    /// exactly zero; D and L are then incomplete and no solve runs.
    bool factorise(const Eigen::SparseMatrix<double>& upper);
    /// D, the pivots in elimination order (their signs are the matrix's inertia).
    const Eigen::VectorXd& pivots() const { return pivots_; }
    /// x := (L D L^T)^-1 x (std::logic_error without a successful factorisation of x's size).
    void solveInPlace(Eigen::VectorXd& x) const;
    /// L's strictly lower entries, column by column (rows ascending), as Eigen's matrixL() holds them.
    Eigen::SparseMatrix<double> lowerFactor() const;

private:
    /// One entry of a row's sparse triangular solve: column `column` of L, its entries of the rows
    /// before this one are [begin, end), and L(row, column) is stored at `end`.
    struct RowUpdate {
        int column, begin, end;
    };
    int size_ = 0;
    int countBelowDiagonal_ = 0;  ///< entries of the analysed matrix below its diagonal (not read)
    bool factorised_ = false;     ///< the last factorise() succeeded: the solves may run
    std::vector<int> columnStart_;   ///< where each column of L begins in row_ / value_
    std::vector<int> row_;           ///< the row of each entry of L (fixed by the pattern)
    std::vector<double> value_;      ///< the entries of L
    std::vector<int> scatterStart_;  ///< per row k, where its upper entries of A (rows <= k) begin in the two below
    std::vector<int> scatterSlot_, scatterIndex_;  ///< A's value slot and the row it adds to
    std::vector<int> updateStart_;   ///< per row k, its updates (topological order) in updates_
    std::vector<RowUpdate> updates_;
    Eigen::VectorXd pivots_, inversePivots_;
    Eigen::VectorXd work_;  ///< the dense row being solved for (zero between rows)
};

}  // namespace variplan
