// An algebraic multigrid V-cycle as CG's preconditioner for the elastic
// stiffness (hypre's BoomerAMG, nodal: the three displacement components of a
// node coarsen together). Jacobi's CG needs iterations that grow with the mesh
// (224 at 1M tets); a V-cycle keeps them about constant, at the price of a
// setup. Where it pays, measured: PseudoElasticOptions::MultigridAbove.
#pragma once

#include <Eigen/SparseCore>

#include <memory>

namespace localremesh
{
class AlgebraicMultigrid
{
public:
  using Matrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

  AlgebraicMultigrid();
  ~AlgebraicMultigrid();
  AlgebraicMultigrid(const AlgebraicMultigrid&) = delete;
  AlgebraicMultigrid& operator=(const AlgebraicMultigrid&) = delete;

  /// Builds the hierarchy of a symmetric positive definite matrix whose
  /// unknowns are node-interleaved (x0 y0 z0 x1 ...). Starts MPI (one process)
  /// if the program has not: hypre needs a communicator.
  void compute(const Matrix& A);
  Eigen::ComputationInfo info() const;
  /// One V-cycle from zero on r: z ~ A^-1 r (symmetric, as CG needs).
  Eigen::VectorXd solve(const Eigen::VectorXd& r) const;

private:
  struct Hypre;
  std::unique_ptr<Hypre> State;
};
} // namespace localremesh
