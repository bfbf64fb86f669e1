// Beyond the paper: after the pseudo-elastic solve (§2.4), the free nodes next
// to the tets the motion left poor are relaxed toward the mean of their
// neighbours (a smart Laplacian; a max-min optimisation of each node, tried,
// lowered the mean quality). The motion moves every free node anyway; where it is relaxed the
// tets it degraded recover, so a long back-and-forth run keeps its quality
// instead of settling, period after period, to what the threshold-driven
// repairs leave (issue 21's drift; measured in docs/figures.md).
#pragma once

#include "Mesh/StageContext.h"
#include "Mesh/TetMesh.h"
#include "Motion/NodeGraph.h"

#include <vector>

namespace localremesh
{
struct RelaxationOptions
{
  /// A free node is relaxed when the motion lowered the EAS of a tet at it
  /// below this (0: off). 0.7 by measurement on the oscillating sphere
  /// (docs/figures.md: 0.5 kept less of the quality, 0.9 no more).
  double Below = 0.7;
  int Sweeps = 1; ///< passes over the nodes (2 and 3 measured: no better)
};

struct RelaxationReport
{
  Index Candidates = 0; ///< free nodes at a tet below the level (summed over sweeps)
  Index Moved = 0;      ///< of them, relaxed
};

/// Relaxes `position` (one per node: where the motion moved mesh.Point) of
/// the nodes not `fixed` at a tet the motion left poor, one at a time in node
/// order (the same result on any number of threads): to the mean of its
/// neighbours (`graph`) when there every tet at it is positive (exact test) and, unless
/// it was tangled, their mean EAS rises and their least EAS does not fall.
RelaxationReport RelaxPoorNodes(const TetMesh& mesh, const NodeGraph& graph, const std::vector<char>& fixed,
  std::vector<Vec3>& position, const StageRun<RelaxationOptions>& run);
} // namespace localremesh
