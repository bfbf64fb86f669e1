// The check of a planned repair on the unchanged mesh (the paper's rule: a
// removal that lowers quality is not made), before the mesh is touched.
#pragma once

#include "Mesh/MeshLocks.h"
#include "Mesh/TrackedMesh.h"
#include "Quality/DegenerateClassification.h"
#include "Quality/QualityObjective.h"
#include "Repair/RepairPlan.h"

#include <array>
#include <cstdint>
#include <vector>

namespace localremesh
{
/// Why a plan is not made, in the order of the checks (a larger value got further).
enum class RepairRefusal : int
{
  None = 0,
  NotApplicable = 1, ///< no plan (see PlanRepairs)
  Locked = 2,        ///< it would remove a locked face, or join two regions
  NotConforming = 3, ///< the new tets would not fit the mesh around them
  Inverted = 4,      ///< a new tet would not be positively oriented (exact test)
  LowersQuality = 5, ///< the cavity's minimum quality would not rise
  /// Not a plan's: the locked surface keeps a degenerate tet where the tet is
  /// (SurfaceBound.h), so no repair beyond the cheap ones is tried.
  BoundedBySurface = 6
};

/// Counts of degenerate tets by type (index 1-4: Type I-IV; 0 unused), and
/// those by type and by why their last repair failed (RepairRefusal).
using TypeCounts = std::array<std::int64_t, int(TypeIV) + 1>;
using RefusalCounts = std::array<std::array<std::int64_t, int(RepairRefusal::BoundedBySurface) + 1>, int(TypeIV) + 1>;

/// A plan checked: its edit (Removed: the plan's cavity; Added: kNewNode for
/// the node it creates), and why it is refused (None: it may be made).
struct RepairOutcome : CavityEdit
{
  RepairRefusal Refusal = RepairRefusal::None;
};

/// Checks a plan on the unchanged mesh: regions, locked faces, exact
/// orientation of every new tet, fit, and quality (objective; the minimum must
/// rise by more than minimumImprovement).
RepairOutcome EvaluateRepair(const TrackedMesh& mesh, const RepairPlan& plan, const LockedFaceSet& locked,
  Objective objective, double minimumImprovement = 0.0);

/// How many of `tets` are degenerate (Type I-IV) by `thresholds`; with a plan
/// whose centre moves, at the centre's planned position (for new tets, kNewNode
/// being the plan's centre).
int CountDegenerate(const TetMesh& mesh, const std::vector<Tet>& tets, const RepairPlan* plan,
  const ClassificationThresholds& thresholds);
/// The same for live tet slots as they are.
int CountDegenerate(const TetMesh& mesh, const std::vector<Index>& slots, const ClassificationThresholds& thresholds);
} // namespace localremesh
