#include "Reconnect/Reconnection.h"

#include "Base/ThreadScratch.h"
#include "Mesh/MeshStatistics.h"
#include "Mesh/TetLocation.h"
#include "Mesh/TetScoreCache.h"
#include "Quality/Predicates.h"
#include "Quality/TetGeometry.h"
#include "Reconnect/EdgeRemoval.h"
#include "Reconnect/FaceRemoval.h"
#include "Reconnect/SweepMemory.h"

#include <algorithm>

namespace localremesh
{
namespace
{
constexpr std::size_t kBatch = 1024; ///< tets looked at together (in parallel)
/// Fewer tets than this to look at are not worth waking threads for.
constexpr std::int64_t kParallelMinimum = 32;

// One candidate change: its edit (ReshapesBoundary: an edge removal that
// retriangulates a planar boundary patch), and what kind of flip it is.
struct Change
{
  CavityEdit Edit;
  int EdgeRing = 0; ///< ring size for an edge removal, 0 otherwise
  int Faces = 0;    ///< faces for a multi-face removal
  std::vector<Tet> CavityNodes; ///< the cavity as it was when the change was found
  /// (tet slot, local edge) for every tet around an edge whose removal was found not to help
  std::vector<std::pair<Index, int>> NoGain;
};

} // namespace

namespace
{
class Reconnector
{
public:
  Reconnector(TrackedMesh& tracked, const ReconnectionOptions& options, const StageContext& context)
    : Tracked(tracked)
    , Mesh(tracked.Mesh)
    , Options(options)
    , Context(context)
    , Own(tracked.Mesh, options.Quality, {}, false)
    , Scores(context.Scores && context.Scores->Serves(tracked.Mesh, options.Quality) ? *context.Scores : Own)
    , Quality(Scores.Quality)
  {
    const TetMesh& mesh = tracked.Mesh;
    this->Scores.Sync();
    this->CleanSince.assign(mesh.NumberOfSlots(), kNever);
    for (Index t = 0; t < mesh.NumberOfSlots() && options.LookAt; ++t)
    {
      if (mesh.IsAlive(t) && !options.LookAt(t))
      {
        // as if looked at, until a change reaches it (or for good)
        this->CleanSince[t] = options.LookAtNewTetsOnly ? kForever : 0;
      }
    }
    this->NoGainSince.assign(mesh.NumberOfSlots(), 0);
    this->NoGainBits.assign(mesh.NumberOfSlots(), 0);
    this->NodeStamp.assign(mesh.NumberOfPoints(), 0);
    this->Looked.assign(mesh.NumberOfSlots(), 0);
    if (context.SweepMemory && !context.SweepMemory->empty())
    {
      // an earlier run's tets with nothing to gain, where nothing changed since
      // (slots made after it remember nothing)
      const std::vector<std::uint64_t> keys =
        NeighbourhoodKeys(mesh, tracked.Regions, SweepOptionsKey(options), context.ParallelFor);
      const Index known = std::min(mesh.NumberOfSlots(), static_cast<Index>(context.SweepMemory->size()));
      for (Index t = 0; t < known; ++t)
      {
        if (mesh.IsAlive(t) && (*context.SweepMemory)[t] == keys[t] && this->CleanSince[t] != kForever)
        {
          this->CleanSince[t] = 0;
          this->Looked[t] = 1;
        }
      }
    }
    // The quality of every tet not known yet: one pass over the whole mesh
    // (in parallel), which the summaries need anyway. Without them, a
    // sequential sweep rates a tet when it first reads it: a sweep of a few
    // tets in a small copy (LocalCopy.h) then pays for those only.
    this->Lazy = !options.MeasureMesh && !context.ParallelFor;
    if (this->Lazy)
    {
      return;
    }
    const auto setUp = [this](std::int64_t begin, std::int64_t end) {
      for (Index t = static_cast<Index>(begin); t < static_cast<Index>(end); ++t)
      {
        if (this->Mesh.IsAlive(t))
        {
          this->Known(t);
        }
      }
    };
    RunParallel(context.ParallelFor, mesh.NumberOfSlots(), setUp);
    for (Index t = 0; t < mesh.NumberOfSlots(); ++t)
    {
      this->InvalidTets += mesh.IsAlive(t) && this->Quality[t] == kInvalidTetQuality;
    }
  }

