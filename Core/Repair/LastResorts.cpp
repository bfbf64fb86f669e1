#include "Repair/LastResorts.h"

#include "Base/TetTopology.h"
#include "Base/ThreadScratch.h"
#include "Mesh/TetLocation.h"
#include "Repair/CavityStar.h"
#include "Repair/NodePlacement.h"

#include <algorithm>
#include <cmath>

namespace localremesh
{
namespace
{
// Calls f(v, star of v, nodes v shares an edge with) for each free node v of tet t.
template <class F>
void ForEachFreeNode(const TetMesh& mesh, Index t, const LockedFaceSet& locked, F f)
{
  std::vector<Index> star, neighbours;
  static const ScratchSlot<std::vector<char>> markSlot;
  auto& mark = markSlot.Get(); // all 0 between uses
  mark.resize(mesh.NumberOfSlots(), 0);
  for (Index v : mesh.Nodes(t))
  {
    if (locked.IsLockedPoint(v))
    {
      continue;
    }
    mesh.VertexStar(v, star, mark);
    neighbours.clear();
    for (Index s : star)
    {
      neighbours.insert(neighbours.end(), mesh.Nodes(s).begin(), mesh.Nodes(s).end());
    }
    SortUnique(neighbours);
    neighbours.erase(std::find(neighbours.begin(), neighbours.end(), v));
    SortUnique(star);
    f(v, star, neighbours);
  }
}
} // namespace

std::vector<RepairPlan> CollapsePlans(const TetMesh& mesh, Index t, const LockedFaceSet& locked)
{
  std::vector<RepairPlan> plans;
  // toward every node it shares an edge with: one outside the tet keeps a flat
  // tet's base face (on the boundary, say) where it is
  ForEachFreeNode(mesh, t, locked, [&](Index remove, const auto& star, const auto& neighbours) {
    RepairPlan plan; // PlanEdgeCollapse(mesh, TypeIII, keep, remove, false), its star walked once
    plan.Kind = EditKind::TypeIII;
    plan.Cavity = star;
    plan.Deleted = { remove };
    for (Index keep : neighbours)
    {
      plan.Centre = keep;
      plans.push_back(plan);
    }
  });
  return plans;
}

bool PlaceCentre(const TetMesh& mesh, RepairPlan& plan, Objective objective)
{
  CavityEdit star;
  std::vector<CavityFace> dropped;
  StarTets(mesh, CavityBoundary(mesh, plan.Cavity), plan.Centre, star, dropped);
  const std::vector<Tet>& tets = star.Added;
  if (!dropped.empty() || BestPosition(mesh, tets, plan.Centre, objective, plan.Position) == kInvalidTetQuality)
  {
    return false;
  }
  std::vector<Tet> old;
  for (Index s : plan.Cavity)
  {
    old.push_back(mesh.Nodes(s));
  }
  plan.Source = InTet(mesh, old[ContainingTet(mesh, old, plan.Position)], plan.Position);
  return true;
}

std::vector<RepairPlan> SplitPlans(const TetMesh& mesh, Index t, const LockedFaceSet& locked, Objective objective,
  const ParallelForFunction& parallelFor)
{
  std::array<RepairPlan, 6> edges; // from the midpoint to the best point
  std::array<bool, 6> placed{};
  const Tet& n = mesh.Nodes(t);
  // (one search per edge, each on its own: in parallel, kept in edge order)
  RunParallel(parallelFor, 6, [&](std::int64_t begin, std::int64_t end) {
    for (int e = int(begin); e < int(end); ++e)
    {
      placed[e] = !locked.IsLockedEdge(EdgeKey(n, e)) &&
        PlanEdgeSplit(mesh, EditKind::Insertion, { n[kTetEdges[e][0]], n[kTetEdges[e][1]] }, t, edges[e]) &&
        PlaceCentre(mesh, edges[e], objective);
    }
  });
  std::vector<RepairPlan> plans;
  for (int e = 0; e < 6; ++e)
  {
    if (placed[e])
    {
      plans.push_back(std::move(edges[e]));
    }
  }
  return plans;
}

std::vector<RepairPlan> RelocationPlans(
  const TetMesh& mesh, Index t, const LockedFaceSet& locked, Objective objective, bool alongEdges)
{
  std::vector<RepairPlan> plans;
  ForEachFreeNode(mesh, t, locked, [&](Index v, const auto& star, const auto& neighbours) {
    RepairPlan plan;
    plan.Kind = EditKind::Relocation;
    plan.Cavity = star;
    plan.Centre = v;
    plan.Moves = true;
    for (std::size_t i = 0; alongEdges && i < neighbours.size(); ++i)
    {
      for (double step : kRelocationSteps)
      {
        plan.Source = PointSource::OnEdge(v, neighbours[i], step);
        plan.Position = Lerp(mesh.Point(v), mesh.Point(neighbours[i]), step);
        plans.push_back(plan);
      }
    }
    plan.Position = mesh.Point(v);
    if (PlaceCentre(mesh, plan, objective))
    {
      plans.push_back(std::move(plan));
    }
  });
  return plans;
}
} // namespace localremesh
