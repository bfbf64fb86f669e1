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

NodeLists NodeNeighbours(const TetMesh& mesh, const NodeLists& tets, const ParallelForFunction& parallelFor)
{
  // in fixed chunks of nodes, each its own list (the same on any number of
  // threads), then joined
  const Index n = mesh.NumberOfPoints();
  const std::vector<NodeLists> parts =
    ParallelChunks<NodeLists>(parallelFor, n, 4096, [&](std::int64_t first, std::int64_t last) {
      NodeLists part;
      part.Offsets.push_back(0);
      std::vector<Index> scratch;
      for (Index v = static_cast<Index>(first); v < static_cast<Index>(last); ++v)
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
        part.Items.insert(part.Items.end(), scratch.begin(), scratch.end());
        part.Offsets.push_back(static_cast<std::int64_t>(part.Items.size()));
      }
      return part;
    });
  NodeLists lists;
  lists.Offsets.reserve(static_cast<std::size_t>(n) + 1);
  lists.Offsets.push_back(0);
  std::size_t items = 0;
  for (const NodeLists& part : parts)
  {
    items += part.Items.size();
  }
  lists.Items.reserve(items);
  for (const NodeLists& part : parts)
  {
    const std::int64_t base = static_cast<std::int64_t>(lists.Items.size());
    lists.Items.insert(lists.Items.end(), part.Items.begin(), part.Items.end());
    for (std::size_t k = 1; k < part.Offsets.size(); ++k)
    {
      lists.Offsets.push_back(base + part.Offsets[k]);
    }
  }
  return lists;
}
} // namespace localremesh