  ReconnectionReport Run()
  {
    ReconnectionReport report;
    report.EdgeRemovals.assign(this->Options.MaxRingSize + 1, 0);
    report.FaceRemovals.assign(this->Options.MaxFaces + 1, 0);
    if (this->Options.MeasureMesh)
    {
      this->Summarise(report.MinBefore, report.MeanBefore, report.InvertedBefore, report.BelowBefore);
    }
    const auto& sweep = this->Options.ThresholdSweep;
    for (std::size_t level = 0; level < sweep.size() && !report.Aborted; ++level)
    {
      for (int pass = 0; pass < this->Options.MaxPassesPerThreshold; ++pass)
      {
        if (this->Pass(level, report) == 0 || report.Aborted)
        {
          break;
        }
      }
      CheckMeshInDebug(this->Mesh, "a sweep level");
    }
    if (this->Options.MeasureMesh)
    {
      this->Summarise(report.MinAfter, report.MeanAfter, report.InvertedAfter, report.BelowAfter);
    }
    if (this->Context.SweepMemory)
    {
      this->Remember(report.Aborted);
    }
    return report;
  }

private:
  // Whether tet t is one to look at at this threshold.
  bool ToLookAt(Index t, double threshold) const
  {
    return this->Mesh.IsAlive(t) && !this->IsClean(t) && this->QualityOf(t) < threshold;
  }

  // One pass over the tets below the sweep's threshold `level`, worst first,
  // in batches: the best change around each tet of a batch is found in
  // parallel on the unchanged mesh, then the changes are made in order, each
  // only if an earlier one did not touch its cavity (the tet is then looked
  // at again in the next pass). Batches make the result the same for every
  // number of threads. The changes made.
  std::int64_t Pass(std::size_t level, ReconnectionReport& report)
  {
    const auto& sweep = this->Options.ThresholdSweep;
    std::vector<Index> bad;
    for (Index t = 0; t < this->Mesh.NumberOfSlots(); ++t)
    {
      if (this->ToLookAt(t, sweep[level]))
      {
        bad.push_back(t);
      }
    }
    std::sort(bad.begin(), bad.end(), [this](Index x, Index y) { return this->Quality[x] < this->Quality[y]; });
    std::int64_t changes = 0;
    std::vector<Index> todo;
    for (std::size_t first = 0; first < bad.size() && !report.Aborted; first += kBatch)
    {
      if (!this->Context.Continue((level + double(first) / bad.size()) / sweep.size()))
      {
        report.Aborted = true;
        break;
      }
      todo.clear();
      for (std::size_t i = first; i < std::min(bad.size(), first + kBatch); ++i)
      {
        if (this->ToLookAt(bad[i], sweep[level]))
        {
          todo.push_back(bad[i]);
        }
      }
      changes += this->Batch(todo, report);
    }
    return changes;
  }

  // The batch `todo`: found in parallel, made in order. The changes made.
  std::int64_t Batch(const std::vector<Index>& todo, ReconnectionReport& report)
  {
    std::vector<Change> found(todo.size(), Change());
    const auto evaluate = [&](std::int64_t begin, std::int64_t end) {
      for (std::int64_t k = begin; k < end; ++k)
      {
        found[k] = this->BestChange(todo[k]);
      }
    };
    RunParallel(this->Context.ParallelFor, static_cast<std::int64_t>(todo.size()), evaluate, kParallelMinimum);
    for (std::size_t k = 0; k < todo.size(); ++k)
    {
      for (const auto& [slot, e] : found[k].NoGain)
      {
        this->MarkNoGain(slot, e);
      }
      // Whether a change helps does not depend on the threshold: a tet
      // need not be looked at again until something near it changes.
      this->CleanSince[todo[k]] = found[k].Edit.Removed.empty() ? this->Stamp : kNever;
      this->Looked[todo[k]] = 1;
    }
    std::int64_t changes = 0;
    for (std::size_t k = 0; k < found.size(); ++k)
    {
      const Change& change = found[k];
      if (change.Edit.Removed.empty() || !this->Intact(change))
      {
        continue;
      }
      if (!this->Apply(change))
      {
        this->CleanSince[todo[k]] = this->Stamp; // refused: do not propose it again and again
        continue;
      }
      ++changes;
      ++(change.EdgeRing ? report.EdgeRemovals[change.EdgeRing] : report.FaceRemovals[change.Faces]);
      report.BoundaryFlips += change.Edit.ReshapesBoundary;
      if (this->Options.ChangeMade)
      {
        this->Options.ChangeMade({ change.EdgeRing != 0, change.EdgeRing ? change.EdgeRing : change.Faces,
          change.Edit.OldQuality, change.Edit.NewQuality });
      }
    }
    return changes;
  }

