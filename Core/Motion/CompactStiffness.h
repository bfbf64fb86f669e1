// CG's product with the elastic stiffness in about 40% of the compressed
// double matrix's memory traffic, which is what the product is bound by (the
// 1M-tet duct: 20M entries, 240 MB with Eigen's indices). Per free node k it
// holds the sum of its blocks S_k = sum_j A_kj in double and its off-diagonal
// 3x3 blocks in single precision, one column list for the three rows, and
// applies
//     y_k = S_k x_k + sum_(j != k) F_kj (x_j - x_k).
// Written so, rounding F errs by 6e-8 of A_kj (x_j - x_k), which is of the
// size of the product itself; rounding A_kj x_j instead would err by 6e-8 of
// A_kj x_j, which the cancellation in a row (S_k = 0 away from the prescribed
// nodes: a translation has no stiffness) makes large against y for the smooth
// x of a mesh motion.
#pragma once

#include "Base/ParallelFor.h"

#include <cstdint>
#include <vector>

namespace localremesh
{
struct CompactStiffness
{
  std::vector<std::int64_t> Start; ///< per node (and one past): its first off-diagonal block
  std::vector<int> Columns;        ///< per off-diagonal block: 3 x the free index of its node
  std::vector<float> Blocks;       ///< 9 per off-diagonal block, row-major
  std::vector<double> Sums;        ///< 9 per node: S_k, row-major
  std::vector<double> Diagonal;    ///< 3 per node: A's own diagonal (Jacobi)

  std::int64_t Rows() const { return 3 * (static_cast<std::int64_t>(this->Start.size()) - 1); }
  /// y = A x, node by node, in parallel from `parallelMinimum` nodes (each
  /// row's sum in the order of its entries: the same on any number of threads).
  void Multiply(const double* x, double* y, const ParallelForFunction& parallelFor, std::int64_t parallelMinimum) const;
};
} // namespace localremesh
