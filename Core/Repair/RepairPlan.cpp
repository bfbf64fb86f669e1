#include "Repair/RepairPlan.h"

#include "Base/ThreadScratch.h"

namespace localremesh
{
bool AddEdgeRing(const TetMesh& mesh, Index a, Index b, Index seed, std::vector<Index>& cavity)
{
  TetMesh::EdgeRing ring;
  if (!mesh.GetEdgeRing(a, b, seed, ring) || !ring.Closed)
  {
    return false;
  }
  cavity.insert(cavity.end(), ring.Ring.begin(), ring.Ring.end());
  return true;
}

void AddNodeStar(const TetMesh& mesh, Index v, std::vector<Index>& cavity)
{
  static const ScratchSlot<std::vector<Index>> starSlot;
  auto& star = starSlot.Get();
  static const ScratchSlot<std::vector<char>> markSlot;
  auto& mark = markSlot.Get();
  mark.resize(mesh.NumberOfSlots(), 0);
  mesh.VertexStar(v, star, mark);
  cavity.insert(cavity.end(), star.begin(), star.end());
}

bool PlanEdgeSplit(const TetMesh& mesh, EditKind kind, std::array<Index, 2> ends, Index seed, RepairPlan& plan)
{
  const auto [a, b] = ends;
  plan = RepairPlan();
  plan.Kind = kind;
  plan.Moves = true;
  plan.Position = Lerp(mesh.Point(a), mesh.Point(b), 0.5);
  plan.Source = PointSource::OnEdge(a, b, 0.5);
  if (!AddEdgeRing(mesh, a, b, seed, plan.Cavity))
  {
    return false;
  }
  SortUnique(plan.Cavity);
  return true;
}

RepairPlan PlanEdgeCollapse(const TetMesh& mesh, EditKind kind, Index keep, Index remove, bool toMidpoint)
{
  RepairPlan plan;
  plan.Kind = kind;
  plan.Centre = keep;
  AddNodeStar(mesh, remove, plan.Cavity);
  if (toMidpoint)
  {
    AddNodeStar(mesh, keep, plan.Cavity);
    plan.Moves = true;
    plan.Source = PointSource::OnEdge(keep, remove, 0.5);
    plan.Position = Lerp(mesh.Point(keep), mesh.Point(remove), 0.5);
  }
  SortUnique(plan.Cavity);
  plan.Deleted = { remove };
  return plan;
}
} // namespace localremesh
