#include "Repair/RepairCheck.h"

#include "Base/ThreadScratch.h"
#include "Mesh/TetLocation.h"
#include "Quality/Predicates.h"
#include "Quality/TetQuality.h"
#include "Repair/CavityStar.h"

#include <algorithm>
#include <cmath>

namespace localremesh
{
namespace
{
// The minimum objective of the cavity's tets as they are.
double CavityQuality(const TetMesh& mesh, const RepairPlan& plan, Objective objective)
{
  double quality = kAboveEveryObjective;
  for (Index t : plan.Cavity)
  {
    const Tet& n = mesh.Nodes(t);
    quality = std::min(quality, TetObjective(objective, mesh.Point(n[0]), mesh.Point(n[1]), mesh.Point(n[2]), mesh.Point(n[3])));
  }
  return quality;
}

// The new tets rated (their minimum objective in out.NewQuality, the centre
// where the plan puts it): a refusal for one at a deleted node, one not
// positive, or none at all.
RepairRefusal RateNewTets(const TetMesh& mesh, const RepairPlan& plan, Objective objective, RepairOutcome& out)
{
  auto point = [&](Index v) -> const Vec3& { return v == plan.Centre && plan.Moves ? plan.Position : mesh.Point(v); };
  out.NewQuality = kAboveEveryObjective;
  for (const Tet& n : out.Added)
  {
    for (Index v : n)
    {
      if (std::find(plan.Deleted.begin(), plan.Deleted.end(), v) != plan.Deleted.end())
      {
        return RepairRefusal::NotConforming;
      }
    }
    const double q = TetObjective(objective, point(n[0]), point(n[1]), point(n[2]), point(n[3]));
    if (q == kInvalidTetQuality)
    {
      return RepairRefusal::Inverted;
    }
    out.NewQuality = std::min(out.NewQuality, q);
  }
  return out.Added.empty() ? RepairRefusal::NotConforming : RepairRefusal::None;
}

// A kept node (a plan whose centre stays) gains edges; one it already has
// outside the cavity would make that edge non-manifold (the link condition
// of edge collapse).
bool BreaksLinkCondition(const TetMesh& mesh, const RepairPlan& plan, const std::vector<Tet>& newTets)
{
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
      for (const Tet& n : newTets)
      {
        if (std::find(n.begin(), n.end(), x) != n.end())
        {
          return true;
        }
      }
    }
  }
  return false;
}
} // namespace

RepairOutcome EvaluateRepair(const TrackedMesh& tracked, const RepairPlan& plan, const LockedFaceSet& locked,
  Objective objective, double minimumImprovement)
{
  const TetMesh& mesh = tracked.Mesh;
  const std::vector<std::int64_t>& region = tracked.Regions;
  RepairOutcome out;
  out.Removed = plan.Cavity;
  for (Index t : plan.Cavity)
  {
    if (!region.empty() && region[t] != region[plan.Cavity.front()])
    {
      out.Refusal = RepairRefusal::Locked;
      return out;
    }
  }
  std::vector<CavityFace> boundary = CavityBoundary(mesh, plan.Cavity), dropped;
  if (plan.SplitsBoundary())
  {
    // the two boundary faces at the edge split with it (BoundarySplit.h): the
    // new tets' faces there become the boundary
    const Index a = plan.BoundaryEdge[0], b = plan.BoundaryEdge[1]; // (no binding: a lambda takes them)
    boundary.erase(std::remove_if(boundary.begin(), boundary.end(),
                     [&](const CavityFace& f) {
                       const Tet& n = mesh.Nodes(f.Owner);
                       return n[f.Face] != a && n[f.Face] != b;
                     }),
      boundary.end());
    out.ReshapesBoundary = true;
  }
  StarTets(mesh, boundary, plan.Centre, out, dropped);
  for (const CavityFace& face : dropped)
  {
    // faces at a kept node vanish with the collapsed edge: never a locked one
    if (locked.IsLockedFace(FaceKey(mesh.Nodes(face.Owner), face.Face)))
    {
      out.Refusal = RepairRefusal::Locked;
      return out;
    }
  }
  out.OldQuality = CavityQuality(mesh, plan, objective);
  out.Refusal = RateNewTets(mesh, plan, objective, out);
  if (out.Refusal == RepairRefusal::None && !plan.Moves && BreaksLinkCondition(mesh, plan, out.Added))
  {
    out.Refusal = RepairRefusal::NotConforming;
  }
  if (out.Refusal == RepairRefusal::None && out.NewQuality <= out.OldQuality + minimumImprovement)
  {
    out.Refusal = RepairRefusal::LowersQuality;
  }
  return out;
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
