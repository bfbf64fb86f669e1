#include "Repair/TypeRepairs.h"

#include "Base/TetTopology.h"
#include "Quality/Predicates.h"

#include <algorithm>
#include <cmath>

namespace localremesh
{
namespace
{
// Type I (Fig. 6): split both crossing diagonals, collapse the edge between
// the new nodes; the node ends on one diagonal, at its break point: one plan each.
std::vector<RepairPlan> PlanTypeI(const TetMesh& mesh, Index t,
  const TetQuality& q, BreakPoint breakPoint, const LockedFaceSet& locked)
{
  std::vector<RepairPlan> plans;
  const Tet& n = mesh.Nodes(t);
  const int e1 = q.EEDetail.Edge, e2 = 5 - e1; // opposite edges
  if (!q.EEDetail.Crossing || locked.IsLockedEdge(EdgeKey(n, e1)) || locked.IsLockedEdge(EdgeKey(n, e2)))
  {
    return plans;
  }
  RepairPlan plan;
  plan.Kind = EditKind::TypeI;
  if (!AddEdgeRing(mesh, n[kTetEdges[e1][0]], n[kTetEdges[e1][1]], t, plan.Cavity) ||
    !AddEdgeRing(mesh, n[kTetEdges[e2][0]], n[kTetEdges[e2][1]], t, plan.Cavity))
  {
    return plans;
  }
  plan.Moves = true;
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
  return plans;
}

// Type II (Fig. 7): the node of the smallest NE moves onto its edge, at its foot there.
std::vector<RepairPlan> PlanTypeII(const TetMesh& mesh, Index t, const TetQuality& q, const LockedFaceSet& locked)
{
  std::vector<RepairPlan> plans;
  const Tet& n = mesh.Nodes(t);
  const Index c = n[q.NEDetail.Node];
  const Index a = n[kTetEdges[q.NEDetail.Edge][0]], b = n[kTetEdges[q.NEDetail.Edge][1]];
  const Vec3 ab = mesh.Point(b) - mesh.Point(a);
  const double length2 = Dot(ab, ab);
  const double foot = length2 > 0 ? Dot(mesh.Point(c) - mesh.Point(a), ab) / length2 : 0.0;
  RepairPlan plan;
  plan.Kind = EditKind::TypeII;
  if (locked.IsLockedPoint(c) || locked.IsLockedEdge(EdgeKey(n, q.NEDetail.Edge)) || !(foot > 0.0 && foot < 1.0) ||
    !AddEdgeRing(mesh, a, b, t, plan.Cavity))
  {
    return plans;
  }
  AddNodeStar(mesh, c, plan.Cavity);
  plan.Centre = c;
  plan.Moves = true;
  plan.Source = PointSource::OnEdge(a, b, foot);
  plan.Position = Lerp(mesh.Point(a), mesh.Point(b), foot);
  plans.push_back(plan);
  return plans;
}

// Type III (Fig. 8): collapse the shortest apex edge toward the basal node.
std::vector<RepairPlan> PlanTypeIII(const TetMesh& mesh, Index t, const TetQuality& q, const LockedFaceSet& locked)
{
  std::vector<RepairPlan> plans;
  const Tet& n = mesh.Nodes(t);
  const int apex = q.NFDetail.Node;
  if (locked.IsLockedPoint(n[apex]))
  {
    return plans;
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
  plans.push_back(PlanEdgeCollapse(mesh, EditKind::TypeIII, n[basal], n[apex], false));
  return plans;
}

// Type IV: collapse the shortest edge, the node left at its midpoint; a
// locked node stays where it is and keeps the other.
std::vector<RepairPlan> PlanTypeIV(const TetMesh& mesh, Index t, const TetQuality& q, const LockedFaceSet& locked)
{
  std::vector<RepairPlan> plans;
  const Tet& n = mesh.Nodes(t);
  const Index u = n[kTetEdges[q.ShortestEdgeIndex][0]], v = n[kTetEdges[q.ShortestEdgeIndex][1]];
  const bool lockedU = locked.IsLockedPoint(u), lockedV = locked.IsLockedPoint(v);
  if (!lockedU || !lockedV)
  {
    plans.push_back(lockedV ? PlanEdgeCollapse(mesh, EditKind::TypeIV, v, u, false)
                            : PlanEdgeCollapse(mesh, EditKind::TypeIV, u, v, !lockedU));
  }
  return plans;
}
} // namespace

std::vector<RepairPlan> PlanRepairs(const TetMesh& mesh, const RatedTet& tet, EditKind kind, BreakPoint breakPoint,
  const LockedFaceSet& locked)
{
  const Index t = tet.Slot;
  const TetQuality& q = tet.Quality;
  std::vector<RepairPlan> plans;
  switch (kind)
  {
    case EditKind::TypeI:
      plans = PlanTypeI(mesh, t, q, breakPoint, locked);
      break;
    case EditKind::TypeII:
      plans = PlanTypeII(mesh, t, q, locked);
      break;
    case EditKind::TypeIII:
      plans = PlanTypeIII(mesh, t, q, locked);
      break;
    case EditKind::TypeIV:
      plans = PlanTypeIV(mesh, t, q, locked);
      break;
    case EditKind::None:
    case EditKind::Relocation: // see RelocationPlans
    case EditKind::Insertion:  // see SplitPlans
    case EditKind::SplitLong:  // size control, EdgeSizing.h
    case EditKind::CollapseShort:
    case EditKind::Reconnected: // RepairWithReconnection
    case EditKind::Refilled:    // Untangling.h
      break;
  }
  for (RepairPlan& plan : plans)
  {
    SortUnique(plan.Cavity);
  }
  return plans;
}
} // namespace localremesh
