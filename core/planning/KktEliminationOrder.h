#pragma once
// The order in which the interior point's sparse LDL^T eliminates the unknowns of its KKT system
// (InteriorPointKkt.h): the variables y and one multiplier per constraint row.
//
// The LDL^T does not pivot, so the order must keep every pivot away from zero; among the orders that
// do, the one with the least fill is fastest. The rules (Wachter & Biegler's condensed system, rows
// with a zero diagonal):
//  - A constraint row is eliminated after the variables it touches: its pivot is then
//    -A (W + Sigma)^-1 A^T, safely negative, where the row first would divide by the tiny -dc, and a
//    row after only some of them can meet a zero pivot (two rows through one variable: the second's
//    pivot cancels). A slack (in one row, in no Hessian entry) does not count: the row may follow it
//    or not.
//  - A variable with nothing on its diagonal (no bound, a zero Hessian diagonal at the start: the
//    last velocity, fixed only through the recursion and the target) waits for the first row that
//    holds a nonzero coefficient of it (its pivot is then -a^2 / that row's pivot > 0: the 2x2 pivot a pivoting solver
//    would choose); a row whose only variables wait so waits for them.
// Within these rules the next unknown is the one with the fewest neighbours left (minimum degree,
// ties to the lower index: deterministic), its elimination's fill added to the graph. Measured on the
// hexapod at N = 30: 1.2e6 multiply-adds a factorisation, where the stage-by-stage order (variables in
// their own order, each row right after its last variable) needed 1.9e6; AMD without the rules would
// need 2.5e5 but eliminates rows before their variables and meets zero pivots
// (docs/notebook/2026-12-24-b-elimination-order.md).

#include "planning/NlpProblem.h"

#include <vector>

namespace variplan {

/// The elimination position of each of the ny + m unknowns (variables first, then the rows'
/// multipliers). jacobian: the pattern of dc/dy; hessian: the Lagrangian Hessian's pattern over y
/// (either triangle); ownDiagonal[i]: variable i has a diagonal of its own from the start (a bound's
/// barrier term or a nonzero Hessian diagonal); jacobianNonzero[e]: entry e of the Jacobian is nonzero
/// at the start (only those give a waiting variable its diagonal).
std::vector<int> kktEliminationOrder(int ny, int m, const std::vector<JacobianEntry>& jacobian,
                                     const std::vector<JacobianEntry>& hessian, const std::vector<bool>& ownDiagonal,
                                     const std::vector<bool>& jacobianNonzero);

}  // namespace variplan
