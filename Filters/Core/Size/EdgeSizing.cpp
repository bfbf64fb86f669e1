#include "EdgeSizing.h"

#include "LocalCopy.h"

#include "Size/TargetSize.h"
#include "TetTopology.h"

#include <algorithm>
#include <cmath>

namespace localremesh
{
namespace
{
/// A size change must not lower the minimum quality of the tets it replaces
/// (equal is allowed: EvaluateRepair's "must rise by more than" with a margin
/// just below zero), unlike a repair, which must raise it.
constexpr double kNoDrop = -1e-12;

struct SizedEdge
{
  double Ratio; ///< length / target
  Index A, B, Seed;
  bool operator<(const SizedEdge& o) const
  {
    return this->Ratio != o.Ratio ? this->Ratio < o.Ratio
                                  : (this->A != o.A ? this->A < o.A : this->B < o.B);
  }
};

class Sizer
{
public:
  Sizer(TetMesh& mesh, const LockedFaceSet& locked, std::vector<std::int64_t>& region, std::vector<Index>& origin,
    std::vector<std::uint8_t>& repair, std::vector<double>& size, std::vector<PointEvent>& events,
    std::vector<Index>& deleted, const SizeOptions& options)
    : Mesh(mesh), Locked(locked), Region(region), Origin(origin), Repair(repair), Size(size), Events(events),
      Deleted(deleted), Options(options), Memory(options.Memory)
  {
  }

  SizeReport Run()
  {
    SizeReport report;
    std::function<bool(Index)> lookAt = this->Options.LookAt;
    for (int sweep = 0; sweep < this->Options.MaxSweeps; ++sweep)
    {
      std::vector<SizedEdge> longEdges, shortEdges;
      this->OutOfBand(lookAt, longEdges, shortEdges);
      this->Busy.assign(this->Mesh.NumberOfPoints(), 0);
      std::int64_t made = 0;
      // longest first, then shortest first: the worst size errors get the first choice
      for (auto e = longEdges.rbegin(); e != longEdges.rend(); ++e)
      {
        made += this->TryEdge(*e, true, report);
      }
      for (const SizedEdge& e : shortEdges)
      {
        made += this->TryEdge(e, false, report);
      }
      if (made == 0)
      {
        break;
      }
      // the next sweep: around this one's edits
      const std::vector<char> touched = this->Busy;
      lookAt = [this, touched](Index t) { return HasNodeIn(this->Mesh, t, touched); };
    }
    std::vector<SizedEdge> longLeft, shortLeft;
    this->OutOfBand(nullptr, longLeft, shortLeft);
    report.LongLeft = std::int64_t(longLeft.size());
    report.ShortLeft = std::int64_t(shortLeft.size());
    return report;
  }

private:
  // Every free edge out of the band (of the tets lookAt accepts), sorted by
  // ratio (each once, with a tet that has it). An edge of a locked face never changes; a collapse needs a
  // free end.
  void OutOfBand(const std::function<bool(Index)>& lookAt, std::vector<SizedEdge>& longEdges,
    std::vector<SizedEdge>& shortEdges) const
  {
    std::vector<SizedEdge> all;
    for (Index t = 0; t < this->Mesh.NumberOfSlots(); ++t)
    {
      if (!this->Mesh.IsAlive(t) || (lookAt && !lookAt(t)))
      {
        continue;
      }
      const Tet& n = this->Mesh.Nodes(t);
      for (int e = 0; e < 6; ++e)
      {
        const EdgeKeyType key = EdgeKey(n, e);
        const double target = EdgeTarget(this->Size, key[0], key[1]);
        if (target <= 0.0)
        {
          continue;
        }
        const double ratio = Norm(this->Mesh.Point(key[0]) - this->Mesh.Point(key[1])) / target;
        const bool isLong = ratio > this->Options.SplitAbove && !this->Locked.IsLockedEdge(key);
        const bool isShort = ratio < this->Options.CollapseBelow &&
          !(this->Locked.IsLockedPoint(key[0]) && this->Locked.IsLockedPoint(key[1]));
        if (isLong || isShort)
        {
          all.push_back({ ratio, key[0], key[1], t });
        }
      }
    }
    std::sort(all.begin(), all.end());
    all.erase(std::unique(all.begin(), all.end(),
                [](const SizedEdge& x, const SizedEdge& y) { return x.A == y.A && x.B == y.B; }),
      all.end());
    for (const SizedEdge& e : all)
    {
      (e.Ratio > 1.0 ? longEdges : shortEdges).push_back(e);
    }
  }

