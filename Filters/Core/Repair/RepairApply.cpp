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
std::vector<Index> ApplyTrackedRepair(TetMesh& mesh, const RepairPlan& plan, const std::vector<Index>& cavity,
  const std::vector<Tet>& tets, const std::vector<Index>& parents, std::vector<std::int64_t>& region,
  std::vector<Index>& origin, std::vector<std::uint8_t>& repair, Index& centre)
{
  SlotInheritance inherited(parents, region, origin);
  const std::vector<Index> slots = ApplyRepair(mesh, plan, cavity, tets, centre);
  inherited.Pass(mesh, slots, plan.Kind, region, origin, repair);
  return slots;
}

SlotInheritance::SlotInheritance(const std::vector<Index>& parents, const std::vector<std::int64_t>& region,
  const std::vector<Index>& origin)
  : Region(region.empty() || parents.empty() ? 0 : region[parents.front()])
{
  for (Index parent : parents)
  {
    this->Origin.push_back(origin[parent]);
  }
}

void SlotInheritance::Pass(const TetMesh& mesh, const std::vector<Index>& slots, EditKind kind,
  std::vector<std::int64_t>& region, std::vector<Index>& origin, std::vector<std::uint8_t>& repair) const
{
  const Index n = mesh.NumberOfSlots();
  origin.resize(n);
  repair.resize(n, 0);
  if (!region.empty())
  {
    region.resize(n);
  }
  for (std::size_t i = 0; i < slots.size(); ++i)
  {
    origin[slots[i]] = this->Origin[i];
    repair[slots[i]] = static_cast<std::uint8_t>(kind);
    if (!region.empty())
    {
      region[slots[i]] = this->Region;
    }
  }
}
} // namespace localremesh
