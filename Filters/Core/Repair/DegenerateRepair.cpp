#include "Repair/DegenerateRepair.h"

#include "Base/TetTopology.h"
#include "Base/ThreadScratch.h"
#include "Mesh/TetLocation.h"
#include "Quality/Predicates.h"
#include "Repair/NodePlacement.h"

#include <algorithm>
#include <cmath>

namespace localremesh
{
namespace
{
Vec3 Lerp(const Vec3& a, const Vec3& b, double t)
{
  return a + t * (b - a);
}

// Adds the tets around edge (a, b) to `cavity`; false unless they close around it.
bool AddRing(const TetMesh& mesh, Index a, Index b, Index seed, std::vector<Index>& cavity)
{
  TetMesh::EdgeRing ring;
  if (!mesh.GetEdgeRing(a, b, seed, ring) || !ring.Closed)
  {
    return false;
  }
  cavity.insert(cavity.end(), ring.Ring.begin(), ring.Ring.end());
  return true;
}

void AddStar(const TetMesh& mesh, Index v, std::vector<Index>& cavity)
{
  static const ScratchSlot<std::vector<Index>> starSlot;
  auto& star = starSlot.Get();
  static const ScratchSlot<std::vector<char>> markSlot;
  auto& mark = markSlot.Get();
  mark.resize(mesh.NumberOfSlots(), 0);
  mesh.VertexStar(v, star, mark);
  cavity.insert(cavity.end(), star.begin(), star.end());
}
} // namespace

bool PlanEdgeSplit(const TetMesh& mesh, RepairKind kind, Index a, Index b, Index seed, RepairPlan& plan)
{
  plan = RepairPlan();
  plan.Kind = kind;
  plan.Moves = true;
  plan.Position = Lerp(mesh.Point(a), mesh.Point(b), 0.5);
  plan.Source = PointSource::OnEdge(a, b, 0.5);
  if (!AddRing(mesh, a, b, seed, plan.Cavity))
  {
    return false;
  }
  SortUnique(plan.Cavity);
  return true;
}

RepairPlan PlanEdgeCollapse(const TetMesh& mesh, RepairKind kind, Index keep, Index remove, bool toMidpoint)
{
  RepairPlan plan;
  plan.Kind = kind;
  plan.Centre = keep;
  AddStar(mesh, remove, plan.Cavity);
  if (toMidpoint)
  {
    AddStar(mesh, keep, plan.Cavity);
    plan.Moves = true;
    plan.Source = PointSource::OnEdge(keep, remove, 0.5);
    plan.Position = Lerp(mesh.Point(keep), mesh.Point(remove), 0.5);
  }
  SortUnique(plan.Cavity);
  plan.Deleted = { remove };
  return plan;
}

std::vector<RepairPlan> PlanRepairs(const TetMesh& mesh, Index t, const TetQuality& q,
  RepairKind kind, BreakPoint breakPoint, const LockedFaceSet& locked)
{
  const Tet& n = mesh.Nodes(t);
  std::vector<RepairPlan> plans;
  switch (kind)
  {
    case RepairKind::TypeI:
    {
      const int e1 = q.EEDetail.Edge, e2 = 5 - e1; // opposite edges
      if (!q.EEDetail.Crossing || locked.IsLockedEdge(EdgeKey(n, e1)) ||
        locked.IsLockedEdge(EdgeKey(n, e2)))
      {
        break;
      }
      RepairPlan plan;
      plan.Kind = kind;
      if (!AddRing(mesh, n[kTetEdges[e1][0]], n[kTetEdges[e1][1]], t, plan.Cavity) ||
        !AddRing(mesh, n[kTetEdges[e2][0]], n[kTetEdges[e2][1]], t, plan.Cavity))
      {
        break;
      }
      plan.Moves = true;
      // the new node ends on one diagonal, at its break point: one plan each
      const double at[2] = { breakPoint == BreakPoint::Midpoint ? 0.5 : q.EEDetail.S,
        breakPoint == BreakPoint::Midpoint ? 0.5 : q.EEDetail.T };
      for (int k = 0; k < 2; ++k)
      {
        const int e = k == 0 ? e1 : e2;
        const Index a = n[kTetEdges[e][0]], b = n[kTetEdges[e][1]];
        plan.Source = PointSource::OnEdge(a, b, at[k]);
        plan.Position = Lerp(mesh.Point(a), mesh.Point(b), at[k]);
        plans.push_back(plan);
      }
      break;
    }
    case RepairKind::TypeII:
    {
      // the node of the smallest NE moves onto its edge, at its foot there
      const Index c = n[q.NEDetail.Node];
      const Index a = n[kTetEdges[q.NEDetail.Edge][0]], b = n[kTetEdges[q.NEDetail.Edge][1]];
      const Vec3 ab = mesh.Point(b) - mesh.Point(a);
      const double length2 = Dot(ab, ab);
      const double foot = length2 > 0 ? Dot(mesh.Point(c) - mesh.Point(a), ab) / length2 : 0.0;
      RepairPlan plan;
      plan.Kind = kind;
      if (locked.IsLockedPoint(c) || locked.IsLockedEdge(EdgeKey(n, q.NEDetail.Edge)) ||
        !(foot > 0.0 && foot < 1.0) || !AddRing(mesh, a, b, t, plan.Cavity))
      {
        break;
      }
      AddStar(mesh, c, plan.Cavity);
      plan.Centre = c;
      plan.Moves = true;
      plan.Source = PointSource::OnEdge(a, b, foot);
      plan.Position = Lerp(mesh.Point(a), mesh.Point(b), foot);
      plans.push_back(plan);
      break;
    }
    case RepairKind::TypeIII:
    {
      const int apex = q.NFDetail.Node;
      if (locked.IsLockedPoint(n[apex]))
      {
        break;
      }
      int basal = -1;
      double shortest = 0.0;
      for (int k = 0; k < 4; ++k)
      {
        const double length = Norm(mesh.Point(n[k]) - mesh.Point(n[apex]));
        if (k != apex && (basal < 0 || length < shortest))
        {
          basal = k;
          shortest = length;
        }
      }
      plans.push_back(PlanEdgeCollapse(mesh, kind, n[basal], n[apex], false));
      break;
    }
    case RepairKind::TypeIV:
    {
      const Index u = n[kTetEdges[q.ShortestEdgeIndex][0]], v = n[kTetEdges[q.ShortestEdgeIndex][1]];
      const bool lockedU = locked.IsLockedPoint(u), lockedV = locked.IsLockedPoint(v);
      if (!lockedU || !lockedV)
      {
        // a locked node stays where it is and keeps the other
        plans.push_back(lockedV ? PlanEdgeCollapse(mesh, kind, v, u, false)
                                : PlanEdgeCollapse(mesh, kind, u, v, !lockedU));
      }
      break;
    }
    case RepairKind::None:
    case RepairKind::Relocation: // see RelocationPlans
    case RepairKind::Insertion:  // see SplitPlans
    case RepairKind::SplitLong:  // size control, EdgeSizing.h
    case RepairKind::CollapseShort:
    case RepairKind::Reconnected: // RepairWithReconnection
    case RepairKind::Refilled:    // Untangling.h
      break;
  }
  for (RepairPlan& plan : plans)
  {
    SortUnique(plan.Cavity);
  }
  return plans;
}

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
    plan.Kind = RepairKind::TypeIII;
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
  std::vector<Tet> tets;
  std::vector<Index> parents;
  std::vector<CavityFace> dropped;
  StarTets(mesh, CavityBoundary(mesh, plan.Cavity), plan.Centre, tets, parents, dropped);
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
        PlanEdgeSplit(mesh, RepairKind::Insertion, n[kTetEdges[e][0]], n[kTetEdges[e][1]], t, edges[e]) &&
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
    plan.Kind = RepairKind::Relocation;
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

RepairOutcome EvaluateRepair(const TetMesh& mesh, const RepairPlan& plan, const LockedFaceSet& locked,
  const std::vector<std::int64_t>& region, Objective objective, double minimumImprovement)
{
  RepairOutcome out;
  for (Index t : plan.Cavity)
  {
    if (!region.empty() && region[t] != region[plan.Cavity.front()])
    {
      out.Refusal = RepairRefusal::Locked;
      return out;
    }
  }
  std::vector<CavityFace> dropped;
  StarTets(mesh, CavityBoundary(mesh, plan.Cavity), plan.Centre, out.NewTets, out.Parents, dropped);
  for (const CavityFace& face : dropped)
  {
    // faces at a kept node vanish with the collapsed edge: never a locked one
    if (locked.IsLockedFace(FaceKey(mesh.Nodes(face.Owner), face.Face)))
    {
      out.Refusal = RepairRefusal::Locked;
      return out;
    }
  }
  auto point = [&](Index v) -> const Vec3& {
    return v == plan.Centre && plan.Moves ? plan.Position : mesh.Point(v);
  };
  out.OldQuality = kAboveEveryObjective;
  for (Index t : plan.Cavity)
  {
    const Tet& n = mesh.Nodes(t);
    out.OldQuality = std::min(out.OldQuality,
      TetObjective(objective, mesh.Point(n[0]), mesh.Point(n[1]), mesh.Point(n[2]), mesh.Point(n[3])));
  }
  out.NewQuality = kAboveEveryObjective;
  for (const Tet& n : out.NewTets)
  {
    for (Index v : n)
    {
      if (std::find(plan.Deleted.begin(), plan.Deleted.end(), v) != plan.Deleted.end())
      {
        out.Refusal = RepairRefusal::NotConforming;
        return out;
      }
    }
    const double q = TetObjective(objective, point(n[0]), point(n[1]), point(n[2]), point(n[3]));
    if (q == kInvalidTetQuality)
    {
      out.Refusal = RepairRefusal::Inverted;
      return out;
    }
    out.NewQuality = std::min(out.NewQuality, q);
  }
  if (out.NewTets.empty())
  {
    out.Refusal = RepairRefusal::NotConforming;
    return out;
  }
  if (!plan.Moves)
  {
    // A kept node gains edges; one it already has outside the cavity would
    // make that edge non-manifold (the link condition of edge collapse).
    std::vector<Index> star, cavityNodes;
    static const ScratchSlot<std::vector<char>> markSlot;
    auto& mark = markSlot.Get(); // all 0 between uses
    mark.resize(mesh.NumberOfSlots(), 0);
    mesh.VertexStar(plan.Centre, star, mark);
    for (Index t : plan.Cavity)
    {
      const Tet& n = mesh.Nodes(t);
      if (std::find(n.begin(), n.end(), plan.Centre) != n.end())
      {
        cavityNodes.insert(cavityNodes.end(), n.begin(), n.end());
      }
    }
    SortUnique(cavityNodes);
    for (Index t : star)
    {
      if (std::binary_search(plan.Cavity.begin(), plan.Cavity.end(), t))
      {
        continue;
      }
      for (Index x : mesh.Nodes(t))
      {
        if (std::binary_search(cavityNodes.begin(), cavityNodes.end(), x))
        {
          continue; // an edge the cavity already had
        }
        for (const Tet& n : out.NewTets)
        {
          if (std::find(n.begin(), n.end(), x) != n.end())
          {
            out.Refusal = RepairRefusal::NotConforming;
            return out;
          }
        }
      }
    }
  }
  if (out.NewQuality <= out.OldQuality + minimumImprovement)
  {
    out.Refusal = RepairRefusal::LowersQuality;
  }
  return out;
}

RepairComparison CompareRepairs(const TetMesh& mesh, Index t, const TetQuality& q, const LockedFaceSet& locked,
  const std::vector<std::int64_t>& region, Objective objective, BreakPoint breakPoint)
{
  auto quality = [&](Index s) {
    const Tet& n = mesh.Nodes(s);
    return TetObjective(objective, mesh.Point(n[0]), mesh.Point(n[1]), mesh.Point(n[2]), mesh.Point(n[3]));
  };
  std::vector<std::pair<RepairPlan, RepairOutcome>> tried;
  std::vector<Index> all;
  for (int kind = 1; kind <= 4; ++kind)
  {
    for (RepairPlan& plan : PlanRepairs(mesh, t, q, RepairKind(kind), breakPoint, locked))
    {
      RepairOutcome outcome = EvaluateRepair(mesh, plan, locked, region, objective);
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

void SlotInheritance::Pass(const TetMesh& mesh, const std::vector<Index>& slots, RepairKind kind,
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

int CountDegenerate(const TetMesh& mesh, const std::vector<Tet>& tets, const RepairPlan* plan,
  const ClassificationThresholds& thresholds)
{
  int degenerate = 0;
  for (const Tet& n : tets)
  {
    Vec3 p[4];
    for (int k = 0; k < 4; ++k)
    {
      const bool centre = plan && plan->Moves && n[k] == plan->Centre;
      p[k] = centre ? plan->Position : mesh.Point(n[k]);
    }
    const int type = ClassifyTet(p, thresholds);
    degenerate += type >= TypeI && type <= TypeIV;
  }
  return degenerate;
}

int CountDegenerate(const TetMesh& mesh, const std::vector<Index>& slots, const ClassificationThresholds& thresholds)
{
  std::vector<Tet> tets;
  for (Index s : slots)
  {
    tets.push_back(mesh.Nodes(s));
  }
  return CountDegenerate(mesh, tets, nullptr, thresholds);
}
} // namespace localremesh