  /// The keys of the tets left with nothing to gain (none after an abort:
  /// the tets not looked at yet are not known to be so).
  void Remember(bool aborted)
  {
    std::vector<std::uint64_t>& memory = *this->Context.SweepMemory;
    memory.assign(this->Mesh.NumberOfSlots(), 0);
    if (aborted)
    {
      return;
    }
    const std::vector<std::uint64_t> keys =
      NeighbourhoodKeys(this->Mesh, this->Tracked.Regions, SweepOptionsKey(this->Options), this->Context.ParallelFor);
    for (Index t = 0; t < this->Mesh.NumberOfSlots(); ++t)
    {
      // (not the tets LookAt passed over: a clean mark there is the caller's
      // assumption, not a sweep's finding)
      if (this->Mesh.IsAlive(t) && this->Looked[t] && this->CleanSince[t] != kForever && this->IsClean(t))
      {
        memory[t] = keys[t];
      }
    }
  }

  std::int64_t RegionOf(Index t) const { return this->Tracked.Regions.empty() ? 0 : this->Tracked.Regions[t]; }

  std::uint32_t LastChange(const Tet& t) const
  {
    return std::max(std::max(this->NodeStamp[t[0]], this->NodeStamp[t[1]]),
      std::max(this->NodeStamp[t[2]], this->NodeStamp[t[3]]));
  }

  bool IsClean(Index t) const
  {
    return this->CleanSince[t] == kForever ||
      (this->CleanSince[t] != kNever && this->LastChange(this->Mesh.Nodes(t)) <= this->CleanSince[t]);
  }

  bool IsNoGain(Index t, int e) const
  {
    const Tet& n = this->Mesh.Nodes(t);
    return (this->NoGainBits[t] >> e & 1) &&
      std::min(this->NodeStamp[n[kTetEdges[e][0]]], this->NodeStamp[n[kTetEdges[e][1]]]) <=
      this->NoGainSince[t];
  }

  void MarkNoGain(Index t, int e)
  {
    if (this->NoGainSince[t] != this->Stamp)
    {
      std::uint8_t still = 0; // the marks of this slot that still hold, now at Stamp
      for (int k = 0; k < 6; ++k)
      {
        still |= this->IsNoGain(t, k) ? 1 << k : 0;
      }
      this->NoGainBits[t] = still;
      this->NoGainSince[t] = this->Stamp;
    }
    this->NoGainBits[t] |= std::uint8_t(1 << e);
  }

  // Slot t's objective, computed when not known yet (only sequentially: in
  // parallel every entry is known from the set-up or from Apply).
  Index Known(Index t) const
  {
    if (!this->Scores.HasObjective(t))
    {
      this->Scores.SetObjective(t, this->TetQuality(this->Mesh.Nodes(t)));
    }
    return t;
  }
  double QualityOf(Index t) const { return this->Quality[this->Known(t)]; }

  double TetQuality(const Tet& t) const
  {
    return TetObjective(this->Options.Quality, this->Mesh.Point(t[0]), this->Mesh.Point(t[1]),
      this->Mesh.Point(t[2]), this->Mesh.Point(t[3]));
  }

  double MinQuality(const std::vector<Index>& tets) const
  {
    double q = kAboveEveryObjective;
    for (Index t : tets)
    {
      q = std::min(q, this->QualityOf(t));
    }
    return q;
  }

