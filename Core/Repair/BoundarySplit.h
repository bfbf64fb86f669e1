// Beyond the paper (issue 24, with FlipPlanarBoundary): an edge of a planar
// boundary patch split at its midpoint, together with its two boundary faces.
// Where a tet is flat against a wall whose triangles are themselves poor (a
// cube squashed hard, a wall one tet thick), no repair inside can lift it; a
// new node on the wall can, and the wall covers exactly the same surface: the
// two faces lie exactly in one plane, may be retriangulated
// (ReconnectionOptions::PlanarBoundary: no non-tet cell on them), and the
// midpoint lies exactly on the edge (exact predicates; in floating point that
// holds on axis-aligned walls, among others). The new node stays on the
// boundary: the caller locks it.
#pragma once

#include "Mesh/MeshLocks.h"
#include "Repair/RepairPlan.h"

#include <functional>
#include <vector>

namespace localremesh
{
/// The split of edge (a, b) = `ends` (seed: a live tet with both) as a plan
/// (Kind Insertion, a new centre at the midpoint, BoundaryEdge set); false
/// unless its ring is open and its two boundary faces are planar as above.
bool PlanBoundarySplit(const TetMesh& mesh, std::array<Index, 2> ends, Index seed,
  const std::function<bool(const FaceKeyType&)>& planarBoundary, RepairPlan& plan);

/// The splits of tet t's edges on a planar boundary patch.
std::vector<RepairPlan> BoundarySplitPlans(
  const TetMesh& mesh, Index t, const std::function<bool(const FaceKeyType&)>& planarBoundary);
} // namespace localremesh
