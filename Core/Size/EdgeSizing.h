// Size control of Local Remesh: edges much longer than the target length are
// split at their midpoint (Fig. 4), edges much shorter collapsed toward one of
// their ends (Fig. 5), under the rules of every repair (§2.2-2.3): locked faces
// and their nodes never change, every new tet is positive by the exact
// predicate, the local minimum quality does not drop (the new tets stay above
// the lowest of the tets they replace or, when they leave no edge out of the
// band, of those sharing a face with them), and no more degenerate tets are
// left than were removed. The edges of a sweep
// are tried in batches, in parallel, with the same result for any thread count.
#pragma once

#include "Mesh/MeshLocks.h"
#include "Mesh/TrackedMesh.h"
#include "Reconnect/Reconnection.h"
#include "Repair/RepairCheck.h"

#include <algorithm>
#include <functional>
#include <map>
#include <set>

#include <cstdint>
#include <vector>

namespace localremesh
{
/// What the size passes of one run remember between calls: the edges whose
/// split or collapse failed, and when each node last changed (stamps), so that
/// an edge is tried again only when a node of the tets around its ends changed;
/// and the edges whose try with reconnection failed, which get no other (on
/// the moving sphere a first such try succeeds about a third of the time, a
/// later one a twentieth: bench/RESULTS-loop.md).
struct SizeMemory
{
  std::uint32_t Stamp = 1;
  std::vector<std::uint32_t> NodeStamp;
  std::map<EdgeKeyType, std::uint32_t> FailedAt;
  std::set<EdgeKeyType> ReconnectionFailed;
  /// Nodes changed by someone else (the other stages) since the last call.
  void Changed(const std::vector<char>& nodes)
  {
    ++this->Stamp;
    this->NodeStamp.resize(std::max(this->NodeStamp.size(), nodes.size()), 0);
    for (std::size_t v = 0; v < nodes.size(); ++v)
    {
      if (nodes[v])
      {
        this->NodeStamp[v] = this->Stamp;
      }
    }
    ++this->Stamp;
  }
};

struct SizeOptions
{
  /// Split an edge longer than this multiple of its target length, collapse
  /// one shorter than this one. Beyond the paper (which gives no bounds),
  /// chosen by measurement on the moving sphere: the band that keeps the node
  /// count closest to the start's over the loop (figures: docs/user-guide.md,
  /// Local Remesh). Collapses fail more often than splits, hence a band that
  /// leans that way.
  double SplitAbove = 1.7;
  double CollapseBelow = 0.62;
  Objective Quality = Objective::EAS;
  ClassificationThresholds Thresholds;
  /// A split or collapse that fits but lowers the local minimum alone is
  /// tried again with its neighbourhood reconnected (on a copy, LocalCopy.h),
  /// and made when the two together raise the minimum of the tets they
  /// replace: in a compressed region many collapses alone lower it, in a
  /// stretched one many splits.
  bool ReconnectChanges = true;
  /// Beyond the paper, whose new nodes sit at edge midpoints (Fig. 4): a split
  /// that lowers the local minimum at the midpoint has its new node placed
  /// within its star where its tets' smallest objective is largest
  /// (PlaceCentre), before any try with reconnection. Only new nodes: existing
  /// ones stay where they are. Off by default, by measurement on the moving
  /// sphere (bench/RESULTS-peers-loop.md run 2): 1.2-1.7x the step's time and
  /// 2% more nodes after 8 steps, for worst angles as often lower as higher.
  bool PlaceNewNodes = false;
  ReconnectionOptions Reconnection; ///< for those tries
  /// Sweeps; the first looks at every edge (of the tets LookAt accepts, when
  /// set), the next ones at the edges of tets the sweep before changed. Each
  /// edits only edges whose nodes no other edit of the sweep touched.
  int MaxSweeps = 4;
  std::function<bool(Index slot)> LookAt;
  /// Count the edges left out of the band at the end (a pass over every tet;
  /// Local Remesh's driver counts once, after its last pass).
  bool CountLeft = true;
};

struct SizeReport
{
  std::int64_t Splits = 0, Collapses = 0;
  std::int64_t LongLeft = 0, ShortLeft = 0; ///< free edges still out of the band after the last sweep
};

/// The free edges out of the band for the mesh as it is: a report with
/// LongLeft and ShortLeft (and nothing else).
SizeReport CountOutOfBand(const TetMesh& mesh, const LockedFaceSet& locked, const std::vector<double>& size,
  const SizeOptions& options, const ParallelForFunction& parallelFor);

/// `size` holds the target length of every node (new nodes get the mean of
/// their edge's ends); the new tets' companions and the nodes created and
/// removed are tracked in `mesh` (Kind SplitLong or CollapseShort). The
/// context: its ParallelFor runs the scans and the tries of a batch; its
/// Sizing (optional) remembers the failed tries between sweeps and runs.
SizeReport AdaptSize(TrackedMesh& mesh, const LockedFaceSet& locked, std::vector<double>& size,
  const SizeOptions& options, const StageContext& context = {});
} // namespace localremesh
