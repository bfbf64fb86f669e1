#include "Repair/SurfaceBound.h"

#include "Base/TetTopology.h"
#include "Base/ThreadScratch.h"
#include "Quality/ShapeMeasures.h"

#include <algorithm>
#include <cmath>

namespace localremesh
{
namespace
{
/// The angle at edge (a, b) between the half-planes through c and d.
double AngleAtEdge(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d)
{
  const Vec3 e = b - a;
  const Vec3 u = Cross(e, c - a), v = Cross(e, d - a);
  return std::atan2(Norm(Cross(u, v)), Dot(u, v));
}

FaceKeyType SortedFace(Index a, Index b, Index c)
{
  FaceKeyType key = { a, b, c };
  std::sort(key.begin(), key.end());
  return key;
}

/// The wedge around edge (a, b) that holds tet t: the sum of the angles at the
/// edge of the tets from t to the locked faces on either side (2 pi when the
/// ring closes without two of them).
double Wedge(const TetMesh& mesh, Index a, Index b, Index t, const LockedFaceSet& locked)
{
  static const ScratchSlot<TetMesh::EdgeRing> ringSlot;
  TetMesh::EdgeRing& ring = ringSlot.Get();
  if (!mesh.GetEdgeRing(a, b, t, ring))
  {
    return 2.0 * M_PI;
  }
  const std::size_t n = ring.Ring.size();
  const std::size_t at = std::find(ring.Ring.begin(), ring.Ring.end(), t) - ring.Ring.begin();
  // ring tet i lies between the faces (a, b, Link[i]) and (a, b, Link[i + 1])
  auto angle = [&](std::size_t i) {
    const Index c = ring.Link[i], d = ring.Link[(i + 1) % ring.Link.size()];
    return AngleAtEdge(mesh.Point(a), mesh.Point(b), mesh.Point(c), mesh.Point(d));
  };
  auto lockedBefore = [&](std::size_t i) { return locked.IsLockedFace(SortedFace(a, b, ring.Link[i])); };
  double wedge = angle(at);
  std::size_t steps = 1; // tets in the wedge
  for (std::size_t i = at; steps < n && (ring.Closed || i + 1 < n) && !lockedBefore((i + 1) % n); ++steps)
  {
    i = (i + 1) % n;
    wedge += angle(i);
  }
  for (std::size_t i = at; steps < n && (ring.Closed || i > 0) && !lockedBefore(i); ++steps)
  {
    i = (i + n - 1) % n;
    wedge += angle(i);
  }
  return steps >= n && ring.Closed ? 2.0 * M_PI : wedge;
}
} // namespace

double SurfaceBound(const TetMesh& mesh, Index t, const LockedFaceSet& locked)
{
  double bound = 1.0;
  const Tet& nodes = mesh.Nodes(t);
  for (int e = 0; e < 6; ++e)
  {
    if (locked.IsLockedEdge(EdgeKey(nodes, e)))
    {
      const Index a = nodes[kTetEdges[e][0]], b = nodes[kTetEdges[e][1]];
      // EAS <= 1 - (ideal - smallest dihedral) / ideal, and the smallest is at most the wedge
      bound = std::min(bound, Wedge(mesh, a, b, t, locked) / kIdealDihedral);
    }
  }
  return bound;
}
} // namespace localremesh
