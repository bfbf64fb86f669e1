// The repairs beyond the paper for a flat tet whose own repairs all fail:
// collapses along any free edge, splits at the best point, node moves.
#pragma once

#include "Base/ParallelFor.h"
#include "Mesh/MeshLocks.h"
#include "Quality/QualityObjective.h"
#include "Repair/CavityMemory.h"
#include "Repair/RepairPlan.h"

#include <vector>

namespace localremesh
{
/// The last resort for a flat tet whose own repairs all fail: every edge
/// collapse of one of its unlocked nodes toward a node it shares an edge with,
/// which stays (the operation of Figs. 5 and 8 along any such edge; Kind TypeIII).
std::vector<RepairPlan> CollapsePlans(const TetMesh& mesh, Index t, const LockedFaceSet& locked);

/// Puts the plan's centre (a new node, or one that moves) where the smallest
/// objective of the tets joining it to the cavity's boundary is largest
/// (BestPosition, from plan.Position), with its point data from the tet of the
/// cavity that contains it (PointSource InTet); false when no valid position
/// was found (the plan then as it was, but Position).
bool PlaceCentre(const TetMesh& mesh, RepairPlan& plan, Objective objective);

/// Places the centres of plans (PlaceCentre), in parallel, each placement
/// remembered in `memory` while its cavity is unchanged by `stamps` (both
/// optional: nothing remembered).
class CentrePlacer
{
public:
  explicit CentrePlacer(Objective objective, ParallelForFunction parallelFor = {},
    CavityMemory<Placement>* memory = nullptr, const EditStamps* stamps = nullptr);
  /// Places each plan's centre; which were placed (the others as they were, but Position).
  std::vector<char> Place(const TetMesh& mesh, std::vector<RepairPlan>& plans);

private:
  Objective Quality;
  ParallelForFunction ParallelFor;
  CavityMemory<Placement>* Memory;
  const EditStamps* Stamps;
};

/// The last resorts after the collapses, for a flat tet whose free node is held
/// by locked faces around it (every collapse would remove one).
/// Splits: each edge of the tet not on a locked face gets a new node, joined to
/// the faces around the edge, at the point that maximises their minimum
/// objective (NodePlacement.h; from the edge's midpoint).
std::vector<RepairPlan> SplitPlans(const TetMesh& mesh, Index t, const LockedFaceSet& locked, CentrePlacer& placer);
/// Moves: each free node of the tet goes part of the way along one of its edges
/// (kRelocationSteps), or to the point that maximises the minimum `objective` of
/// its tets, its connectivity kept (Kind Relocation). The steps are kept beside
/// the best point because the repair also must not leave more degenerate tets:
/// on the sheared §3.2 cube the best point alone left 3 with an interior node,
/// with the steps none; steps of 0.05 left as many as these, at twice the cost.
/// `alongEdges` false: the best point alone (for a tet that is not degenerate,
/// where there is no degenerate tet to avoid).
inline constexpr double kRelocationSteps[] = { 0.1, 0.2, 0.3, 0.4, 0.5 };
std::vector<RepairPlan> RelocationPlans(
  const TetMesh& mesh, Index t, const LockedFaceSet& locked, CentrePlacer& placer, bool alongEdges = true);

} // namespace localremesh
