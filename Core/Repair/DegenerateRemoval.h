// The degenerate-removal stage (§2.3, §3.2): passes that classify every tet
// (Type I-IV), repair each degenerate one by the repair of its type, or by
// another when that fails, and reconnect between passes, until none is left
// or a pass changes nothing. Locked faces and their nodes never change.
#pragma once

#include "Mesh/MeshLocks.h"
#include "Quality/DegenerateClassification.h"
#include "Reconnect/Reconnection.h"
#include "Mesh/TrackedMesh.h"
#include "Repair/RepairCheck.h"
#include "Repair/SurfaceBound.h"

#include <array>
#include <functional>
#include <vector>

namespace localremesh
{
struct DegenerateRemovalOptions
{
  ClassificationThresholds Thresholds;
  Objective Quality = Objective::EAS; ///< what "the cavity's minimum quality rises" measures
  BreakPoint TypeIBreakPoint = BreakPoint::Midpoint;
  /// Try every applicable repair and make the best (the Table 2 experiment),
  /// instead of the type's own, then the others in turn until one is made.
  bool TryAllRepairs = false;
  int MaxPasses = 10;
  /// Beyond the paper, 0 (off) by default: tets that are not degenerate but
  /// whose EAS is below this are polished in the same passes, after the
  /// degenerate ones, by the repairs that need no type and make no node (a
  /// collapse of a free node, or a free node moved to its best point; alone, not with the
  /// neighbourhood reconnected), each made only when the minimum quality of
  /// the tets it replaces rises by 0.01 at least and no more degenerate tets
  /// are left. (New nodes at an edge's best point polished too, but grew a
  /// jittered block by 60%.)
  /// The paper's loop never looks at such a tet again once no flip lifts it,
  /// and on the moving sphere the worst angle of a step is one of them.
  double PolishBelow = 0.0;
  /// Beyond the paper, off by default: the reconnections (between passes and
  /// with each repair) may also flip edges of planar boundary patches
  /// (ReconnectionOptions::PlanarBoundary, all boundary faces but those of
  /// non-tet cells), and the last resorts split their edges (BoundarySplit.h),
  /// for the tets that the locked triangulation holds.
  bool FlipPlanarBoundary = false;
  bool ReconnectBetweenPasses = true; ///< around each pass's repairs (ReconnectionOptions::LookAt)
  /// When no repair of a tet raises its cavity's minimum quality, try those
  /// that fit together with the reconnection of their neighbourhood (on a copy,
  /// LocalCopy.h), and make the best that raises the minimum so.
  bool ReconnectEachRepair = true;
  /// Before the first pass, reconnect around the inverted and flat tets (when
  /// ReconnectBetweenPasses): flips untangle without moving a node; with
  /// FlipPlanarBoundary around the degenerate ones too. Off where the caller
  /// has just reconnected the mesh (Local Remesh).
  bool FlipTangledFirst = true;
  /// For the passes between.
  ReconnectionOptions Reconnection;
  /// The locked faces, when the caller has them already (Local Remesh's
  /// driver); otherwise computed from the region and non-tet faces.
  LockedFaceSet* Locked = nullptr;
  /// Measure the mesh's minimum objective before and after (MinBefore,
  /// MinAfter: two passes over every tet; Local Remesh's driver has its own).
  bool MeasureMinimum = true;
};

/// Why an inverted or flat tet is left (Untangling.h).
enum class TangledReason : int
{
  AllNodesLocked = 0, ///< no node of it may move
  NoMoveFound = 1     ///< no flip, and no move of its free nodes, untangles it
};
using TangledCounts = std::array<std::int64_t, int(TangledReason::NoMoveFound) + 1>;

struct DegenerateRemovalReport
{
  /// Index: Type I-IV (1-4; 0 unused). Found: in the first pass.
  TypeCounts Found{}, Repaired{};
  /// Left at the end, by type, and why the last try failed (RepairRefusal).
  TypeCounts Left{};
  RefusalCounts LeftBecause{};
  std::vector<BoundedTet> BoundedLeft; ///< those left for RepairRefusal::BoundedBySurface
  RepairCounts RepairsMade{}; ///< by the repair used (EditKind)
  std::int64_t Untangled = 0; ///< inverted or flat tets untangled by moving nodes or refilling (Untangling.h)
  std::int64_t Polished = 0;  ///< tets below PolishBelow, not degenerate, lifted by a repair
  TangledCounts TangledLeft{}; ///< inverted or flat tets left, by TangledReason
  std::int64_t Reconnections = 0; ///< changes made by the reconnection passes
  int Passes = 0;
  bool Aborted = false;
  double MinBefore = 0, MinAfter = 0; ///< objective over the mesh (when MeasureMinimum)
  std::int64_t InvertedBefore = 0, InvertedAfter = 0; ///< tets not positive (when MeasureMinimum)
};

/// Removes the degenerate tets of `mesh` (§2.3); every new tet gets its
/// companions (TrackedMesh: origin, region, Kind the EditKind that made it,
/// Reconnected for a reconnection pass), and every node created, moved or
/// deleted is logged in its Events and Deleted.
/// The context: its ParallelFor for every pass over all tets, its Scores (when
/// for this mesh and thresholds) for the types of the tets, its SweepMemory
/// for the reconnection passes (not their progress).
DegenerateRemovalReport RemoveDegenerateTets(
  TrackedMesh& mesh, const DegenerateRemovalOptions& options, const StageContext& context = {});

/// Whether the mesh has a degenerate tet (Type I-IV) by the options'
/// thresholds, an inverted or flat one, or one to polish (PolishBelow). Without one removal has nothing to
/// do (no locks, no passes), and `report` is what RemoveDegenerateTets would give.
bool HasTetsToRepair(const TetMesh& mesh, const DegenerateRemovalOptions& options, const StageContext& context,
  DegenerateRemovalReport& report);
} // namespace localremesh
