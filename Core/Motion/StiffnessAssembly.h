// The linear system of the pseudo-elastic motion (§2.4): the stiffness of
// P1 linear elasticity with lambda = 0 over the free nodes, the prescribed
// nodes' displacements moved to the right side.
#pragma once

#include "Motion/CompactStiffness.h"
#include "Motion/NodeGraph.h"
#include "Motion/PseudoElastic.h"

#include <Eigen/SparseCore>

#include <string>
#include <vector>

namespace localremesh
{
// Symmetric, so its compressed rows are also its compressed columns: the one
// layout serves CG and SimplicialLDLT (which wants column-major).
using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

struct StiffnessSystem
{
  SparseMatrix A;           ///< only for the direct solve and the preconditioners that factor it
  CompactStiffness Compact; ///< only for CG: its operator
  std::vector<double> Diagonal;  ///< A's (Jacobi, and the check for nodes without stiffness)
  Eigen::VectorXd b;
  std::vector<Index> FreeNodes; ///< node of free index k
  Index FlatTets = 0;           ///< zero-volume tets left out
  std::string Error;
};

/// What the stiffness is assembled from: the mesh, its node graph, the
/// displacement (the prescribed nodes' values), the options, and the context
/// (its ParallelFor).
struct ElasticProblem
{
  const TetMesh& Mesh;
  const NodeGraph& Graph;
  const std::vector<Vec3>& Displacement;
  const PseudoElasticOptions& Options;
  const StageContext& Context;
};

/// Which forms of the operator to store: A itself, and/or CG's compact one.
struct StiffnessStorage
{
  bool Matrix = false;
  bool Compact = false;
};

/// The free nodes (not prescribed, with a tet), in the order of the unknowns
/// (Motion/NodeOrdering.h).
std::vector<Index> FindFreeNodes(const NodeGraph& graph, const std::vector<char>& prescribed);

/// The system of `freeNodes`, into the forms `storage` names. Error set (and
/// the system unusable) for a node without stiffness or a system too large for
/// 32-bit indices.
StiffnessSystem AssembleStiffness(const ElasticProblem& problem, std::vector<Index> freeNodes, StiffnessStorage storage);
} // namespace localremesh
