#include "Size/EdgeSizing.h"

#include "Base/TetTopology.h"
#include "Repair/RepairApply.h"
#include "Size/EdgeCollapse.h"
#include "Size/EdgeSplit.h"
#include "Size/TargetSize.h"

#include <algorithm>
#include <cmath>
#include <deque>

namespace localremesh
{
namespace
{
/// Edges tried together: their changes are found in parallel on the mesh as
/// it is, then made in order, each only where no change before it in the batch
/// touched its tets (otherwise it is looked at again in the next sweep). The
/// result is the same for every number of threads.
constexpr std::size_t kBatch = 64;

struct Candidate
{
  const SizedEdge* Edge;
  bool IsLong;
  Index Seed;
  std::vector<Index> Around; ///< nodes of the tets at its ends, when first looked at in this sweep
};

// Every free edge out of the band (of the tets lookAt accepts), sorted by
// ratio (each once, with a tet that has it). An edge of a locked face never
// changes; a collapse needs a free end. The tets are scanned in parallel, in
// fixed chunks whose finds are joined in order (the same on any number of
// threads).
struct OutOfBand
{
  std::vector<SizedEdge> Long, Short;
};

// The mesh, its locks and its nodes' target sizes.
struct SizeField
{
  const TetMesh& Mesh;
  const LockedFaceSet& Locked;
  const std::vector<double>& Size;
};

OutOfBand FindOutOfBand(const SizeField& field, const SizeOptions& options, const ParallelForFunction& parallelFor,
  const std::function<bool(Index)>& lookAt)
{
  const TetMesh& mesh = field.Mesh;
  const LockedFaceSet& locked = field.Locked;
  const std::vector<double>& size = field.Size;
  const std::vector<std::vector<SizedEdge>> found = ParallelChunks<std::vector<SizedEdge>>(
    parallelFor, mesh.NumberOfSlots(), 16384, [&](std::int64_t first, std::int64_t last) {
      std::vector<SizedEdge> part;
      for (Index t = static_cast<Index>(first); t < static_cast<Index>(last); ++t)
      {
        if (!mesh.IsAlive(t) || (lookAt && !lookAt(t)))
        {
          continue;
        }
        const Tet& n = mesh.Nodes(t);
        for (int e = 0; e < 6; ++e)
        {
          const EdgeKeyType key = EdgeKey(n, e);
          const double target = EdgeTarget(size, key[0], key[1]);
          if (target <= 0.0)
          {
            continue;
          }
          const double ratio = Norm(mesh.Point(key[0]) - mesh.Point(key[1])) / target;
          const bool isLong = ratio > options.SplitAbove && !locked.IsLockedEdge(key);
          const bool isShort = ratio < options.CollapseBelow &&
            !(locked.IsLockedPoint(key[0]) && locked.IsLockedPoint(key[1]));
          if (isLong || isShort)
          {
            part.push_back({ ratio, key[0], key[1], t });
          }
        }
      }
      return part;
    });
  std::vector<SizedEdge> all;
  for (const std::vector<SizedEdge>& part : found)
  {
    all.insert(all.end(), part.begin(), part.end());
  }
  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end(),
              [](const SizedEdge& x, const SizedEdge& y) { return x.A == y.A && x.B == y.B; }),
    all.end());
  OutOfBand edges;
  for (const SizedEdge& e : all)
  {
    (e.Ratio > 1.0 ? edges.Long : edges.Short).push_back(e);
  }
  return edges;
}

class Sizer
{
public:
  Sizer(TrackedMesh& tracked, const LockedFaceSet& locked, std::vector<double>& size, const SizeOptions& options,
    const StageContext& context)
    : Tracked(tracked), Mesh(tracked.Mesh), Locked(locked), Size(size), Options(options), Context(context),
      Rule(tracked, locked, size, options, context.Sizing), Memory(context.Sizing)
  {
  }