  // A candidate counts when it raises its cavity's minimum by more than the
  // minimum improvement; among those, the highest new minimum wins.
  bool Better(double quality, double old, const Change& best) const
  {
    return quality > old + this->Options.MinimumImprovement && quality > best.Edit.NewQuality;
  }

  // The cavity of a change found earlier is still as it was.
  bool Intact(const Change& change) const
  {
    for (std::size_t i = 0; i < change.Edit.Removed.size(); ++i)
    {
      const Index t = change.Edit.Removed[i];
      if (!this->Mesh.IsAlive(t) || this->Mesh.Nodes(t) != change.CavityNodes[i])
      {
        return false;
      }
    }
    return true;
  }

  // The best change around tet t (no Cavity when there is none). Reads the
  // mesh only, so that tets can be looked at in parallel.
  Change BestChange(Index t) const
  {
    Change best;
    for (int e = 0; e < 6; ++e)
    {
      if (!this->IsNoGain(t, e))
      {
        this->TryEdgeRemoval(t, e, best);
      }
    }
    for (int f = 0; f < 4 && this->Options.MultiFaceRemoval; ++f)
    {
      this->TryMultiFaceRemoval(t, f, best);
    }
    for (Index c : best.Edit.Removed)
    {
      best.CavityNodes.push_back(this->Mesh.Nodes(c));
    }
    return best;
  }

  // The removal of edge e of tet t, into `best` when better; the ring's tets
  // marked to gain nothing from it when it does not help.
  void TryEdgeRemoval(Index t, int e, Change& best) const
  {
    const Tet& nodes = this->Mesh.Nodes(t);
    const Index a = nodes[kTetEdges[e][0]], b = nodes[kTetEdges[e][1]];
    static const ScratchSlot<TetMesh::EdgeRing> ringSlot;
    auto& ring = ringSlot.Get(); // scratch, per thread
    static const ScratchSlot<std::vector<Vec3>> linkSlot;
    auto& link = linkSlot.Get();
    // An edge on a locked face has an open ring (a boundary or non-tet
    // face) or a ring of two regions (an interface): it stays.
    const bool proper = this->Mesh.GetEdgeRing(a, b, t, ring);
    const int m = static_cast<int>(ring.Ring.size());
    const bool boundary = proper && !ring.Closed && this->FlipsOnBoundary(a, b, ring);
    if (!proper || (!ring.Closed && !boundary) || m < (boundary ? 2 : 3) || m > this->Options.MaxRingSize ||
      std::any_of(ring.Ring.begin(), ring.Ring.end(), [&](Index r) { return this->RegionOf(r) != this->RegionOf(t); }))
    {
      return;
    }
    link.clear();
    for (Index v : ring.Link)
    {
      link.push_back(this->Mesh.Point(v));
    }
    const double old = this->MinQuality(ring.Ring);
    const double bar = old + this->Options.MinimumImprovement;
    const EdgeRemoval removal = BestEdgeRemoval(
      this->Mesh.Point(a), this->Mesh.Point(b), link, this->Options.Quality, { std::max(bar, best.Edit.NewQuality), bar });
    if (removal.Quality <= old + this->Options.MinimumImprovement)
    {
      for (Index r : ring.Ring)
      {
        const Tet& n = this->Mesh.Nodes(r);
        const int ia = static_cast<int>(std::find(n.begin(), n.end(), a) - n.begin());
        const int ib = static_cast<int>(std::find(n.begin(), n.end(), b) - n.begin());
        best.NoGain.emplace_back(r, kTetEdgeIndex[ia][ib]);
      }
    }
    if (this->Better(removal.Quality, old, best))
    {
      best.Edit.NewQuality = removal.Quality;
      best.Edit.OldQuality = old;
      best.Edit.Removed = ring.Ring;
      best.Edit.Added = EdgeRemovalTets(a, b, ring.Link, removal);
      best.EdgeRing = m;
      best.Faces = 0;
      best.Edit.ReshapesBoundary = boundary;
    }
  }

