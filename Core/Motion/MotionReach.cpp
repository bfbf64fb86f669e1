#include "Motion/MotionReach.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

namespace localremesh
{
namespace
{
// Dijkstra from every moving node at once (`seed`: the moving nodes, then per
// node the moving node nearest to it among those its neighbours know; `front`
// holds the moving nodes); nodes past the squared distance `limit2` are not
// expanded, so the work is the region's. Returns which nodes were reached.
std::vector<char> ReachFrom(const TetMesh& mesh, const NodeLists& neighbours, const std::vector<char>& prescribed,
  double limit2, std::vector<Index>& seed)
{
  const Index n = mesh.NumberOfPoints();
  using Entry = std::pair<double, Index>; // (squared distance to its seed, node)
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> front;
  std::vector<double> best(n, std::numeric_limits<double>::infinity());
  for (Index v = 0; v < n; ++v)
  {
    if (seed[v] == v)
    {
      best[v] = 0.0;
      front.push({ 0.0, v });
    }
  }
  std::vector<char> reached(n, 0);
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
  return reached;
}
} // namespace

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
  std::vector<Index> seed(n, kNoIndex);
  Vec3 low{ std::numeric_limits<double>::max(), std::numeric_limits<double>::max(), std::numeric_limits<double>::max() };
  Vec3 high = -1.0 * low;
  bool moving = false;
  for (Index v = 0; v < n; ++v)
  {
    if (prescribed[v] && Norm2(displacement[v]) > 0.0)
    {
      seed[v] = v;
      moving = true;
      for (int a = 0; a < 3; ++a)
      {
        low[a] = std::min(low[a], mesh.Point(v)[a]);
        high[a] = std::max(high[a], mesh.Point(v)[a]);
      }
    }
  }
  if (!moving)
  {
    return report;
  }
  report.Distance = reach * std::sqrt(Norm2(high - low));
  const std::vector<char> reached = ReachFrom(mesh, neighbours, prescribed, report.Distance * report.Distance, seed);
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
