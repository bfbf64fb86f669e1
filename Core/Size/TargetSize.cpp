#include "Size/TargetSize.h"

#include "Base/TetTopology.h"
#include "Quality/TetGeometry.h"

#include <cmath>

namespace localremesh
{
std::vector<double> MeshSizes(const TetMesh& mesh)
{
  const Index n = mesh.NumberOfPoints();
  std::vector<double> edges(n, 0.0), volumes(n, 0.0);
  std::vector<int> edgeCount(n, 0), tetCount(n, 0);
  for (Index t = 0; t < mesh.NumberOfSlots(); ++t)
  {
    if (!mesh.IsAlive(t))
    {
      continue;
    }
    const Tet& nodes = mesh.Nodes(t);
    Vec3 p[4];
    mesh.GetTetPoints(t, p);
    const TetGeometry g(p);
    for (int e = 0; e < 6; ++e)
    {
      const Index a = nodes[kTetEdges[e][0]], b = nodes[kTetEdges[e][1]];
      edges[a] += g.Length[e];
      edges[b] += g.Length[e];
      ++edgeCount[a];
      ++edgeCount[b];
    }
    // (a tangled tet counts by its size: its sign is the motion's, not the mesh's)
    const double volume = std::abs(g.Volume());
    for (Index v : nodes)
    {
      volumes[v] += volume;
      ++tetCount[v];
    }
  }
  const double edgeCubedPerVolume = 6.0 * std::sqrt(2.0); // a regular tet's a^3 / V
  std::vector<double> size(n, 0.0);
  for (Index v = 0; v < n; ++v)
  {
    if (tetCount[v])
    {
      const double fromVolume =
        kEdgePerVolumeLength * std::cbrt(edgeCubedPerVolume * volumes[v] / tetCount[v]);
      size[v] = std::sqrt(fromVolume * edges[v] / edgeCount[v]);
    }
  }
  return size;
}

void ReplayEvents(std::vector<double>& size, Index nodes, const std::vector<PointEvent>& events, std::size_t first)
{
  size.resize(nodes, 0.0);
  for (std::size_t i = first; i < events.size(); ++i)
  {
    const PointSource& s = events[i].Source;
    double value = 0.0;
    for (int k = 0; k < s.Size; ++k)
    {
      value += s.Weights[k] * size[s.Nodes[k]];
    }
    size[events[i].Node] = value;
  }
}
} // namespace localremesh
