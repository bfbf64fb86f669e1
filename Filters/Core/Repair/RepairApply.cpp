#include "Repair/RepairApply.h"

#include <algorithm>

namespace localremesh
{
std::vector<Index> ApplyRepair(TetMesh& mesh, const RepairPlan& plan, const std::vector<Index>& cavity,
  const std::vector<Tet>& newTets, Index& centre)
{
  centre = plan.Centre == kNewNode ? mesh.AddPoint(plan.Position) : plan.Centre;
  std::vector<Tet> tets = newTets;
  for (Tet& t : tets)
  {
    std::replace(t.begin(), t.end(), kNewNode, centre);
  }
  const std::vector<Index> slots = mesh.ReplaceTets(cavity, tets, false, nullptr, plan.ReshapesBoundary);
  if (slots.empty())
  {
    return {};
  }
  if (plan.Moves)
  {
    mesh.SetPoint(centre, plan.Position);
  }
  return slots;
}

std::vector<Index> ApplyTrackedRepair(TrackedMesh& mesh, const RepairPlan& plan, const std::vector<Index>& cavity,
  const std::vector<Tet>& tets, const std::vector<Index>& parents)
{
  const SlotInheritance inherited(parents, mesh);
  Index centre = kNoIndex;
  const std::vector<Index> slots = ApplyRepair(mesh.Mesh, plan, cavity, tets, centre);
  if (slots.empty())
  {
    return slots;
  }
  inherited.Pass(mesh, slots, plan.Kind);
  if (plan.Moves)
  {
    mesh.Events.push_back({ centre, plan.Source });
  }
  mesh.Deleted.insert(mesh.Deleted.end(), plan.Deleted.begin(), plan.Deleted.end());
  return slots;
}

SlotInheritance::SlotInheritance(const std::vector<Index>& parents, const TrackedMesh& mesh)
  : Region(mesh.Regions.empty() || parents.empty() ? 0 : mesh.Regions[parents.front()])
{
  for (Index parent : parents)
  {
    this->Origin.push_back(mesh.Origin[parent]);
  }
}

void SlotInheritance::Pass(TrackedMesh& mesh, const std::vector<Index>& slots, EditKind kind) const
{
  const Index n = mesh.Mesh.NumberOfSlots();
  mesh.Origin.resize(n);
  mesh.CoverSlots();
  if (!mesh.Regions.empty())
  {
    mesh.Regions.resize(n);
  }
  for (std::size_t i = 0; i < slots.size(); ++i)
  {
    mesh.Origin[slots[i]] = this->Origin[i];
    mesh.Kind[slots[i]] = static_cast<std::uint8_t>(kind);
    if (!mesh.Regions.empty())
    {
      mesh.Regions[slots[i]] = this->Region;
    }
  }
}
} // namespace localremesh
