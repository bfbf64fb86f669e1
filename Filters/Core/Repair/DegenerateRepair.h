// The type-specific repairs of flat tets (§2.3, Figs. 6-8), each planned as one
// cavity edit (CavityStar), checked on the plan before the mesh is touched, and
// made only when the cavity's minimum quality rises (the paper's rule: a
// removal that lowers quality is not made).
#pragma once

#include "Base/ParallelFor.h"
#include "Mesh/MeshLocks.h"
#include "Mesh/PointSource.h"
#include "Quality/DegenerateClassification.h"
#include "Quality/QualityObjective.h"
#include "Quality/TetQuality.h"
#include "Repair/CavityStar.h"

#include <array>
#include <cstdint>
#include <limits>
#include <vector>

namespace localremesh
{
/// Which repair; the values are the Type I-IV of the classification.
enum class RepairKind : int
{
  None = 0,
  TypeI = 1,   ///< split both crossing diagonals, collapse the edge between the new nodes
  TypeII = 2,  ///< split the edge of the smallest NE, collapse the new node with the node opposite
  TypeIII = 3, ///< collapse the shortest apex edge toward the basal node
  TypeIV = 4,  ///< collapse the shortest edge, the node left at its midpoint
  Relocation = 5, ///< beyond the paper: a free node of the tet moves, its connectivity kept
  Insertion = 6,  ///< beyond the paper: an edge of the tet split at the best point near it
  Reconnected = 7, ///< not a repair: tets made by a reconnection pass (RepairType's value)
  SplitLong = 8,     ///< size control (Local Remesh): a long edge split at its midpoint (Fig. 4)
  CollapseShort = 9, ///< size control: a short edge collapsed toward its kept end (Fig. 5)
  Refilled = 10      ///< beyond the paper: a tangled cavity refilled from a new node (Untangling.h)
};

/// Counts by the repair made: None, Type I-IV's own, Relocation, Insertion
/// (Remove Degenerate Tets' RepairsMade; index: RepairKind).
using RepairCounts = std::array<std::int64_t, int(RepairKind::Insertion) + 1>;

/// Where Type I breaks the diagonals: their midpoints (the paper's finding) or
/// their closest points. Either way the node it leaves lies on one diagonal.
enum class BreakPoint : int
{
  Midpoint = 0,
  Nearest = 1
};

/// Node id that stands for the node a plan creates.
constexpr Index kNewNode = std::numeric_limits<Index>::max();

struct RepairPlan
{
  RepairKind Kind = RepairKind::None;
  std::vector<Index> Cavity; ///< sorted tet slots
  Index Centre = kNewNode;   ///< the node joined to the cavity's boundary
  bool Moves = false;        ///< the centre is a new node or an existing one that moves
  Vec3 Position = { 0, 0, 0 }; ///< of the centre afterwards
  PointSource Source; ///< of a new or moved centre's point data
  std::vector<Index> Deleted; ///< nodes the repair removes
  /// The edit retriangulates a planar boundary patch (its reconnection on a
  /// copy flipped one: ReconnectionOptions::PlanarBoundary, LocalCopy.h).
  bool ReshapesBoundary = false;
};

/// The paper's building blocks (§2.2, Figs. 4 and 5), as plans of `kind`.
/// Edge split: a new node at the midpoint of (a, b), joined to the faces of the
/// tets around the edge (seed: a live tet with both); false when those tets do
/// not close around the edge (an edge on the mesh boundary).
bool PlanEdgeSplit(const TetMesh& mesh, RepairKind kind, Index a, Index b, Index seed, RepairPlan& plan);
/// Edge collapse: node `remove` merges into `keep`, which stays where it is
/// (toMidpoint: which moves to the edge's midpoint).
RepairPlan PlanEdgeCollapse(const TetMesh& mesh, RepairKind kind, Index keep, Index remove, bool toMidpoint);

/// The plans of `kind` for tet t (q: its quality): two for Type I (the node
/// ends on either diagonal), one otherwise; none where the kind does not apply
/// (Type I without crossing diagonals), where a node it would move or delete is
/// locked, or where it would split an edge of a locked face.
std::vector<RepairPlan> PlanRepairs(const TetMesh& mesh, Index t, const TetQuality& q,
  RepairKind kind, BreakPoint breakPoint, const LockedFaceSet& locked);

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

/// The last resorts after the collapses, for a flat tet whose free node is held
/// by locked faces around it (every collapse would remove one).
/// Splits: each edge of the tet not on a locked face gets a new node, joined to
/// the faces around the edge, at the point that maximises their minimum
/// `objective` (NodePlacement.h; from the edge's midpoint); the edges' searches
/// through `parallelFor` (optional; the same plans either way).
std::vector<RepairPlan> SplitPlans(const TetMesh& mesh, Index t, const LockedFaceSet& locked, Objective objective,
  const ParallelForFunction& parallelFor = {});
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
  const TetMesh& mesh, Index t, const LockedFaceSet& locked, Objective objective, bool alongEdges = true);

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

