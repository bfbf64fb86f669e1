#include "LocalCopy.h"

#include <algorithm>
#include <unordered_map>

namespace localremesh
{
namespace
{
Tet Sorted(Tet t)
{
  std::sort(t.begin(), t.end());
  return t;
}
} // namespace

LocalResult RepairWithReconnection(const TetMesh& mesh, const RepairPlan& plan, const RepairOutcome& outcome,
  const std::vector<std::int64_t>& region, Objective objective, const ReconnectionOptions& reconnection)
{
  LocalResult result;
  // The tets the reconnection must lift: the plan's new tets at or below the
  // minimum it replaces (the others already keep the rule).
  auto point = [&](Index v) { return v == kNewNode ? plan.Position : mesh.Point(v); };
  std::vector<char> lowering(outcome.NewTets.size(), 0);
  for (std::size_t i = 0; i < outcome.NewTets.size(); ++i)
  {
    const Tet& n = outcome.NewTets[i];
    lowering[i] = TetObjective(objective, point(n[0]), point(n[1]), point(n[2]), point(n[3])) <= outcome.OldQuality;
  }
  // The neighbourhood: the cavity and every tet (of its region) at a node of a
  // tet to lift, which holds every edge ring and face pair of those tets.
  std::vector<Index> around = plan.Cavity, star;
  thread_local std::vector<char> mark; // all 0 between uses
  mark.resize(mesh.NumberOfSlots(), 0);
  for (std::size_t i = 0; i < outcome.NewTets.size(); ++i)
  {
    for (Index v : outcome.NewTets[i])
    {
      if (lowering[i] && v != kNewNode)
      {
        mesh.VertexStar(v, star, mark);
        around.insert(around.end(), star.begin(), star.end());
      }
    }
  }
  SortUnique(around);
  const std::int64_t cavityRegion = region.empty() ? 0 : region[plan.Cavity.front()];
  around.erase(std::remove_if(around.begin(), around.end(),
                 [&](Index t) { return !region.empty() && region[t] != cavityRegion; }),
    around.end());

  std::unordered_map<Index, Index> local;
  std::vector<Index> global;
  std::vector<Vec3> points;
  auto localId = [&](Index v) {
    if (v == kNewNode)
    {
      return kNewNode;
    }
    auto [it, added] = local.emplace(v, static_cast<Index>(global.size()));
    if (added)
    {
      global.push_back(v);
      points.push_back(mesh.Point(v));
    }
    return it->second;
  };
  std::vector<Tet> tets;
  for (Index t : around)
  {
    Tet n = mesh.Nodes(t);
    for (Index& v : n)
    {
      v = localId(v);
    }
    tets.push_back(n);
  }
  TetMesh copy(points, tets);
  if (!copy.BuildAdjacency().empty())
  {
    return result;
  }
  // the plan, in the copy's ids
  RepairPlan localPlan = plan;
  localPlan.Cavity.clear();
  for (Index t : plan.Cavity)
  {
    localPlan.Cavity.push_back(
      static_cast<Index>(std::lower_bound(around.begin(), around.end(), t) - around.begin()));
  }
  localPlan.Centre = localId(plan.Centre);
  RepairOutcome localOutcome = outcome;
  for (Tet& n : localOutcome.NewTets)
  {
    for (Index& v : n)
    {
      v = localId(v);
    }
  }
  Index centre = kNoIndex;
  const std::vector<Index> created = ApplyRepair(copy, localPlan, localPlan.Cavity, localOutcome.NewTets, centre);
  if (created.empty())
  {
    return result;
  }
  std::vector<std::int64_t> noRegion;
  std::vector<Index> origin(copy.NumberOfSlots(), 0);
  ReconnectionOptions options = reconnection;
  options.Progress = nullptr;
  options.ParallelFor = nullptr;
  options.TetCreated = nullptr;
  // Only the tets to lift are looked at first (the rest of the copy is as
  // reconnected as the mesh), and only up to the minimum to beat: the local
  // Reconnect after the stage raises the rest (Local Remesh's driver).
  std::vector<char> toLift(copy.NumberOfSlots(), 0);
  for (std::size_t i = 0; i < created.size(); ++i)
  {
    toLift[created[i]] = lowering[i];
  }
  options.LookAt = [&toLift](Index s) { return s < static_cast<Index>(toLift.size()) && toLift[s]; };
  options.ThresholdSweep = { outcome.OldQuality };
  Reconnect(copy, LockedFaceSet(copy, ComputeLocks(copy, {}, {})), noRegion, origin, options);

  // What changed: tets of the copy that are not as they were (a tet at a moved
  // node changed even with the same nodes).
  const bool moved = plan.Moves && plan.Centre != kNewNode;
  auto changed = [&](const Tet& n) { return moved && std::find(n.begin(), n.end(), centre) != n.end(); };
  std::vector<Tet> before, after;
  for (const Tet& n : tets)
  {
    before.push_back(Sorted(n));
  }
  for (Index t = 0; t < copy.NumberOfSlots(); ++t)
  {
    if (copy.IsAlive(t))
    {
      after.push_back(Sorted(copy.Nodes(t)));
    }
  }
  std::sort(after.begin(), after.end());
  std::vector<Tet> removedNodes;
  result.OldQuality = result.NewQuality = 2.0;
  for (std::size_t i = 0; i < tets.size(); ++i)
  {
    if (changed(tets[i]) || !std::binary_search(after.begin(), after.end(), before[i]))
    {
      result.Removed.push_back(around[i]);
      removedNodes.push_back(tets[i]);
      const Tet& n = mesh.Nodes(around[i]);
      result.OldQuality = std::min(result.OldQuality,
        TetObjective(objective, mesh.Point(n[0]), mesh.Point(n[1]), mesh.Point(n[2]), mesh.Point(n[3])));
    }
  }
  std::sort(before.begin(), before.end());
  for (Index t = 0; t < copy.NumberOfSlots(); ++t)
  {
    const Tet& n = copy.Nodes(t);
    if (!copy.IsAlive(t) || (!changed(n) && std::binary_search(before.begin(), before.end(), Sorted(n))))
    {
      continue;
    }
    result.NewQuality = std::min(result.NewQuality,
      TetObjective(objective, copy.Point(n[0]), copy.Point(n[1]), copy.Point(n[2]), copy.Point(n[3])));
    result.Parents.push_back(result.Removed[ContainingTet(copy, removedNodes, Centroid(copy, n))]);
    Tet g;
    for (int k = 0; k < 4; ++k)
    {
      g[k] = n[k] == centre && plan.Centre == kNewNode ? kNewNode : global[n[k]];
    }
    result.Added.push_back(g);
  }
  result.Improved = !result.Added.empty() && result.NewQuality > result.OldQuality;
  return result;
}
} // namespace localremesh
