// Beyond the paper: a tet the motion turned inside out (inverted or flat) that
// no flip untangles is untangled by moving free nodes, cheapest first (the
// removal pass calls these after the reconnection, before the type repairs):
//   1. one free node of the tet moved into the kernel of its star (the points
//      where every tet around it is positive, StarKernel.h), to the point of
//      the kernel where the least quality of its tets is highest;
//   2. where no single node can, the free nodes of the tangled region and of
//      its ring moved in turn, each to the deepest point of its own star
//      (Freitag & Plassmann's untangling sweep: every move raises the least
//      distance of its star's tets to their planes), then placed for quality;
//   3. where moves cannot, the tets around the region's free nodes removed
//      and the cavity refilled from one new node in the kernel of its boundary.
// Locked nodes never move and are never deleted; 1 and 2 keep the tets'
// connectivity.
#pragma once

#include "Mesh/MeshLocks.h"
#include "Mesh/TrackedMesh.h"
#include "Repair/RepairCheck.h"

#include <vector>

namespace localremesh
{
/// One plan per free node of tet t whose star has a kernel: the node moved to
/// the point of the kernel that maximises its tets' least `objective`, searched
/// from the kernel's deepest point (Kind Relocation, its Source the tet the new
/// position was in; EvaluateRepair checks it).
std::vector<RepairPlan> UntanglePlans(const TetMesh& mesh, Index t, const LockedFaceSet& locked, Objective objective);

/// Several free nodes moved together, and the tets they change.
struct NodeMoves
{
  std::vector<Index> Nodes;
  std::vector<Vec3> Positions;
  std::vector<PointSource> Sources; ///< each node's point data, from the mesh before the moves
  std::vector<Index> Cavity;        ///< sorted: every live tet with a moved node
  std::vector<Index> Region;        ///< the inverted tets gathered (also when no moves are planned)
  int InvertedBefore = 0, InvertedAfter = 0; ///< tets of the cavity not positive (exact test)
};

/// Step 2 for tet t: the region is the inverted tets reached from t through
/// shared free nodes (at most kMostTangledTets); its free nodes are swept
/// first (at most kUntangleSweeps times, until the region is untangled or a
/// sweep gains nothing), then, if tets are still inverted, with the free nodes
/// sharing an edge with them (within a budget of nodes and programmes). False when the moves would not leave fewer tets
/// inverted or flat in the cavity than before, or would invert one that is not.
bool PlanClusterUntangle(const TetMesh& mesh, Index t, const LockedFaceSet& locked, Objective objective,
  NodeMoves& moves);

/// Step 3 for tet t: the tets around the free nodes of its tangled region (and
/// then with the free nodes around them too) as one cavity, refilled by a new
/// node joined to the cavity's boundary at the point of its kernel where the
/// least `objective` is highest; the nodes inside the cavity are deleted (Kind
/// Refilled; EvaluateRepair checks it). None where a locked face or node lies
/// inside the cavity, or its boundary has no kernel.
std::vector<RepairPlan> RefillPlans(const TetMesh& mesh, Index t, const LockedFaceSet& locked, Objective objective);

/// Makes the moves: the cavity's tets replaced by themselves (new slots, as
/// every edit gives, so caches and per-slot arrays learn of them; of kind
/// Relocation) and the nodes moved, their events logged. Returns the new
/// slots, slot i with the nodes of moves.Cavity[i].
std::vector<Index> ApplyNodeMoves(TrackedMesh& mesh, const NodeMoves& moves);
} // namespace localremesh
