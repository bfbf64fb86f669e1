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

/// What a try must raise (the objective of §2.3's rule, which may differ from
/// the sweep's) and how far its reconnection reaches.
struct CopyGoal
{
  Objective Quality;
  CopyReach Reach;
};

/// `outcome` is EvaluateRepair's for `plan` (its tets fit and are positive).
/// The edit of the mesh (in its ids; kNewNode for the plan's new node; each
/// new tet's parent the removed slot with its centroid; ReshapesBoundary when
/// the sweep flipped a planar boundary patch), or an empty one when the try
/// does not raise the minimum objective of the tets it replaces.
CavityEdit RepairWithReconnection(const TrackedMesh& mesh, const RepairPlan& plan, const RepairOutcome& outcome,
  const ReconnectionOptions& reconnection, CopyGoal goal);
} // namespace localremesh
