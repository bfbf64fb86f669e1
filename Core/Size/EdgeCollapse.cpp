#include "Size/EdgeCollapse.h"

#include <utility>

namespace localremesh
{
SizeChange CollapseShortEdge(const SizeRule& rule, const SizedEdge& e)
{
  // Either end may go (not a locked one); the other stays where it is, so
  // no existing node moves. The better of the two is made.
  RepairPlan best, lowering;
  RepairOutcome bestOutcome, loweringOutcome;
  bestOutcome.NewQuality = loweringOutcome.NewQuality = kInvalidTetQuality;
  for (const auto& [keep, remove] : { std::pair{ e.A, e.B }, std::pair{ e.B, e.A } })
  {
    if (rule.Locked.IsLockedPoint(remove))
    {
      continue;
    }
    RepairPlan plan = PlanEdgeCollapse(rule.Mesh, EditKind::CollapseShort, keep, remove, false);
    if (!rule.NoLongEdges(keep, plan)) // (the cheaper test first)
    {
      continue;
    }
    RepairOutcome outcome = rule.Evaluate(plan);
    const bool fits = outcome.Refusal == RepairRefusal::None || outcome.Refusal == RepairRefusal::LowersQuality;
    if (!fits)
    {
      continue;
    }
    const bool alone = outcome.Refusal == RepairRefusal::None;
    RepairPlan& chosen = alone ? best : lowering;
    RepairOutcome& chosenOutcome = alone ? bestOutcome : loweringOutcome;
    if (outcome.NewQuality > chosenOutcome.NewQuality && rule.NoMoreDegenerate(plan, outcome))
    {
      chosen = std::move(plan);
      chosenOutcome = std::move(outcome);
    }
  }
  SizeChange change;
  if (best.Kind != EditKind::None)
  {
    change.Plan = std::move(best);
    change.Edit = std::move(bestOutcome);
  }
  else if (lowering.Kind != EditKind::None)
  {
    const Index keep = lowering.Centre;
    change.Plan = std::move(lowering);
    rule.WithReconnection(e, change, loweringOutcome, keep);
  }
  return change;
}
} // namespace localremesh
