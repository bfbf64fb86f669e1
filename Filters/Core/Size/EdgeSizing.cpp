#include "EdgeSizing.h"

#include "Size/TargetSize.h"
#include "TetTopology.h"

#include <algorithm>
#include <cmath>

namespace localremesh
{
namespace
{
/// A change must not lower the minimum quality of the tets it replaces (the
/// issue's rule for size changes: equal is allowed, which EvaluateRepair's
/// "must rise by more than" expresses with a margin just below zero).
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
      Deleted(deleted), Options(options)
  {
  }

  SizeReport Run()
  {
    SizeReport report;
    for (int sweep = 0; sweep < this->Options.MaxSweeps; ++sweep)
    {
      std::vector<SizedEdge> longEdges, shortEdges;
      this->OutOfBand(longEdges, shortEdges);
      report.LongLeft = std::int64_t(longEdges.size());
      report.ShortLeft = std::int64_t(shortEdges.size());
      this->Busy.assign(this->Mesh.NumberOfPoints(), 0);
      std::int64_t made = 0;
      // longest first, then shortest first: the worst size errors get the first choice
      for (auto e = longEdges.rbegin(); e != longEdges.rend(); ++e)
      {
        made += this->Split(*e, report);
      }
      for (const SizedEdge& e : shortEdges)
      {
        made += this->Collapse(e, report);
      }
      if (made == 0)
      {
        break;
      }
      std::vector<SizedEdge> longAfter, shortAfter;
      this->OutOfBand(longAfter, shortAfter);
      report.LongLeft = std::int64_t(longAfter.size());
      report.ShortLeft = std::int64_t(shortAfter.size());
    }
    return report;
  }

private:
  // Every free edge out of the band, sorted by ratio (each once, with a tet
  // that has it). An edge of a locked face never changes; a collapse needs a
  // free end.
  void OutOfBand(std::vector<SizedEdge>& longEdges, std::vector<SizedEdge>& shortEdges) const
  {
    std::vector<SizedEdge> all;
    for (Index t = 0; t < this->Mesh.NumberOfSlots(); ++t)
    {
      if (!this->Mesh.IsAlive(t))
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

  bool Free(const SizedEdge& e) const { return !this->Busy[e.A] && !this->Busy[e.B]; }

  int Split(const SizedEdge& e, SizeReport& report)
  {
    const Index seed = this->Free(e) ? this->TetWithEdge(e) : kNoIndex;
    RepairPlan plan;
    if (seed == kNoIndex || !PlanEdgeSplit(this->Mesh, RepairKind::SplitLong, e.A, e.B, seed, plan))
    {
      return 0;
    }
    const RepairOutcome outcome =
      EvaluateRepair(this->Mesh, plan, this->Locked, this->Region, this->Options.Quality, kNoDrop);
    if (outcome.Refusal != RepairRefusal::None || !this->NoMoreDegenerate(plan, outcome))
    {
      return 0;
    }
    if (!this->Make(plan, outcome))
    {
      return 0;
    }
    ++report.Splits;
    return 1;
  }

  int Collapse(const SizedEdge& e, SizeReport& report)
  {
    if (!this->Free(e) || this->TetWithEdge(e) == kNoIndex)
    {
      return 0;
    }
    // Either end may go (not a locked one); the other stays where it is, so
    // no existing node moves. The better of the two is made.
    RepairPlan best;
    RepairOutcome bestOutcome;
    bestOutcome.NewQuality = kInvalidTetQuality;
    for (const auto& [keep, remove] : { std::pair{ e.A, e.B }, std::pair{ e.B, e.A } })
    {
      if (this->Locked.IsLockedPoint(remove))
      {
        continue;
      }
      RepairPlan plan = PlanEdgeCollapse(this->Mesh, RepairKind::CollapseShort, keep, remove, false);
      RepairOutcome outcome =
        EvaluateRepair(this->Mesh, plan, this->Locked, this->Region, this->Options.Quality, kNoDrop);
      if (outcome.Refusal == RepairRefusal::None && outcome.NewQuality > bestOutcome.NewQuality &&
        this->NoLongEdges(keep, outcome) && this->NoMoreDegenerate(plan, outcome))
      {
        best = std::move(plan);
        bestOutcome = std::move(outcome);
      }
    }
    if (best.Kind == RepairKind::None || !this->Make(best, bestOutcome))
    {
      return 0;
    }
    ++report.Collapses;
    return 1;
  }

  // A collapse must not make an edge the next split would cut again.
  bool NoLongEdges(Index keep, const RepairOutcome& outcome) const
  {
    for (const Tet& n : outcome.NewTets)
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

  bool NoMoreDegenerate(const RepairPlan& plan, const RepairOutcome& outcome) const
  {
    return CountDegenerate(this->Mesh, outcome.NewTets, &plan, this->Options.Thresholds) <=
      CountDegenerate(this->Mesh, plan.Cavity, this->Options.Thresholds);
  }

  bool Make(const RepairPlan& plan, const RepairOutcome& outcome)
  {
    Index centre = kNoIndex;
    const std::vector<Index> slots = ApplyTrackedRepair(this->Mesh, plan, plan.Cavity, outcome.NewTets,
      outcome.Parents, this->Region, this->Origin, this->Repair, centre);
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
    for (Index s : slots)
    {
      for (Index v : this->Mesh.Nodes(s))
      {
        this->Busy[v] = 1;
      }
    }
    for (Index v : plan.Deleted)
    {
      this->Busy[v] = 1;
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
  std::vector<char> Busy; ///< per node: an edit of this sweep touched it
};
} // namespace

SizeReport AdaptSize(TetMesh& mesh, const LockedFaceSet& locked, std::vector<std::int64_t>& region,
  std::vector<Index>& origin, std::vector<std::uint8_t>& repair, std::vector<double>& size,
  std::vector<PointEvent>& events, std::vector<Index>& deleted, const SizeOptions& options)
{
  return Sizer(mesh, locked, region, origin, repair, size, events, deleted, options).Run();
}
} // namespace localremesh
