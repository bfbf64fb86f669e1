// The driver of Local Remesh (§3.1 workflow, Fig. 11): reconnect the whole
// mesh, then repeat "remove degenerate tets, keep the size, reconnect where
// that changed the mesh" while anything changes. The stages share one mesh,
// one adjacency and one set of locks.
#pragma once

#include "Mesh/MeshStatistics.h"
#include "Mesh/TetScoreCache.h"
#include "Repair/DegenerateRemoval.h"
#include "Size/EdgeSizing.h"

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

namespace localremesh
{
/// Local Remesh's PolishBelow (DegenerateRemovalOptions; the Remove Degenerate
/// Tets stage keeps the paper's removal, 0): EAS 0.3, the worst angle about
/// 21 degrees where the smallest angle decides. Chosen by measurement on the
/// moving sphere against mmg3d -optim (bench/RESULTS-peers-loop.md run 3): its
/// worst angle 21.2-22.2 degrees at every step against mmg's 11.6-19.8 (14.7-21.4
/// without), for 1.0-1.3x the step's time and no more nodes moved or made.
inline constexpr double kLocalRemeshPolishBelow = 0.3;

struct LocalRemeshOptions
{
  ReconnectionOptions Reconnection;   ///< the Reconnect stage's (the first, whole-mesh sweep and the local ones)
  /// The Remove Degenerate Tets stage's, but PolishBelow
  DegenerateRemovalOptions Removal = [] {
    DegenerateRemovalOptions removal;
    removal.PolishBelow = kLocalRemeshPolishBelow;
    return removal;
  }();
  bool KeepSize = true;               ///< split long and collapse short edges against the target size
  SizeOptions Size;
  int MaxIterations = 5;              ///< rounds of remove, size, reconnect
};

struct LocalRemeshReport
{
  MeshSummary Before, After;
  int Iterations = 0;
  std::int64_t Reconnections = 0;          ///< changes of every reconnection sweep (those inside removal too)
  TypeCounts Found{};    ///< degenerate tets found by the first removal, by type
  TypeCounts Repaired{}; ///< by all removals
  TypeCounts Left{};     ///< by the last
  RefusalCounts LeftBecause{};
  std::vector<BoundedTet> BoundedLeft; ///< by the last (DegenerateRemovalReport::BoundedLeft)
  RepairCounts RepairsMade{};
  std::int64_t Untangled = 0;   ///< by all removals (DegenerateRemovalReport::Untangled)
  std::int64_t Polished = 0;    ///< by all removals (DegenerateRemovalOptions::PolishBelow)
  TangledCounts TangledLeft{};  ///< by the last
  SizeReport Size;                         ///< splits and collapses summed; Left* of the last sweep
  double ReconnectSeconds = 0, RemoveSeconds = 0, SizeSeconds = 0;
  bool Aborted = false;
};

/// What a removal's report, or the report of a part of a step, adds to the
/// report of the Local Remesh (or the step) that ran it: Found from the first,
/// the counts summed, what is left from the last.
template <class Part>
void AddRemovalCounts(LocalRemeshReport& sum, const Part& part, bool first)
{
  if (first)
  {
    sum.Found = part.Found;
  }
  for (std::size_t k = 0; k < part.Repaired.size(); ++k)
  {
    sum.Repaired[k] += part.Repaired[k];
  }
  for (std::size_t k = 0; k < part.RepairsMade.size(); ++k)
  {
    sum.RepairsMade[k] += part.RepairsMade[k];
  }
  sum.Left = part.Left;
  sum.LeftBecause = part.LeftBecause;
  sum.BoundedLeft = part.BoundedLeft;
  sum.Untangled += part.Untangled;
  sum.Polished += part.Polished;
  sum.TangledLeft = part.TangledLeft;
  sum.Reconnections += part.Reconnections;
}

/// The tracked mesh as for RemoveDegenerateTets; `size` the target edge length
/// per node (grown for new nodes: their edge's, interpolated). The context's
/// hooks run every step (its SweepMemory the whole-mesh sweeps'); the driver
/// keeps its own scores and size memory between its steps.
LocalRemeshReport RunLocalRemesh(
  TrackedMesh& mesh, std::vector<double>& size, const LocalRemeshOptions& options, const StageContext& context = {});
} // namespace localremesh