  // A live tet with nodes a and b (the edge's seed when it still has them).
  Index TetWithEdge(const SizedEdge& e)
  {
    auto has = [&](Index t) {
      const Tet& n = this->Mesh.Nodes(t);
      return std::count(n.begin(), n.end(), e.A) + std::count(n.begin(), n.end(), e.B) == 2;
    };
    return this->Mesh.IsAlive(e.Seed) && has(e.Seed) ? e.Seed : kNoIndex;
  }

  // Splits or collapses edge e unless an edit of this sweep touched its nodes,
  // or it failed before and no node of the tets around its ends changed since.
  int TryEdge(const SizedEdge& e, bool isLong, SizeReport& report)
  {
    const Index seed = this->Busy[e.A] || this->Busy[e.B] ? kNoIndex : this->TetWithEdge(e);
    if (seed == kNoIndex || this->FailedBefore(e))
    {
      return 0;
    }
    const int made = isLong ? this->Split(e, seed, report) : this->Collapse(e, report);
    if (!made && this->Memory)
    {
      this->Memory->FailedAt[{ e.A, e.B }] = this->Memory->Stamp;
    }
    return made;
  }

  bool FailedBefore(const SizedEdge& e)
  {
    if (!this->Memory)
    {
      return false;
    }
    const auto failed = this->Memory->FailedAt.find({ e.A, e.B });
    if (failed == this->Memory->FailedAt.end())
    {
      return false;
    }
    std::vector<std::uint32_t>& stamp = this->Memory->NodeStamp;
    stamp.resize(this->Mesh.NumberOfPoints(), 0);
    this->Mark.resize(this->Mesh.NumberOfSlots(), 0);
    for (Index end : { e.A, e.B })
    {
      this->Mesh.VertexStar(end, this->Star, this->Mark);
      for (Index t : this->Star)
      {
        for (Index v : this->Mesh.Nodes(t))
        {
          if (stamp[v] > failed->second)
          {
            return false;
          }
        }
      }
    }
    return true;
  }

  int Split(const SizedEdge& e, Index seed, SizeReport& report)
  {
    RepairPlan plan;
    if (!PlanEdgeSplit(this->Mesh, RepairKind::SplitLong, e.A, e.B, seed, plan))
    {
      return 0;
    }
    const RepairOutcome outcome =
      EvaluateRepair(this->Mesh, plan, this->Locked, this->Region, this->Options.Quality, kNoDrop);
    const bool made = outcome.Refusal == RepairRefusal::None
      ? this->NoMoreDegenerate(plan, plan.Cavity, outcome.NewTets) &&
        this->Make(plan, plan.Cavity, outcome.NewTets, outcome.Parents)
      : outcome.Refusal == RepairRefusal::LowersQuality && this->WithReconnection(plan, outcome, kNewNode);
    report.Splits += made;
    return made;
  }

  // A split or collapse that lowers the quality alone, made when it and the
  // reconnection of its neighbourhood together raise it (LocalCopy.h).
  bool WithReconnection(const RepairPlan& plan, const RepairOutcome& outcome, Index keep)
  {
    if (!this->Options.ReconnectChanges)
    {
      return false;
    }
    ReconnectionOptions reconnection = this->Options.Reconnection;
    reconnection.Quality = this->Options.Quality;
    const LocalResult local =
      RepairWithReconnection(this->Mesh, plan, outcome, this->Region, this->Options.Quality, reconnection);
    return local.Improved && (keep == kNewNode || this->NoLongEdges(keep, local.Added)) &&
      this->NoMoreDegenerate(plan, local.Removed, local.Added) &&
      this->Make(plan, local.Removed, local.Added, local.Parents);
  }