  SizeReport Run()
  {
    SizeReport report;
    std::function<bool(Index)> lookAt = this->Options.LookAt;
    for (int sweep = 0; sweep < this->Options.MaxSweeps; ++sweep)
    {
      CheckMeshInDebug(this->Mesh, "a size sweep");
      const OutOfBand edges =
        FindOutOfBand({ this->Mesh, this->Locked, this->Size }, this->Options, this->Context.ParallelFor, lookAt);
      const std::vector<SizedEdge>& longEdges = edges.Long;
      const std::vector<SizedEdge>& shortEdges = edges.Short;
      // longest first, then shortest first: the worst size errors get the first choice
      std::deque<Candidate> pending;
      for (auto e = longEdges.rbegin(); e != longEdges.rend(); ++e)
      {
        pending.push_back({ &*e, true, kNoIndex, {} });
      }
      for (const SizedEdge& e : shortEdges)
      {
        pending.push_back({ &e, false, kNoIndex, {} });
      }
      // An edge whose change failed before, with nothing changed around it
      // since, is not tried again: decided once, as the sweep starts (the
      // sweep's own failures are of edges it no longer holds).
      pending.erase(std::remove_if(pending.begin(), pending.end(), [this](Candidate& c) { return this->FailedBefore(c); }),
        pending.end());
      this->Busy.assign(this->Mesh.NumberOfPoints(), 0);
      std::int64_t made = 0;
      while (!pending.empty())
      {
        made += this->TryBatch(pending, report);
      }
      if (made == 0)
      {
        break;
      }
      // the next sweep: around this one's edits
      std::vector<char> touched(this->Busy.size());
      std::transform(this->Busy.begin(), this->Busy.end(), touched.begin(), [](std::uint32_t b) { return b != 0; });
      lookAt = [this, touched](Index t) { return HasNodeIn(this->Mesh, t, touched); };
    }
    if (this->Options.CountLeft)
    {
      const SizeReport left = CountOutOfBand(this->Mesh, this->Locked, this->Size, this->Options, this->Context.ParallelFor);
      report.LongLeft = left.LongLeft;
      report.ShortLeft = left.ShortLeft;
    }
    return report;
  }

private:
  // Tries up to kBatch of the pending edges, in order, whose ends' tets share
  // no node with those of an edge before them in the batch (so that one change
  // seldom spoils the next); the others stay pending, in order. An edge whose
  // nodes an edit of this sweep touched waits for the next sweep. (Only the
  // front of the queue is looked at: a batch costs what it takes, not the
  // length of the queue.)
  std::int64_t TryBatch(std::deque<Candidate>& pending, SizeReport& report)
  {
    ++this->Batch;
    std::vector<Candidate> todo, later;
    this->Claimed.resize(this->Mesh.NumberOfPoints(), 0);
    while (!pending.empty() && todo.size() < kBatch)
    {
      Candidate c = std::move(pending.front());
      pending.pop_front();
      const SizedEdge& e = *c.Edge;
      if (this->Busy[e.A] || this->Busy[e.B] || (c.Seed = this->TetWithEdge(e)) == kNoIndex)
      {
        continue;
      }
      (this->Claim(c) ? todo : later).push_back(std::move(c));
    }
    for (auto c = later.rbegin(); c != later.rend(); ++c)
    {
      pending.push_front(std::move(*c));
    }
    std::vector<SizeChange> found(todo.size());
    const auto evaluate = [&](std::int64_t begin, std::int64_t stop) {
      for (std::int64_t k = begin; k < stop; ++k)
      {
        found[k] = todo[k].IsLong ? SplitLongEdge(this->Rule, *todo[k].Edge, todo[k].Seed)
                                  : CollapseShortEdge(this->Rule, *todo[k].Edge);
      }
    };
    RunParallel(this->Context.ParallelFor, static_cast<std::int64_t>(todo.size()), evaluate, 2);
    // a failure is remembered as of the mesh it was found on
    const std::uint32_t seen = this->Memory ? this->Memory->Stamp : 0;
    std::int64_t made = 0;
    for (std::size_t k = 0; k < todo.size(); ++k)
    {
      const SizeChange& change = found[k];
      if (change.Found() && this->ChangedInBatch(change.Edit.Removed))
      {
        continue; // the next sweep looks at it again
      }
      if (change.Found() && this->Make(change.Plan, change.Edit))
      {
        ++(todo[k].IsLong ? report.Splits : report.Collapses);
        ++made;
      }
      else if (this->Memory)
      {
        const EdgeKeyType key = { todo[k].Edge->A, todo[k].Edge->B };
        this->Memory->FailedAt[key] = seen;
        if (change.Reconnected)
        {
          this->Memory->ReconnectionFailed.insert(key);
        }
      }
    }
    return made;
  }

  // The nodes of the tets at c's ends, found once a sweep. (When a change
  // made them stale, the batch only pairs edges less well; and a change of
  // those tets made a tet at an end, whose node then counts as changed.)
  const std::vector<Index>& Around(Candidate& c)
  {
    if (c.Around.empty())
    {
      this->Mark.resize(this->Mesh.NumberOfSlots(), 0);
      this->Seen.resize(this->Mesh.NumberOfPoints(), 0);
      ++this->Seeing;
      for (Index end : { c.Edge->A, c.Edge->B })
      {
        this->Mesh.VertexStar(end, this->Star, this->Mark);
        for (Index t : this->Star)
        {
          for (Index v : this->Mesh.Nodes(t))
          {
            if (this->Seen[v] != this->Seeing)
            {
              this->Seen[v] = this->Seeing;
              c.Around.push_back(v);
            }
          }
        }
      }
    }
    return c.Around;
  }

