#include "Repair/RepairApply.h"

#include <algorithm>

namespace localremesh
{
std::vector<Index> ApplyRepair(TrackedMesh& mesh, const RepairPlan& plan, const CavityEdit& edit)
{
  const Index centre = plan.Centre == kNewNode ? mesh.Mesh.AddPoint(plan.Position) : plan.Centre;
  CavityEdit made = edit;
  for (Tet& t : made.Added)
  {
    std::replace(t.begin(), t.end(), kNewNode, centre);
  }
  const std::vector<Index> slots = mesh.Apply(made, plan.Kind);
  if (slots.empty())
  {
    return slots;
  }
  if (plan.Moves)
  {
    mesh.Mesh.SetPoint(centre, plan.Position);
    mesh.Events.push_back({ centre, plan.Source });
  }
  mesh.Deleted.insert(mesh.Deleted.end(), plan.Deleted.begin(), plan.Deleted.end());
  return slots;
}
} // namespace localremesh
