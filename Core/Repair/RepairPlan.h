// A repair planned as one cavity edit (CavityStar): the cavity, the node joined
// to its boundary and where that node goes; and the paper's building blocks
// (§2.2, Figs. 4 and 5), the edge split and the edge collapse, as plans.
#pragma once

#include "Mesh/CavityEdit.h"
#include "Mesh/EditKind.h"
#include "Mesh/PointSource.h"
#include "Mesh/TetMesh.h"

#include <array>
#include <cstdint>
#include <vector>

namespace localremesh
{
/// Counts by the repair made: None, Type I-IV's own, Relocation, Insertion
/// (Remove Degenerate Tets' RepairsMade; index: EditKind).
using RepairCounts = std::array<std::int64_t, int(EditKind::Insertion) + 1>;

/// Where Type I breaks the diagonals: their midpoints (the paper's finding) or
/// their closest points. Either way the node it leaves lies on one diagonal.
enum class BreakPoint : int
{
  Midpoint = 0,
  Nearest = 1
};

struct RepairPlan
{
  EditKind Kind = EditKind::None;
  std::vector<Index> Cavity; ///< sorted tet slots
  Index Centre = kNewNode;   ///< the node joined to the cavity's boundary
  bool Moves = false;        ///< the centre is a new node or an existing one that moves
  Vec3 Position = { 0, 0, 0 }; ///< of the centre afterwards
  PointSource Source; ///< of a new or moved centre's point data
  std::vector<Index> Deleted; ///< nodes the repair removes
  /// A planar boundary split's edge (BoundarySplit.h; kNoIndex: none): the
  /// cavity is its open ring, and its two boundary faces split with it.
  std::array<Index, 2> BoundaryEdge{ kNoIndex, kNoIndex };
  bool SplitsBoundary() const { return this->BoundaryEdge[0] != kNoIndex; }
};

/// The paper's building blocks (§2.2, Figs. 4 and 5), as plans of `kind`.
/// Edge split: a new node at the midpoint of edge (a, b) = `ends`, joined to the
/// faces of the tets around it (seed: a live tet with both); false when those
/// tets do not close around the edge (an edge on the mesh boundary).
bool PlanEdgeSplit(const TetMesh& mesh, EditKind kind, std::array<Index, 2> ends, Index seed, RepairPlan& plan);
/// Edge collapse: node `remove` merges into `keep`, which stays where it is
/// (toMidpoint: which moves to the edge's midpoint).
RepairPlan PlanEdgeCollapse(const TetMesh& mesh, EditKind kind, Index keep, Index remove, bool toMidpoint);

/// Adds the tets around edge (a, b) to `cavity` (seed: a live tet with both);
/// false unless they close around it.
bool AddEdgeRing(const TetMesh& mesh, Index a, Index b, Index seed, std::vector<Index>& cavity);
/// Adds the tets around node v to `cavity`.
void AddNodeStar(const TetMesh& mesh, Index v, std::vector<Index>& cavity);
} // namespace localremesh
