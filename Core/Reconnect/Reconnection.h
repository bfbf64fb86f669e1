// The reconnection stage (§2.2, §3.1): sweeps the tets whose quality is below
// a rising threshold and replaces their neighbourhoods by better connectivity
// (edge removal, multi-face removal), never moving or adding a node, and only
// where the local minimum quality rises.
#pragma once

#include "Mesh/StageContext.h"
#include "Mesh/TrackedMesh.h"
#include "Quality/QualityObjective.h"

#include <functional>
#include <numeric>
#include <vector>

namespace localremesh
{
class TetScoreCache;

/// One change the sweep made (see ReconnectionOptions::ChangeMade).
struct ReconnectionChange
{
  bool EdgeRemoval = true; ///< edge removal; false: multi-face removal
  int Size = 0;            ///< ring size m of an edge removal, face count k of a multi-face removal
  double QualityBefore = 0; ///< minimum objective of the cavity's tets before the change (-1: inverted or flat)
  double QualityAfter = 0;  ///< ... and of the tets that replace them
};

struct ReconnectionOptions
{
  Objective Quality = Objective::EAS;
  int MaxRingSize = 8;           ///< largest edge ring tried by edge removal (paper: up to 8)
  bool MultiFaceRemoval = true;  ///< also remove sandwiched faces (2-3 flips and beyond)
  int MaxFaces = 12;             ///< largest set of faces one multi-face removal considers
  std::vector<double> ThresholdSweep = { 0.1, 0.2, 0.3, 0.4 }; ///< §3.1
  double MinimumImprovement = 0.0; ///< a change must raise the local minimum by more than this
  int MaxPassesPerThreshold = 20;
  /// When set, only the tets it accepts are looked at first; the others count
  /// as looked at with nothing to gain, until a change reaches one of their
  /// nodes (for a sweep after local edits of an already reconnected mesh).
  std::function<bool(Index slot)> LookAt;
  /// With LookAt: the tets it rejects are never looked at, even when a change
  /// reaches their nodes; only those it accepts and the tets the sweep makes
  /// are (for lifting the tets of one edit, LocalCopy.h).
  bool LookAtNewTetsOnly = false;
  /// Fill the report's minimum, mean, inverted and below-threshold counts (a
  /// pass over every tet). Without them and without the context's
  /// ParallelFor, tets are rated only where the sweep reads them.
  bool MeasureMesh = true;
  /// Beyond the paper (issue 24), unset by default: the boundary faces (no tet
  /// behind them) that may be retriangulated, e.g. all but those of non-tet
  /// cells. An edge between two of them that lie exactly in one plane, in a
  /// ring of one region, is then removed as an interior edge is: its open
  /// ring's link is closed by the quad's other diagonal, a 2-2 flip of the
  /// boundary made together with the tets above it, where the quad is convex,
  /// so that the boundary covers exactly the same surface.
  std::function<bool(const FaceKeyType& face)> PlanarBoundary;
  /// Called once for every change made, after it is made, in the order they
  /// are made (serially; the same order for every ParallelFor) (optional).
  std::function<void(const ReconnectionChange&)> ChangeMade;
};

struct ReconnectionReport
{
  std::vector<std::int64_t> EdgeRemovals;  ///< by ring size m (index m); m = 3 is the 3-2 flip
  std::int64_t BoundaryFlips = 0;          ///< of those, edges of a planar boundary patch (PlanarBoundary)
  std::vector<std::int64_t> FaceRemovals;  ///< by number of faces k (index k); k = 1 is the 2-3 flip
  std::vector<std::int64_t> BelowBefore;   ///< tets below each sweep threshold before
  std::vector<std::int64_t> BelowAfter;    ///< ... and after
  double MinBefore = 0, MeanBefore = 0, MinAfter = 0, MeanAfter = 0; ///< objective
  std::int64_t InvertedBefore = 0, InvertedAfter = 0;
  bool Aborted = false;
  /// All changes made: edge and multi-face removals.
  std::int64_t Changes() const
  {
    return std::accumulate(this->EdgeRemovals.begin(), this->EdgeRemovals.end(), std::int64_t(0)) +
      std::accumulate(this->FaceRemovals.begin(), this->FaceRemovals.end(), std::int64_t(0));
  }
};

/// The faces ComputeLocks locks never change, nor their edges: the sweep
/// reads them from the adjacency (a face with no tet behind it) and `region`
/// (a face between two regions).
/// The changes are made by TrackedMesh::Apply, of kind Reconnected: a new tet
/// inherits the origin of the tet of its cavity that contains its centroid
/// (so, along a chain of changes, an input tet within about one edge length
/// of it; tested), and the cavity's region.
/// The context: its Scores for the objective of the tets; its SweepMemory
/// (SweepMemory.h), in, per slot, the key an earlier run stored for a tet it
/// left with nothing to gain (0: none), such a tet whose neighbourhood still
/// has that key not being looked at until a change reaches it; out, unless
/// aborted, the same for the slots of the mesh after this run.
ReconnectionReport Reconnect(TrackedMesh& mesh, const ReconnectionOptions& options, const StageContext& context = {});
} // namespace localremesh
