#include "Motion/NodeGraph.h"

#include <algorithm>

namespace localremesh
{
NodeLists NodeTets(const TetMesh& mesh)
{
  NodeLists lists;
  const Index n = mesh.NumberOfPoints();
  lists.Offsets.assign(static_cast<std::size_t>(n) + 1, 0);
  for (Index t = 0; t < mesh.NumberOfSlots(); ++t)
  {
    if (mesh.IsAlive(t))
    {
      for (Index v : mesh.Nodes(t))
      {
        ++lists.Offsets[v + 1];
      }
    }
  }
  for (Index v = 0; v < n; ++v)
  {
    lists.Offsets[v + 1] += lists.Offsets[v];
  }
  lists.Items.resize(lists.Offsets[n]);
  std::vector<std::int64_t> next(lists.Offsets.begin(), lists.Offsets.end() - 1);
  for (Index t = 0; t < mesh.NumberOfSlots(); ++t)
  {
    if (mesh.IsAlive(t))
    {
      for (Index v : mesh.Nodes(t))
      {
        lists.Items[next[v]++] = t;
      }
    }
  }
  return lists;
}

NodeLists NodeNeighbours(const TetMesh& mesh, const NodeLists& tets)
{
  NodeLists lists;
  const Index n = mesh.NumberOfPoints();
  lists.Offsets.assign(static_cast<std::size_t>(n) + 1, 0);
  lists.Items.reserve(static_cast<std::size_t>(tets.Items.size()));
  std::vector<Index> scratch;
  for (Index v = 0; v < n; ++v)
  {
    scratch.clear();
    for (const Index* t = tets.begin(v); t != tets.end(v); ++t)
    {
      for (Index w : mesh.Nodes(*t))
      {
        if (w != v)
        {
          scratch.push_back(w);
        }
      }
    }
    std::sort(scratch.begin(), scratch.end());
    scratch.erase(std::unique(scratch.begin(), scratch.end()), scratch.end());
    lists.Items.insert(lists.Items.end(), scratch.begin(), scratch.end());
    lists.Offsets[v + 1] = static_cast<std::int64_t>(lists.Items.size());
  }
  lists.Items.shrink_to_fit();
  return lists;
}
} // namespace localremesh
