#include "Repair/RepairComparison.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace localremesh
{
RepairComparison CompareRepairs(const TrackedMesh& tracked, const RatedTet& tet, const LockedFaceSet& locked,
  Objective objective, BreakPoint breakPoint)
{
  const TetMesh& mesh = tracked.Mesh;
  const Index t = tet.Slot;
  auto quality = [&](Index s) {
    const Tet& n = mesh.Nodes(s);
    return TetObjective(objective, mesh.Point(n[0]), mesh.Point(n[1]), mesh.Point(n[2]), mesh.Point(n[3]));
  };
  std::vector<std::pair<RepairPlan, RepairOutcome>> tried;
  std::vector<Index> all;
  for (int kind = 1; kind <= 4; ++kind)
  {
    for (RepairPlan& plan : PlanRepairs(mesh, tet, EditKind(kind), breakPoint, locked))
    {
      RepairOutcome outcome = EvaluateRepair(tracked, plan, locked, objective);
      if (outcome.Refusal == RepairRefusal::None || outcome.Refusal == RepairRefusal::LowersQuality)
      {
        all.insert(all.end(), plan.Cavity.begin(), plan.Cavity.end());
        tried.emplace_back(std::move(plan), std::move(outcome));
      }
    }
  }
  SortUnique(all);
  all.push_back(t); // (so that Before is the tet's own quality when nothing fits)
  RepairComparison result;
  result.After.fill(std::numeric_limits<double>::quiet_NaN());
  result.Before = kAboveEveryObjective;
  for (Index s : all)
  {
    result.Before = std::min(result.Before, quality(s));
  }
  for (const auto& [plan, outcome] : tried)
  {
    double after = outcome.NewQuality;
    for (Index s : all)
    {
      if (!std::binary_search(plan.Cavity.begin(), plan.Cavity.end(), s))
      {
        after = std::min(after, quality(s));
      }
    }
    double& best = result.After[int(plan.Kind)];
    best = std::isnan(best) ? after : std::max(best, after);
  }
  return result;
}
} // namespace localremesh
