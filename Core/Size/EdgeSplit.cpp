#include "Size/EdgeSplit.h"

#include "Repair/LastResorts.h"

#include <utility>

namespace localremesh
{
namespace
{
// Beyond the paper (SizeOptions::PlaceNewNodes): a split that lowers the
// local minimum at the midpoint, with its new node where its tets' smallest
// objective is largest, when that fits or at least lowers the minimum less.
void Place(const SizeRule& rule, RepairPlan& plan, RepairOutcome& outcome)
{
  if (!rule.Options.PlaceNewNodes || outcome.Refusal != RepairRefusal::LowersQuality)
  {
    return;
  }
  RepairPlan placed = plan;
  if (!PlaceCentre(rule.Mesh, placed, rule.Options.Quality))
  {
    return;
  }
  RepairOutcome there = rule.Evaluate(placed);
  if (there.Refusal == RepairRefusal::None ||
    (there.Refusal == RepairRefusal::LowersQuality && there.NewQuality > outcome.NewQuality))
  {
    plan = std::move(placed);
    outcome = std::move(there);
  }
}
} // namespace

SizeChange SplitLongEdge(const SizeRule& rule, const SizedEdge& e, Index seed)
{
  SizeChange change;
  if (!PlanEdgeSplit(rule.Mesh, EditKind::SplitLong, { e.A, e.B }, seed, change.Plan))
  {
    return change;
  }
  RepairOutcome outcome = rule.Evaluate(change.Plan);
  Place(rule, change.Plan, outcome);
  if (outcome.Refusal == RepairRefusal::None)
  {
    if (rule.NoMoreDegenerate(change.Plan, outcome))
    {
      change.Edit = std::move(outcome);
    }
    return change;
  }
  if (outcome.Refusal == RepairRefusal::LowersQuality)
  {
    rule.WithReconnection(e, change, outcome, kNewNode);
  }
  return change;
}
} // namespace localremesh