  int Collapse(const SizedEdge& e, SizeReport& report)
  {
    // Either end may go (not a locked one); the other stays where it is, so
    // no existing node moves. The better of the two is made.
    RepairPlan best, lowering;
    RepairOutcome bestOutcome, loweringOutcome;
    bestOutcome.NewQuality = loweringOutcome.NewQuality = kInvalidTetQuality;
    for (const auto& [keep, remove] : { std::pair{ e.A, e.B }, std::pair{ e.B, e.A } })
    {
      if (this->Locked.IsLockedPoint(remove))
      {
        continue;
      }
      RepairPlan plan = PlanEdgeCollapse(this->Mesh, RepairKind::CollapseShort, keep, remove, false);
      RepairOutcome outcome =
        EvaluateRepair(this->Mesh, plan, this->Locked, this->Region, this->Options.Quality, kNoDrop);
      const bool fits = outcome.Refusal == RepairRefusal::None || outcome.Refusal == RepairRefusal::LowersQuality;
      if (!fits || !this->NoLongEdges(keep, outcome.NewTets))
      {
        continue;
      }
      const bool alone = outcome.Refusal == RepairRefusal::None;
      RepairPlan& chosen = alone ? best : lowering;
      RepairOutcome& chosenOutcome = alone ? bestOutcome : loweringOutcome;
      if (outcome.NewQuality > chosenOutcome.NewQuality && this->NoMoreDegenerate(plan, plan.Cavity, outcome.NewTets))
      {
        chosen = std::move(plan);
        chosenOutcome = std::move(outcome);
      }
    }
    if (best.Kind != RepairKind::None)
    {
      if (!this->Make(best, best.Cavity, bestOutcome.NewTets, bestOutcome.Parents))
      {
        return 0;
      }
      ++report.Collapses;
      return 1;
    }
    if (lowering.Kind == RepairKind::None || !this->WithReconnection(lowering, loweringOutcome, lowering.Centre))
    {
      return 0;
    }
    ++report.Collapses;
    return 1;
  }

  // A collapse must not make an edge the next split would cut again.
  bool NoLongEdges(Index keep, const std::vector<Tet>& tets) const
  {
    for (const Tet& n : tets)
    {
      for (Index x : n)
      {
        if (x != keep &&
          Norm(this->Mesh.Point(x) - this->Mesh.Point(keep)) > this->Options.SplitAbove * EdgeTarget(this->Size, x, keep))
        {
          return false;
        }
      }
    }
    return true;
  }

  bool NoMoreDegenerate(const RepairPlan& plan, const std::vector<Index>& removed, const std::vector<Tet>& added) const
  {
    return CountDegenerate(this->Mesh, added, &plan, this->Options.Thresholds) <=
      CountDegenerate(this->Mesh, removed, this->Options.Thresholds);
  }

  bool Make(const RepairPlan& plan, const std::vector<Index>& removed, const std::vector<Tet>& added,
    const std::vector<Index>& parents)
  {
    Index centre = kNoIndex;
    const std::vector<Index> slots = ApplyTrackedRepair(
      this->Mesh, plan, removed, added, parents, this->Region, this->Origin, this->Repair, centre);
    if (slots.empty())
    {
      return false;
    }
    if (plan.Moves)
    {
      this->Events.push_back({ centre, plan.Source });
      ReplayEvents(this->Size, this->Mesh.NumberOfPoints(), this->Events, this->Events.size() - 1);
    }
    this->Deleted.insert(this->Deleted.end(), plan.Deleted.begin(), plan.Deleted.end());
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
        this->Busy[v] = 1;
        this->Changed(v);
      }
    }
    for (Index v : plan.Deleted)
    {
      this->Busy[v] = 1;
    }
    for (Index s : removed)
    {
      for (Index v : this->Mesh.Nodes(s)) // (a freed slot keeps its nodes)
      {
        this->Busy[v] = 1;
      }
    }
    return true;
  }

  TetMesh& Mesh;
  const LockedFaceSet& Locked;
  std::vector<std::int64_t>& Region;
  std::vector<Index>& Origin;
  std::vector<std::uint8_t>& Repair;
  std::vector<double>& Size;
  std::vector<PointEvent>& Events;
  std::vector<Index>& Deleted;
  const SizeOptions& Options;
  void Changed(Index v)
  {
    if (this->Memory)
    {
      this->Memory->NodeStamp.resize(this->Mesh.NumberOfPoints(), 0);
      this->Memory->NodeStamp[v] = this->Memory->Stamp;
    }
  }

  std::vector<char> Busy; ///< per node: an edit of this sweep touched it
  SizeMemory* Memory = nullptr;
  std::vector<Index> Star; ///< scratch space of VertexStar
  std::vector<char> Mark;
};
} // namespace

SizeReport AdaptSize(TetMesh& mesh, const LockedFaceSet& locked, std::vector<std::int64_t>& region,
  std::vector<Index>& origin, std::vector<std::uint8_t>& repair, std::vector<double>& size,
  std::vector<PointEvent>& events, std::vector<Index>& deleted, const SizeOptions& options)
{
  return Sizer(mesh, locked, region, origin, repair, size, events, deleted, options).Run();
}
} // namespace localremesh
