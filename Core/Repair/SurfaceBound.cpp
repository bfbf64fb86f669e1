#include "Repair/SurfaceBound.h"

#include "Base/TetTopology.h"
#include "Base/ThreadScratch.h"
#include "Quality/ShapeMeasures.h"
#include "Quality/TetGeometry.h"

#include <algorithm>
#include <cmath>

namespace localremesh
{
namespace
{
/// The dihedral angle at edge (a, b) of tet t (ShapeMeasures.h's).
double AngleAtEdge(const TetMesh& mesh, Index t, Index a, Index b)
{
  Vec3 p[4];
  mesh.GetTetPoints(t, p);
  const EdgeKeyType key = { std::min(a, b), std::max(a, b) };
  int e = 0;
  while (e < 5 && EdgeKey(mesh.Nodes(t), e) != key)
  {
    ++e;
  }
  return DihedralAngle(TetGeometry(p, false), e);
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
  auto angle = [&](std::size_t i) { return AngleAtEdge(mesh, ring.Ring[i], a, b); };
  auto lockedBefore = [&](std::size_t i) {
    return locked.IsLockedFace(FaceKey({ a, b, ring.Link[i], kNoIndex }, 3)); // (face 3: the first three)
  };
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

std::vector<double> SurfaceBoundsOfCells(const std::vector<BoundedTet>& bounded, std::size_t cells,
  const std::function<Tet(std::size_t)>& nodesOf, const std::vector<Index>& coreNodes)
{
  std::vector<double> bounds(cells, 0.0);
  if (bounded.empty())
  {
    return bounds;
  }
  std::vector<BoundedTet> sorted = bounded;
  auto before = [](const BoundedTet& a, const BoundedTet& b) { return a.Nodes < b.Nodes; };
  for (BoundedTet& b : sorted)
  {
    std::sort(b.Nodes.begin(), b.Nodes.end());
  }
  std::sort(sorted.begin(), sorted.end(), before);
  for (std::size_t c = 0; c < cells; ++c)
  {
    BoundedTet key{ nodesOf(c), 0.0 };
    if (key.Nodes[0] == kNoIndex)
    {
      continue;
    }
    for (Index& v : key.Nodes)
    {
      v = coreNodes.empty() ? v : coreNodes[v];
    }
    std::sort(key.Nodes.begin(), key.Nodes.end());
    const auto it = std::lower_bound(sorted.begin(), sorted.end(), key, before);
    bounds[c] = it != sorted.end() && it->Nodes == key.Nodes ? it->Bound : 0.0;
  }
  return bounds;
}
} // namespace localremesh
