#include "Motion/MotionReach.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

namespace localremesh
{
MotionReachReport HoldBeyondReach(const TetMesh& mesh, const NodeLists& neighbours, double reach,
  std::vector<char>& prescribed, std::vector<Vec3>& displacement)
{
  MotionReachReport report;
  const Index n = mesh.NumberOfPoints();
  if (!(reach > 0.0))
  {
    return report;
  }
  // the moving nodes and their extent
  std::vector<Index> seed(n, kNoIndex); // per node: the nearest moving node found
  Vec3 low{ std::numeric_limits<double>::max(), std::numeric_limits<double>::max(), std::numeric_limits<double>::max() };
  Vec3 high = -1.0 * low;
  using Entry = std::pair<double, Index>; // (squared distance to its seed, node)
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> front;
  for (Index v = 0; v < n; ++v)
  {
    if (prescribed[v] && Norm2(displacement[v]) > 0.0)
    {
      seed[v] = v;
      front.push({ 0.0, v });
      for (int a = 0; a < 3; ++a)
      {
        low[a] = std::min(low[a], mesh.Point(v)[a]);
        high[a] = std::max(high[a], mesh.Point(v)[a]);
      }
    }
  }
  if (front.empty())
  {
    return report;
  }
  report.Distance = reach * std::sqrt(Norm2(high - low));
  const double limit2 = report.Distance * report.Distance;
  // Dijkstra from every moving node at once, each node keeping the moving node
  // nearest to it among those its neighbours know; nodes past the reach are
  // not expanded, so the work is the region's.
  std::vector<double> best(n, std::numeric_limits<double>::infinity());
  std::vector<char> reached(n, 0);
  for (Index v = 0; v < n; ++v)
  {
    if (seed[v] == v)
    {
      best[v] = 0.0;
    }
  }
  while (!front.empty())
  {
    const auto [d2, v] = front.top();
    front.pop();
    if (reached[v] || d2 > best[v])
    {
      continue;
    }
    reached[v] = 1;
    if (prescribed[v] && seed[v] != v)
    {
      continue; // a fixed wall: the motion does not pass through it
    }
    for (const Index* w = neighbours.begin(v); w != neighbours.end(v); ++w)
    {
      const double e2 = Norm2(mesh.Point(*w) - mesh.Point(seed[v]));
      if (!reached[*w] && e2 <= limit2 && e2 < best[*w])
      {
        best[*w] = e2;
        seed[*w] = seed[v];
        front.push({ e2, *w });
      }
    }
  }
  for (Index v = 0; v < n; ++v)
  {
    if (!prescribed[v] && !reached[v] && neighbours.Size(v) > 0)
    {
      prescribed[v] = 1;
      displacement[v] = { 0.0, 0.0, 0.0 };
      ++report.Held;
    }
  }
  return report;
}
} // namespace localremesh
