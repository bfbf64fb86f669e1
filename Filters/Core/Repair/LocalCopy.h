// A repair tried together with the reconnection of its neighbourhood, on a
// copy: the tets around the cavity become a small mesh of their own (its
// boundary locked), the repair and a reconnection sweep are made there, and the
// result is kept, as one local edit of the real mesh, only when together they
// raise the minimum quality of the tets they replace (§2.3's rule, applied to
// the repair and the flips that follow it, §3.1).
#pragma once

#include "Reconnect/Reconnection.h"
#include "Repair/RepairCheck.h"

#include <vector>

namespace localremesh
{
struct LocalResult
{
  bool Improved = false;
  double OldQuality = 0, NewQuality = 0; ///< minimum objective of the replaced / the new tets
  std::vector<Index> Removed;           ///< slots of the real mesh
  std::vector<Tet> Added;               ///< node ids of the real mesh; kNewNode for the plan's new node
  std::vector<Index> Parents;           ///< for each added tet, the removed slot containing its centroid
  bool ReshapesBoundary = false;        ///< the sweep flipped a planar boundary patch (RepairPlan's)
};

/// How far the reconnection of a try reaches.
enum class CopyReach
{
  /// The tets at the cavity's nodes, swept by the caller's options (Remove
  /// Degenerate Tets: the larger minimum angle on the 1M-tet sheared cube, the
  /// smaller on the stretched 110k one: bench/RESULTS-remove.md run N).
  Neighbourhood,
  /// The tets at the nodes of the new tets to lift, swept only from those and
  /// only up to the minimum to beat (the size control's many tries).
  TetsToLift
};

/// `outcome` is EvaluateRepair's for `plan` (its tets fit and are positive).
LocalResult RepairWithReconnection(const TetMesh& mesh, const RepairPlan& plan, const RepairOutcome& outcome,
  const std::vector<std::int64_t>& region, Objective objective, const ReconnectionOptions& reconnection,
  CopyReach reach);
} // namespace localremesh
