#include "Size/TargetSize.h"

#include "Base/TetTopology.h"

namespace localremesh
{
std::vector<double> MeshEdgeLengths(const TetMesh& mesh)
{
  std::vector<double> sum(mesh.NumberOfPoints(), 0.0);
  std::vector<int> count(mesh.NumberOfPoints(), 0);
  for (Index t = 0; t < mesh.NumberOfSlots(); ++t)
  {
    if (!mesh.IsAlive(t))
    {
      continue;
    }
    const Tet& n = mesh.Nodes(t);
    for (const auto& e : kTetEdges)
    {
      const Index a = n[e[0]], b = n[e[1]];
      const double length = Norm(mesh.Point(a) - mesh.Point(b));
      sum[a] += length;
      sum[b] += length;
      ++count[a];
      ++count[b];
    }
  }
  for (std::size_t v = 0; v < sum.size(); ++v)
  {
    sum[v] = count[v] ? sum[v] / count[v] : 0.0;
  }
  return sum;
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
