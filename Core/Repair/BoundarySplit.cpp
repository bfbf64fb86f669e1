#include "Repair/BoundarySplit.h"

#include "Base/TetTopology.h"
#include "Quality/Predicates.h"

namespace localremesh
{
bool PlanBoundarySplit(const TetMesh& mesh, std::array<Index, 2> ends, Index seed,
  const std::function<bool(const FaceKeyType&)>& planarBoundary, RepairPlan& plan)
{
  const auto [a, b] = ends;
  TetMesh::EdgeRing ring;
  if (!planarBoundary || !mesh.GetEdgeRing(a, b, seed, ring) || ring.Closed || ring.Ring.size() < 2)
  {
    return false;
  }
  const Index c = ring.Link.front(), d = ring.Link.back(), e = ring.Link[1]; // (e: off the plane)
  const Vec3 m = Lerp(mesh.Point(a), mesh.Point(b), 0.5);
  const Vec3 &pa = mesh.Point(a), &pb = mesh.Point(b);
  if (!planarBoundary(FaceKey(a, b, c)) || !planarBoundary(FaceKey(a, b, d)) ||
    Orient3D(pa, pb, mesh.Point(c), mesh.Point(d)) != 0 || Orient3D(pa, pb, mesh.Point(c), mesh.Point(e)) == 0 ||
    Orient3D(pa, pb, mesh.Point(c), m) != 0 || Orient3D(pa, pb, mesh.Point(e), m) != 0)
  {
    return false; // (m in the plane and in the plane through ab and e: on the line ab)
  }
  plan = RepairPlan();
  plan.Kind = EditKind::Insertion;
  plan.Moves = true;
  plan.Position = m;
  plan.Source = PointSource::OnEdge(a, b, 0.5);
  plan.Cavity = ring.Ring;
  SortUnique(plan.Cavity);
  plan.BoundaryEdge = { a, b };
  return true;
}

std::vector<RepairPlan> BoundarySplitPlans(
  const TetMesh& mesh, Index t, const std::function<bool(const FaceKeyType&)>& planarBoundary)
{
  std::vector<RepairPlan> plans;
  const Tet& n = mesh.Nodes(t);
  for (int e = 0; e < 6; ++e)
  {
    RepairPlan plan;
    if (PlanBoundarySplit(mesh, { n[kTetEdges[e][0]], n[kTetEdges[e][1]] }, t, planarBoundary, plan))
    {
      plans.push_back(std::move(plan));
    }
  }
  return plans;
}
} // namespace localremesh
