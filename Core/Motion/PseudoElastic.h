// The pseudo-elastic mesh motion of §2.4: the displacement of the free nodes
// is the solution of P1 linear elasticity with Poisson's ratio 0 (lambda = 0),
// the prescribed nodes' displacements as Dirichlet conditions. (The paper
// calls its solid model hyper-elastic; linear is what is implemented here.)
#pragma once

#include "Mesh/StageContext.h"
#include "Mesh/TetMesh.h"
#include "Motion/NodeGraph.h"

#include <string>
#include <vector>

namespace localremesh
{
enum class ElasticSolver : int
{
  Automatic = 0,         ///< Direct below DirectBelow free nodes, else CG
  ConjugateGradient = 1, ///< preconditioned CG (Eigen)
  Direct = 2,            ///< sparse LDL^T (Eigen's SimplicialLDLT)
};

enum class CGPreconditioner : int
{
  IncompleteCholesky = 0, ///< Eigen's IncompleteCholesky (AMD ordering)
  Diagonal = 1,           ///< Jacobi
  Multigrid = 2,          ///< one BoomerAMG V-cycle (Motion/AlgebraicMultigrid.h)
  Automatic = 3,          ///< Multigrid above MultigridAbove free nodes, else Diagonal
};

struct PseudoElasticOptions
{
  ElasticSolver Solver = ElasticSolver::Automatic;
  /// Automatic picks Direct for fewer free nodes than this. The direct solve
  /// was never faster than Jacobi CG (Eigen's simplicial LDL^T fills in badly
  /// in 3D), so it is used only where both take under a millisecond and its
  /// answer is exact. Figures: TestPseudoElastic's DISABLED_SolverTimings, in
  /// docs/user-guide.md (Pseudo-Elastic Deform).
  Index DirectBelow = 100;
  /// Jacobi's fewer operations per iteration win over IC's fewer iterations at
  /// every size measured. Multigrid's V-cycle keeps its iterations at 13-14
  /// where Jacobi's grow with the mesh (306 at 166k free nodes, 433 at 493k,
  /// 1e-8), but hypre's cycle runs on one thread where Jacobi's CG runs on
  /// all, and its set-up and hierarchy cost time and memory (400 MB at 1M
  /// tets): on 2 cores Jacobi wins at 166k free nodes (6.7 s against 8.9 s)
  /// and the two about tie at 493k (25.8 s against 26.0-31.3 s). Figures:
  /// TestPseudoElastic's DISABLED_SolverTimings, in docs/user-guide.md.
  CGPreconditioner Preconditioner = CGPreconditioner::Automatic;
  Index MultigridAbove = 500000;
  /// CG: relative residual |b - Ax| / |b|. 1e-6 by measurement on the duct
  /// (140k and 1M tets): every node within 1e-5 of its edge length of the
  /// 1e-10 solution (1e-8: 3e-8), 30% fewer iterations than 1e-8, the same
  /// quality to 5 digits; at 1e-4 nodes were off by 0.2 edge lengths.
  double Tolerance = 1e-6;
  int MaxIterations = 10000;
  /// CG starts from the free nodes' given displacements (else from 0).
  bool WarmStart = false;
  /// Each element's stiffness times (V_mean / |V|)^chi: small elements stiffer
  /// (V_mean / |V| capped at 1e8; flat tets have no stiffness at all).
  double StiffeningExponent = 0.0;
  /// CG reports progress and checks for abort every this many iterations.
  int ChunkIterations = 10;
};

struct PseudoElasticReport
{
  bool Converged = false;
  bool Aborted = false;
  std::string Error;           ///< why not converged, for the user
  ElasticSolver Used = ElasticSolver::Automatic; ///< Automatic: nothing to solve
  CGPreconditioner Preconditioner = CGPreconditioner::Automatic; ///< CG's (Automatic: no CG)
  int Iterations = 0;          ///< CG iterations (0 for Direct)
  double Residual = 0.0;       ///< true relative residual |b - Ax| / |b| of the result
  Index FreeNodes = 0;
  Index FlatTets = 0;          ///< zero-volume tets left out of the stiffness
  /// Wall-clock seconds: the stiffness, the preconditioner's (or the
  /// factorisation's) set-up, and the iterations (or the direct solve).
  double AssemblySeconds = 0.0, SetupSeconds = 0.0, SolveSeconds = 0.0;
};

/// Solves for the displacement of every node that is not `prescribed` and has
/// a tet (`graph`: the mesh's node graph); `displacement` holds the prescribed
/// values (and, with WarmStart, the start of the others) and gets the
/// solution. The nodes without a tet keep their values. On failure
/// `displacement` may hold a partial result. The context's ParallelFor runs
/// the assembly and CG's loops, its Progress reports the solve.
PseudoElasticReport SolvePseudoElastic(const TetMesh& mesh, const NodeGraph& graph, const std::vector<char>& prescribed,
  std::vector<Vec3>& displacement, const StageRun<PseudoElasticOptions>& run);
} // namespace localremesh