  // The multi-face removal at face f of tet t, into `best` when better. (Each
  // face of t once: seen from its other side, the same faces are sandwiched
  // between the same two nodes.)
  void TryMultiFaceRemoval(Index t, int f, Change& best) const
  {
    const auto removable = [this](Index s, int g) {
      const Index n = this->Mesh.Neighbour(s, g);
      return n != kNoIndex && this->RegionOf(n) == this->RegionOf(s);
    };
    FaceRemoval removal = BestMultiFaceRemoval(this->Mesh, t, f, { this->Options.Quality, this->Options.MaxFaces, removable });
    const double old = removal.Quality == kInvalidTetQuality ? kAboveEveryObjective : this->MinQuality(removal.Cavity);
    if (removal.Quality <= old + this->Options.MinimumImprovement || !this->Better(removal.Quality, old, best))
    {
      return;
    }
    best.Edit.NewQuality = removal.Quality;
    best.Edit.OldQuality = old;
    best.Edit.Removed = std::move(removal.Cavity);
    best.Edit.Added = std::move(removal.NewTets);
    best.EdgeRing = 0;
    best.Faces = removal.Faces;
    best.Edit.ReshapesBoundary = false;
  }

  // Whether the edge (a, b) of an open ring may go (PlanarBoundary): its two
  // boundary faces (a, b, c) and (a, b, d) may change, lie exactly in one
  // plane and make a strictly convex quad with it (c and d on either side of
  // ab, a and b on either side of cd: told by the exact sign of each against a
  // third ring node, off that plane), so that the new faces (a, c, d) and
  // (b, c, d) cover the same quad.
  bool FlipsOnBoundary(Index a, Index b, const TetMesh::EdgeRing& ring) const
  {
    if (!this->Options.PlanarBoundary || ring.Ring.size() < 2)
    {
      return false;
    }
    const Index c = ring.Link.front(), d = ring.Link.back(), e = ring.Link[1];
    const TetMesh& mesh = this->Mesh;
    auto p = [&mesh](Index v) { return mesh.Point(v); };
    if (!this->Options.PlanarBoundary(FaceKey(a, b, c)) || !this->Options.PlanarBoundary(FaceKey(a, b, d)) ||
      Orient3D(p(a), p(b), p(c), p(d)) != 0 || Orient3D(p(a), p(b), p(c), p(e)) == 0)
    {
      return false;
    }
    return Orient3D(p(a), p(b), p(e), p(c)) * Orient3D(p(a), p(b), p(e), p(d)) < 0 &&
      Orient3D(p(c), p(d), p(e), p(a)) * Orient3D(p(c), p(d), p(e), p(b)) < 0;
  }

  // An edge the change creates that the mesh already has elsewhere would make
  // that edge non-manifold. It cannot happen where the mesh is untangled (the
  // new tets fill exactly the cavity), but tangled input can lead there.
  bool CreatesExistingEdge(const Change& change)
  {
    std::vector<std::array<Index, 2>> cavityEdges, newEdges;
    for (Index t : change.Edit.Removed)
    {
      for (int e = 0; e < 6; ++e)
      {
        cavityEdges.push_back(EdgeKey(this->Mesh.Nodes(t), e));
      }
    }
    std::sort(cavityEdges.begin(), cavityEdges.end());
    for (const Tet& t : change.Edit.Added)
    {
      for (int e = 0; e < 6; ++e)
      {
        newEdges.push_back(EdgeKey(t, e));
      }
    }
    SortUnique(newEdges);
    for (const auto& [p, q] : newEdges)
    {
      if (std::binary_search(cavityEdges.begin(), cavityEdges.end(), std::array<Index, 2>{ p, q }))
      {
        continue;
      }
      this->Mark.resize(this->Mesh.NumberOfSlots(), 0);
      this->Mesh.VertexStar(p, this->Star, this->Mark);
      for (Index t : this->Star)
      {
        const Tet& n = this->Mesh.Nodes(t);
        if (std::find(n.begin(), n.end(), q) != n.end())
        {
          return true;
        }
      }
    }
    return false;
  }