  // Claims the nodes around c for this batch, unless one is claimed already.
  bool Claim(Candidate& c)
  {
    const std::vector<Index>& around = this->Around(c);
    if (std::any_of(around.begin(), around.end(), [this](Index v) { return this->Claimed[v] == this->Batch; }))
    {
      return false;
    }
    for (Index v : around)
    {
      this->Claimed[v] = this->Batch;
    }
    return true;
  }

  // Whether a change made since the batch began touched one of these tets.
  bool ChangedInBatch(const std::vector<Index>& slots) const
  {
    for (Index s : slots)
    {
      if (!this->Mesh.IsAlive(s))
      {
        return true;
      }
      for (Index v : this->Mesh.Nodes(s))
      {
        if (v < static_cast<Index>(this->Busy.size()) && this->Busy[v] == this->Batch)
        {
          return true;
        }
      }
    }
    return false;
  }

  // A live tet with nodes a and b (the edge's seed when it still has them).
  Index TetWithEdge(const SizedEdge& e) const
  {
    auto has = [&](Index t) {
      const Tet& n = this->Mesh.Nodes(t);
      return std::count(n.begin(), n.end(), e.A) + std::count(n.begin(), n.end(), e.B) == 2;
    };
    return this->Mesh.IsAlive(e.Seed) && has(e.Seed) ? e.Seed : kNoIndex;
  }

  // Its change failed before, and no node around it changed since.
  bool FailedBefore(Candidate& c)
  {
    if (!this->Memory)
    {
      return false;
    }
    const auto failed = this->Memory->FailedAt.find({ c.Edge->A, c.Edge->B });
    if (failed == this->Memory->FailedAt.end())
    {
      return false;
    }
    std::vector<std::uint32_t>& stamp = this->Memory->NodeStamp;
    stamp.resize(this->Mesh.NumberOfPoints(), 0);
    const std::vector<Index>& around = this->Around(c);
    return std::none_of(around.begin(), around.end(), [&](Index v) { return stamp[v] > failed->second; });
  }

  bool Make(const RepairPlan& plan, const CavityEdit& edit)
  {
    const std::vector<Index> slots = ApplyRepair(this->Tracked, plan, edit);
    if (slots.empty())
    {
      return false;
    }
    if (plan.Moves)
    {
      ReplayEvents(this->Size, this->Mesh.NumberOfPoints(), this->Tracked.Events, this->Tracked.Events.size() - 1);
    }
    // nodes of the changed tets wait for the next sweep (their edges changed)
    this->Busy.resize(this->Mesh.NumberOfPoints(), 0);
    if (this->Memory)
    {
      ++this->Memory->Stamp;
    }
    for (Index s : slots)
    {
      for (Index v : this->Mesh.Nodes(s))
      {
        this->Busy[v] = this->Batch;
        this->Changed(v);
      }
    }
    for (Index v : plan.Deleted)
    {
      this->Busy[v] = this->Batch;
    }
    for (Index s : edit.Removed)
    {
      for (Index v : this->Mesh.Nodes(s)) // (a freed slot keeps its nodes)
      {
        this->Busy[v] = this->Batch;
      }
    }
    return true;
  }

  TrackedMesh& Tracked;
  TetMesh& Mesh; ///< Tracked's
  const LockedFaceSet& Locked;
  std::vector<double>& Size;
  const SizeOptions& Options;
  const StageContext& Context;
  const SizeRule Rule;
  void Changed(Index v)
  {
    if (this->Memory)
    {
      this->Memory->NodeStamp.resize(this->Mesh.NumberOfPoints(), 0);
      this->Memory->NodeStamp[v] = this->Memory->Stamp;
    }
  }

  std::vector<std::uint32_t> Busy; ///< per node: the batch of this sweep whose edit touched it (0: none)
  std::uint32_t Batch = 0;
  std::vector<std::uint32_t> Claimed; ///< per node: the last batch with an edge it is around
  SizeMemory* Memory = nullptr;
  std::vector<Index> Star; ///< scratch space of VertexStar
  std::vector<char> Mark;
  std::vector<std::uint32_t> Seen; ///< per node: the last Around() that took it
  std::uint32_t Seeing = 0;
};
} // namespace

SizeReport CountOutOfBand(const TetMesh& mesh, const LockedFaceSet& locked, const std::vector<double>& size,
  const SizeOptions& options, const ParallelForFunction& parallelFor)
{
  const OutOfBand left = FindOutOfBand({ mesh, locked, size }, options, parallelFor, nullptr);
  SizeReport report;
  report.LongLeft = std::int64_t(left.Long.size());
  report.ShortLeft = std::int64_t(left.Short.size());
  return report;
}

SizeReport AdaptSize(TrackedMesh& mesh, const LockedFaceSet& locked, std::vector<double>& size,
  const SizeOptions& options, const StageContext& context)
{
  return Sizer(mesh, locked, size, options, context).Run();
}
} // namespace localremesh
