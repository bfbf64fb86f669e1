// The type-specific repairs of flat tets (§2.3, Figs. 6-8), as plans.
#pragma once

#include "Mesh/MeshLocks.h"
#include "Quality/TetQuality.h"
#include "Repair/RepairPlan.h"

#include <vector>

namespace localremesh
{
/// A tet slot and its quality (what its type is told by).
struct RatedTet
{
  Index Slot;
  TetQuality Quality;
};

/// The plans of `kind` for the tet: two for Type I (the node ends on either
/// diagonal), one otherwise; none where the kind does not apply (Type I
/// without crossing diagonals), where a node it would move or delete is
/// locked, or where it would split an edge of a locked face.
std::vector<RepairPlan> PlanRepairs(const TetMesh& mesh, const RatedTet& tet, EditKind kind, BreakPoint breakPoint,
  const LockedFaceSet& locked);

} // namespace localremesh
