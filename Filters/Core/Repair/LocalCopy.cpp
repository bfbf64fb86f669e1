#include "Repair/LocalCopy.h"

#include "Base/ThreadScratch.h"
#include "Mesh/TetLocation.h"
#include "Repair/RepairApply.h"

#include <algorithm>

namespace localremesh
{

LocalResult RepairWithReconnection(const TetMesh& mesh, const RepairPlan& plan, const RepairOutcome& outcome,
  const std::vector<std::int64_t>& region, Objective objective, const ReconnectionOptions& reconnection,
  CopyReach reach)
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
  // The neighbourhood: the cavity and every tet (of its region) at a node of
  // the cavity, or of a tet to lift (which holds every edge ring and face pair
  // of those tets).
  std::vector<Index> around = plan.Cavity, star;
  static const ScratchSlot<std::vector<char>> markSlot;
  auto& mark = markSlot.Get(); // all 0 between uses
  mark.resize(mesh.NumberOfSlots(), 0);
  const auto addStar = [&](Index v) {
    mesh.VertexStar(v, star, mark);
    around.insert(around.end(), star.begin(), star.end());
  };
  if (reach == CopyReach::Neighbourhood)
  {
    for (Index t : plan.Cavity)
    {
      std::for_each(mesh.Nodes(t).begin(), mesh.Nodes(t).end(), addStar);
    }
  }
  else
  {
    for (std::size_t i = 0; i < outcome.NewTets.size(); ++i)
    {
      for (Index v : outcome.NewTets[i])
      {
        if (lowering[i] && v != kNewNode)
        {
          addStar(v);
        }
      }
    }
  }
  SortUnique(around);
  const std::int64_t cavityRegion = region.empty() ? 0 : region[plan.Cavity.front()];
  around.erase(std::remove_if(around.begin(), around.end(),
                 [&](Index t) { return !region.empty() && region[t] != cavityRegion; }),
    around.end());

  std::vector<Index> global; // the mesh's node of each node of the copy
  TetMesh copy = mesh.SubMesh(around, global);
  // A planar boundary patch of the mesh may change in the copy too
  // (PlanarBoundary), the copy's cut through the mesh may not: its hull faces
  // with a tet of the mesh behind them.
  std::vector<FaceKeyType> cut;
  for (std::size_t i = 0; i < around.size() && reconnection.PlanarBoundary; ++i)
  {
    for (int f = 0; f < 4; ++f)
    {
      const Index n = mesh.Neighbour(around[i], f);
      if (n != kNoIndex && !std::binary_search(around.begin(), around.end(), n))
      {
        cut.push_back(FaceKey(copy.Nodes(Index(i)), f));
      }
    }
  }
  std::sort(cut.begin(), cut.end());
  // the plan, in the copy's ids
  auto localId = [&global](Index v) {
    return v == kNewNode ? kNewNode
                         : static_cast<Index>(std::find(global.begin(), global.end(), v) - global.begin());
  };
  RepairPlan localPlan = plan;
  localPlan.Cavity.clear();
  for (Index t : plan.Cavity)
  {
    localPlan.Cavity.push_back(
      static_cast<Index>(std::lower_bound(around.begin(), around.end(), t) - around.begin()));
  }
  localPlan.Centre = localId(plan.Centre);
  std::vector<Tet> newTets = outcome.NewTets;
  for (Tet& n : newTets)
  {
    std::transform(n.begin(), n.end(), n.begin(), localId);
  }
  Index centre = kNoIndex;
  const std::vector<Index> created = ApplyRepair(copy, localPlan, localPlan.Cavity, newTets, centre);
  if (created.empty())
  {
    return result;
  }
  // Slots of the copy that hold a tet made here (by the plan or the sweep).
  std::vector<char> made(copy.NumberOfSlots(), 0);
  for (Index t : created)
  {
    made[t] = 1;
  }
  std::vector<std::int64_t> noRegion;
  std::vector<Index> origin(copy.NumberOfSlots(), 0);
  ReconnectionOptions options = reconnection;
  options.Progress = nullptr;
  options.ParallelFor = nullptr;
  options.MeasureMesh = false; // (rates only the tets the sweep reads)
  options.Memory = nullptr;     // (the mesh's memory, not the copy's)
  options.TetCreated = [&made](Index t) {
    made.resize(std::max(made.size(), std::size_t(t) + 1), 0);
    made[t] = 1;
  };
  // TetsToLift: only the tets to lift are looked at, and those the sweep
  // makes from them (the rest of the copy is as reconnected as the mesh),
  // only up to the minimum to beat: the reconnection that follows (after a
  // size pass) raises the rest. Letting the sweep reach the copy's other tets
  // cost more and made fewer size changes (bench/RESULTS-loop.md run P).
  std::vector<char> toLift;
  if (reach == CopyReach::TetsToLift)
  {
    toLift.assign(copy.NumberOfSlots(), 0);
    for (std::size_t i = 0; i < created.size(); ++i)
    {
      toLift[created[i]] = lowering[i];
    }
    options.LookAt = [&toLift](Index t) { return t < static_cast<Index>(toLift.size()) && toLift[t]; };
    options.LookAtNewTetsOnly = true;
    options.ThresholdSweep = { outcome.OldQuality };
  }
  if (options.PlanarBoundary)
  {
    options.PlanarBoundary = [&](const FaceKeyType& face) {
      FaceKeyType g{ global[face[0]], global[face[1]], global[face[2]] };
      std::sort(g.begin(), g.end());
      return !std::binary_search(cut.begin(), cut.end(), face) && reconnection.PlanarBoundary(g);
    };
  }
  // (its hull is locked but for planar patches: no tet behind it)
  result.ReshapesBoundary = Reconnect(copy, noRegion, origin, options).BoundaryFlips > 0;
  made.resize(copy.NumberOfSlots(), 0);

  // What changed: the copy's first slots (the neighbourhood's tets) that are
  // gone or hold a tet made here, and a tet at a moved node even with the
  // same nodes; what replaces them: the live tets made here.
  const bool moved = plan.Moves && plan.Centre != kNewNode;
  std::vector<Tet> removedNodes;
  result.OldQuality = result.NewQuality = kAboveEveryObjective;
  for (std::size_t i = 0; i < around.size(); ++i)
  {
    const Tet& n = mesh.Nodes(around[i]);
    const bool atMoved = moved && std::find(n.begin(), n.end(), plan.Centre) != n.end();
    if (copy.IsAlive(Index(i)) && !made[i] && !atMoved)
    {
      continue;
    }
    if (atMoved && copy.IsAlive(Index(i)) && !made[i])
    {
      made[i] = 1; // the same nodes, moved: replaced by itself
    }
    result.Removed.push_back(around[i]);
    Tet local;
    std::transform(n.begin(), n.end(), local.begin(), localId);
    removedNodes.push_back(local);
    result.OldQuality = std::min(result.OldQuality,
      TetObjective(objective, mesh.Point(n[0]), mesh.Point(n[1]), mesh.Point(n[2]), mesh.Point(n[3])));
  }
  for (Index t = 0; t < copy.NumberOfSlots(); ++t)
  {
    if (!copy.IsAlive(t) || !made[t])
    {
      continue;
    }
    const Tet& n = copy.Nodes(t);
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
