#include "Size/SizeRule.h"

#include "Base/TetTopology.h"
#include "Quality/QualityObjective.h"
#include "Repair/LocalCopy.h"
#include "Size/TargetSize.h"

#include <algorithm>
#include <cmath>

namespace localremesh
{
namespace
{
/// A size change may keep the minimum quality of the tets it replaces
/// (EvaluateRepair's "must rise by more than" with a margin just below zero),
/// unlike a repair, which must raise it.
constexpr double kNoDrop = -1e-12;
} // namespace

RepairOutcome SizeRule::Evaluate(const RepairPlan& plan) const
{
  RepairOutcome outcome =
    EvaluateRepair(this->Tracked, plan, this->Locked, this->Options.Quality, kNoDrop);
  if (outcome.Refusal == RepairRefusal::LowersQuality && this->AllEdgesInBand(plan, outcome.Added) &&
    this->AboveAround(plan, outcome.NewQuality))
  {
    outcome.Refusal = RepairRefusal::None;
  }
  return outcome;
}

bool SizeRule::AboveAround(const RepairPlan& plan, double quality) const
{
  for (Index t : plan.Cavity)
  {
    for (int f = 0; f < 4; ++f)
    {
      const Index n = this->Mesh.Neighbour(t, f);
      if (n == kNoIndex || std::binary_search(plan.Cavity.begin(), plan.Cavity.end(), n))
      {
        continue;
      }
      const Tet& x = this->Mesh.Nodes(n);
      const double around = TetObjective(this->Options.Quality, this->Mesh.Point(x[0]), this->Mesh.Point(x[1]),
        this->Mesh.Point(x[2]), this->Mesh.Point(x[3]));
      if (quality > around)
      {
        return true;
      }
    }
  }
  return false;
}

bool SizeRule::NoLongEdges(Index keep, const RepairPlan& plan) const
{
  std::vector<Tet> tets;
  for (Index t : plan.Cavity)
  {
    const Tet& n = this->Mesh.Nodes(t);
    if (std::find(n.begin(), n.end(), keep) == n.end())
    {
      tets.push_back(n);
    }
  }
  return this->NoLongEdges(keep, tets);
}

bool SizeRule::NoLongEdges(Index keep, const std::vector<Tet>& tets) const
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

bool SizeRule::NoMoreDegenerate(const RepairPlan& plan, const CavityEdit& edit) const
{
  if (this->Options.Quality == Objective::EAS && edit.NewQuality >= this->Options.Thresholds.EAS)
  {
    return true;
  }
  return CountDegenerate(this->Mesh, edit.Added, &plan, this->Options.Thresholds) <=
    CountDegenerate(this->Mesh, edit.Removed, this->Options.Thresholds);
}

bool SizeRule::AllEdgesInBand(const RepairPlan& plan, const std::vector<Tet>& tets) const
{
  double newTarget = 0.0;
  for (int k = 0; k < plan.Source.Size; ++k)
  {
    newTarget += plan.Source.Weights[k] * this->Size[plan.Source.Nodes[k]];
  }
  auto point = [&](Index v) { return v == kNewNode ? plan.Position : this->Mesh.Point(v); };
  auto target = [&](Index v) { return v == kNewNode ? newTarget : this->Size[v]; };
  for (const Tet& n : tets)
  {
    for (int e = 0; e < 6; ++e)
    {
      const Index a = n[kTetEdges[e][0]], b = n[kTetEdges[e][1]];
      const double ratio = Norm(point(a) - point(b)) / (0.5 * (target(a) + target(b)));
      if (ratio > this->Options.SplitAbove || ratio < this->Options.CollapseBelow)
      {
        return false;
      }
    }
  }
  return true;
}

void SizeRule::WithReconnection(const SizedEdge& e, SizeChange& change, const RepairOutcome& outcome, Index keep) const
{
  if (!this->Options.ReconnectChanges ||
    (this->Memory && this->Memory->ReconnectionFailed.count({ e.A, e.B })))
  {
    return;
  }
  change.Reconnected = true;
  ReconnectionOptions reconnection = this->Options.Reconnection;
  reconnection.Quality = this->Options.Quality;
  CavityEdit local =
    RepairWithReconnection(this->Tracked, change.Plan, outcome, reconnection, { this->Options.Quality, CopyReach::TetsToLift });
  if (!local.Empty() && (keep == kNewNode || this->NoLongEdges(keep, local.Added)) &&
    this->NoMoreDegenerate(change.Plan, local))
  {
    change.Edit = std::move(local);
  }
}
} // namespace localremesh