  // Makes the change; false (nothing changed) when it would break the mesh.
  bool Apply(const Change& change)
  {
    // (only tangled meshes can get there: see CreatesExistingEdge; a lazy
    // sweep does not know whether its mesh is)
    if ((this->Lazy || this->InvalidTets > 0) && this->CreatesExistingEdge(change))
    {
      return false;
    }
    // each new tet's parent: the cavity's tet with its centroid
    CavityEdit edit = change.Edit;
    std::vector<Tet> oldTets;
    for (Index t : edit.Removed)
    {
      oldTets.push_back(this->Mesh.Nodes(t));
    }
    for (const Tet& t : edit.Added)
    {
      edit.Parents.push_back(edit.Removed[ContainingTet(this->Mesh, oldTets, Centroid(this->Mesh, t))]);
    }
    const std::vector<Index> slots =
      this->Tracked.Apply(edit, EditKind::Reconnected, !this->Lazy && this->InvalidTets == 0);
    if (slots.empty())
    {
      return false; // not conforming: ReplaceTets left the mesh as it was
    }
    const Index n = this->Mesh.NumberOfSlots();
    this->CleanSince.resize(n);
    this->NoGainSince.resize(n);
    this->NoGainBits.resize(n);
    this->Looked.resize(n, 0);
    // What is near the change may now have a change of its own, and the
    // rings of the cavity's edges changed: stamp its nodes (see IsClean).
    ++this->Stamp;
    for (Index t : change.Edit.Removed)
    {
      this->InvalidTets -= this->QualityOf(t) == kInvalidTetQuality;
    }
    for (const Tet& t : change.Edit.Added)
    {
      for (Index v : t)
      {
        this->NodeStamp[v] = this->Stamp;
      }
    }
    for (Index s : slots)
    {
      this->CleanSince[s] = kNever;
      this->Looked[s] = 0;
      this->NoGainBits[s] = 0;
      this->Scores.Renew(s);
      this->Scores.SetObjective(s, this->TetQuality(this->Mesh.Nodes(s)));
      this->InvalidTets += this->Quality[s] == kInvalidTetQuality;
    }
    return true;
  }

  void Summarise(double& minimum, double& mean, std::int64_t& inverted, std::vector<std::int64_t>& below) const
  {
    ObjectiveSummary summary = SummariseObjective(this->Mesh, this->Quality, this->Options.ThresholdSweep);
    minimum = summary.Minimum;
    mean = summary.Mean;
    inverted = summary.Inverted;
    below = std::move(summary.Below);
  }

  TrackedMesh& Tracked;
  TetMesh& Mesh; ///< Tracked's
  const ReconnectionOptions& Options;
  const StageContext& Context;
  TetScoreCache Own; ///< when the options bring none for this mesh
  TetScoreCache& Scores;
  std::vector<double>& Quality; ///< per slot: the objective
  // What need not be looked at again, by stamps: Stamp counts the changes
  // made, NodeStamp is the Stamp of the last change that had the node. A tet
  // looked at (at Stamp s) with nothing to gain stays so until a change has
  // one of its nodes; an edge whose removal did not help (on every tet around
  // it) stays so until a change has both its ends (its ring changes only so).
  static constexpr std::uint32_t kNever = 0xFFFFFFFFu;
  static constexpr std::uint32_t kForever = 0xFFFFFFFEu; ///< never looked at (LookAtNewTetsOnly)
  std::uint32_t Stamp = 0;
  std::vector<std::uint32_t> NodeStamp;
  std::vector<std::uint32_t> CleanSince; ///< per slot: s, kNever or kForever
  std::vector<std::uint32_t> NoGainSince; ///< per slot: the s of its NoGainBits
  std::int64_t InvalidTets = 0; ///< tets of quality kInvalidTetQuality (inverted or flat); unknown when Lazy
  bool Lazy = false; ///< entries computed when first read (see the constructor)
  /// Bit e: removing local edge e was found not to help, and its ring has not changed since.
  std::vector<std::uint8_t> NoGainBits;
  /// per slot: looked at by this sweep, or known from its memory to have nothing to gain
  std::vector<char> Looked;
  std::vector<Index> Star; ///< scratch space of VertexStar
  std::vector<char> Mark;
};
} // namespace

ReconnectionReport Reconnect(TrackedMesh& mesh, const ReconnectionOptions& options, const StageContext& context)
{
  return Reconnector(mesh, options, context).Run();
}
} // namespace localremesh