struct RepairOutcome
{
  RepairRefusal Refusal = RepairRefusal::None;
  double OldQuality = 0, NewQuality = 0; ///< minimum objective over the cavity, before and after
  std::vector<Tet> NewTets;   ///< kNewNode for the node a plan creates
  std::vector<Index> Parents; ///< the cavity tet each new tet inherits its data from
};

/// Checks a plan on the unchanged mesh: regions, locked faces, exact
/// orientation of every new tet, fit, and quality (objective; the minimum must
/// rise by more than minimumImprovement).
RepairOutcome EvaluateRepair(const TetMesh& mesh, const RepairPlan& plan, const LockedFaceSet& locked,
  const std::vector<std::int64_t>& region, Objective objective, double minimumImprovement = 0.0);

/// What each repair would give tet t (the experiment of §3.2, Table 2): the
/// minimum quality over the union U of the cavities of all the plans, before,
/// and after each kind's best plan that fits (its new tets, the rest of U as it
/// is; lower than before when the repair lowers quality); NaN where a kind has
/// no plan that fits (none applies, locked, inverted, not conforming).
struct RepairComparison
{
  double Before = 0.0;
  std::array<double, TypeIV + 1> After{}; ///< index: the DegenerateType repaired (Type I-IV)
};
RepairComparison CompareRepairs(const TetMesh& mesh, Index t, const TetQuality& q, const LockedFaceSet& locked,
  const std::vector<std::int64_t>& region, Objective objective, BreakPoint breakPoint);

/// Makes a checked plan: removes `cavity` (the plan's, or a larger one when
/// more was changed with it), adds `tets` (kNewNode for the plan's new node) and
/// moves or creates the centre. Returns the new tets' slots, or nothing (the mesh
/// as it was, but for an unused new node) when the mesh refuses the edit.
/// `centre` gets the centre's id (the new node's, when it makes one).
std::vector<Index> ApplyRepair(TetMesh& mesh, const RepairPlan& plan, const std::vector<Index>& cavity,
  const std::vector<Tet>& tets, Index& centre);

/// ApplyRepair, and the per-slot arrays of the new tets: `origin` (the input
/// tet a slot inherits cell data from) from `parents` (a cavity slot per new
/// tet), `region` (when not empty) the cavity's, `repair` the plan's Kind.
std::vector<Index> ApplyTrackedRepair(TetMesh& mesh, const RepairPlan& plan, const std::vector<Index>& cavity,
  const std::vector<Tet>& tets, const std::vector<Index>& parents, std::vector<std::int64_t>& region,
  std::vector<Index>& origin, std::vector<std::uint8_t>& repair, Index& centre);

/// What new tets inherit from the slots they replace (read before the edit
/// frees those slots): each its parent's `origin`, and the cavity's `region`
/// (one region: the edits never join two). Pass() writes them, and the
/// repair's kind, for the new slots (slot i from parents[i]).
class SlotInheritance
{
public:
  SlotInheritance(const std::vector<Index>& parents, const std::vector<std::int64_t>& region,
    const std::vector<Index>& origin);
  void Pass(const TetMesh& mesh, const std::vector<Index>& slots, RepairKind kind,
    std::vector<std::int64_t>& region, std::vector<Index>& origin, std::vector<std::uint8_t>& repair) const;

private:
  std::int64_t Region;
  std::vector<Index> Origin;
};

/// How many of `tets` are degenerate (Type I-IV) by `thresholds`; with a plan
/// whose centre moves, at the centre's planned position (for new tets, kNewNode
/// being the plan's centre).
int CountDegenerate(const TetMesh& mesh, const std::vector<Tet>& tets, const RepairPlan* plan,
  const ClassificationThresholds& thresholds);
/// The same for live tet slots as they are.
int CountDegenerate(const TetMesh& mesh, const std::vector<Index>& slots, const ClassificationThresholds& thresholds);
} // namespace localremesh
