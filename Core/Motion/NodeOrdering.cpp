#include "Motion/NodeOrdering.h"

#include <algorithm>

namespace localremesh
{
std::vector<Index> ReverseCuthillMcKee(const NodeLists& neighbours, const std::vector<char>& include)
{
  const Index n = static_cast<Index>(include.size());
  std::vector<Index> degree(n, 0);
  std::vector<Index> starts; // the included nodes by increasing degree (then id)
  for (Index v = 0; v < n; ++v)
  {
    if (include[v])
    {
      degree[v] = static_cast<Index>(
        std::count_if(neighbours.begin(v), neighbours.end(v), [&](Index w) { return include[w] != 0; }));
      starts.push_back(v);
    }
  }
  const auto byDegree = [&degree](Index a, Index b) { return degree[a] != degree[b] ? degree[a] < degree[b] : a < b; };
  std::sort(starts.begin(), starts.end(), byDegree);
  std::vector<Index> order;
  order.reserve(starts.size());
  std::vector<char> visited(n, 0);
  for (Index start : starts)
  {
    if (visited[start])
    {
      continue;
    }
    visited[start] = 1;
    for (std::size_t head = order.size(), next = (order.push_back(start), head); next < order.size(); ++next)
    {
      const Index v = order[next];
      const std::size_t first = order.size();
      for (const Index* w = neighbours.begin(v); w != neighbours.end(v); ++w)
      {
        if (include[*w] && !visited[*w])
        {
          visited[*w] = 1;
          order.push_back(*w);
        }
      }
      std::sort(order.begin() + static_cast<std::ptrdiff_t>(first), order.end(), byDegree);
    }
  }
  std::reverse(order.begin(), order.end());
  return order;
}
} // namespace localremesh
