// Size control of Local Remesh: edges much longer than the target length are
// split at their midpoint (Fig. 4), edges much shorter collapsed toward one of
// their ends (Fig. 5), under the rules of every repair (§2.2-2.3): locked faces
// and their nodes never change, every new tet is positive by the exact
// predicate, the minimum quality of the tets replaced does not drop, and no
// more degenerate tets are left than were removed.
#pragma once

#include "DegenerateRepair.h"
#include "MeshLocks.h"

#include <cstdint>
#include <vector>

namespace localremesh
{
struct SizeOptions
{
  /// Split an edge longer than this multiple of its target length. Beyond the
  /// paper (which gives no bound); a wide band, so that only edges far from
  /// the size change (nodes are touched only where the size really drifted).
  double SplitAbove = 1.5;
  /// Collapse an edge shorter than this multiple of its target length.
  double CollapseBelow = 0.5;
  Objective Quality = Objective::EAS;
  ClassificationThresholds Thresholds;
  int MaxSweeps = 4; ///< sweeps over all edges; each edits edges whose nodes no other edit touched
};

struct SizeReport
{
  std::int64_t Splits = 0, Collapses = 0;
  std::int64_t LongLeft = 0, ShortLeft = 0; ///< free edges still out of the band after the last sweep
};

/// `size` holds the target length of every node (new nodes get the mean of
/// their edge's ends); `events` and `deleted` get the nodes created and removed;
/// `region`, `origin`, `repair` as for RemoveDegenerateTets (repair gets
/// SplitLong or CollapseShort).
SizeReport AdaptSize(TetMesh& mesh, const LockedFaceSet& locked, std::vector<std::int64_t>& region,
  std::vector<Index>& origin, std::vector<std::uint8_t>& repair, std::vector<double>& size,
  std::vector<PointEvent>& events, std::vector<Index>& deleted, const SizeOptions& options);
} // namespace localremesh
