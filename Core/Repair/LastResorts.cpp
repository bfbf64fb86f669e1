#include "Repair/LastResorts.h"

#include "Base/TetTopology.h"
#include "Base/ThreadScratch.h"
#include "Mesh/TetLocation.h"
#include "Repair/CavityStar.h"
#include "Repair/NodePlacement.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <utility>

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

CentrePlacer::CentrePlacer(
  Objective objective, ParallelForFunction parallelFor, CavityMemory<Placement>* memory, const EditStamps* stamps)
  : Quality(objective)
  , ParallelFor(std::move(parallelFor))
  , Memory(stamps ? memory : nullptr)
  , Stamps(stamps)
{
}

std::vector<char> CentrePlacer::Place(const TetMesh& mesh, std::vector<RepairPlan>& plans)
{
  std::vector<char> placed(plans.size(), 0), known(plans.size(), 0);
  for (std::size_t i = 0; i < plans.size() && this->Memory; ++i)
  {
    if (const Placement* p = this->Memory->Find(mesh, plans[i], *this->Stamps))
    {
      known[i] = 1;
      placed[i] = p->Placed;
      plans[i].Position = p->Position;
      plans[i].Source = p->Source;
    }
  }
  std::vector<RepairPlan> unplaced = plans; // (the plans as asked: the memory's keys)
  // (one search per plan, each on its own: in parallel, kept in order)
  RunParallel(this->ParallelFor, std::int64_t(plans.size()), [&](std::int64_t begin, std::int64_t end) {
    for (std::int64_t i = begin; i < end; ++i)
    {
      placed[i] = known[i] ? placed[i] : PlaceCentre(mesh, plans[i], this->Quality);
    }
  });
  for (std::size_t i = 0; i < plans.size() && this->Memory; ++i)
  {
    if (!known[i])
    {
      this->Memory->Remember(unplaced[i], *this->Stamps, { placed[i] != 0, plans[i].Position, plans[i].Source });
    }
  }
  return placed;
}

std::vector<RepairPlan> SplitPlans(const TetMesh& mesh, Index t, const LockedFaceSet& locked, CentrePlacer& placer)
{
  std::vector<RepairPlan> edges; // from the midpoint to the best point
  const Tet& n = mesh.Nodes(t);
  for (int e = 0; e < 6; ++e)
  {
    RepairPlan plan;
    if (!locked.IsLockedEdge(EdgeKey(n, e)) &&
      PlanEdgeSplit(mesh, EditKind::Insertion, { n[kTetEdges[e][0]], n[kTetEdges[e][1]] }, t, plan))
    {
      edges.push_back(std::move(plan));
    }
  }
  const std::vector<char> placed = placer.Place(mesh, edges);
  std::vector<RepairPlan> plans;
  for (std::size_t i = 0; i < edges.size(); ++i)
  {
    if (placed[i])
    {
      plans.push_back(std::move(edges[i]));
    }
  }
  return plans;
}

std::vector<RepairPlan> RelocationPlans(
  const TetMesh& mesh, Index t, const LockedFaceSet& locked, CentrePlacer& placer, bool alongEdges)
{
  std::vector<std::vector<RepairPlan>> steps; // of each free node
  std::vector<RepairPlan> best;               // to each free node's best point
  ForEachFreeNode(mesh, t, locked, [&](Index v, const auto& star, const auto& neighbours) {
    RepairPlan plan;
    plan.Kind = EditKind::Relocation;
    plan.Cavity = star;
    plan.Centre = v;
    plan.Moves = true;
    steps.emplace_back();
    for (std::size_t i = 0; alongEdges && i < neighbours.size(); ++i)
    {
      for (double step : kRelocationSteps)
      {
        plan.Source = PointSource::OnEdge(v, neighbours[i], step);
        plan.Position = Lerp(mesh.Point(v), mesh.Point(neighbours[i]), step);
        steps.back().push_back(plan);
      }
    }
    plan.Source = PointSource();
    plan.Position = mesh.Point(v);
    best.push_back(std::move(plan));
  });
  const std::vector<char> placed = placer.Place(mesh, best);
  std::vector<RepairPlan> plans;
  for (std::size_t i = 0; i < best.size(); ++i)
  {
    std::move(steps[i].begin(), steps[i].end(), std::back_inserter(plans));
    if (placed[i])
    {
      plans.push_back(std::move(best[i]));
    }
  }
  return plans;
}
} // namespace localremesh
