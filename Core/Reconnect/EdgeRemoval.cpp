#include "Reconnect/EdgeRemoval.h"

#include "Base/ThreadScratch.h"

#include <algorithm>
#include <limits>

namespace localremesh
{
EdgeRemoval BestEdgeRemoval(const Vec3& a, const Vec3& b, const std::vector<Vec3>& link, Objective objective,
  RemovalBounds bounds)
{
  const double floor = bounds.Floor, bar = bounds.Bar;
  const int m = static_cast<int>(link.size());
  EdgeRemoval result;
  if (m < 3)
  {
    return result;
  }
  // best[i][k]: the best worst-quality of triangulating the sub-polygon
  // link[i..k] closed by the segment (i, k); split[i][k] the apex j chosen.
  const double none = std::numeric_limits<double>::infinity();
  static const ScratchSlot<std::vector<double>> bestSlot;
  auto& best = bestSlot.Get(); // scratch, reused: this runs millions of times
  static const ScratchSlot<std::vector<int>> splitSlot;
  auto& split = splitSlot.Get();
  best.assign(m * m, none);
  split.assign(m * m, -1);
  for (int gap = 2; gap < m; ++gap)
  {
    for (int i = 0; i + gap < m; ++i)
    {
      const int k = i + gap;
      double bestValue = -none;
      for (int j = i + 1; j < k; ++j)
      {
        // the two tets over (i, j, k) are only worth evaluating when the two
        // sub-polygons can still beat both the best split so far and the floor
        const double sides = std::min(best[i * m + j], best[j * m + k]);
        if (sides <= bestValue || sides <= floor)
        {
          if (split[i * m + k] < 0)
          {
            bestValue = std::max(bestValue, std::min(sides, floor));
            split[i * m + k] = j;
          }
          continue;
        }
        // (exact only between the best split so far, or the bar, and the
        // sides: below, the split loses or cannot rise above the bar; above,
        // the sides decide)
        const double low = std::max(bestValue, bar);
        const double first = TetObjectiveWithin({ objective, low, sides }, link[i], link[k], link[j], a);
        const double value =
          first <= low ? low : TetObjectiveWithin({ objective, low, first }, link[i], link[j], link[k], b);
        if (value > bestValue)
        {
          bestValue = value;
          split[i * m + k] = j;
        }
      }
      best[i * m + k] = bestValue;
    }
  }
  result.Quality = best[m - 1];
  static const ScratchSlot<std::vector<std::array<int, 2>>> stackSlot;
  auto& stack = stackSlot.Get();
  stack.assign(1, { 0, m - 1 });
  while (!stack.empty())
  {
    const auto [i, k] = stack.back();
    stack.pop_back();
    if (k - i < 2)
    {
      continue;
    }
    const int j = split[i * m + k];
    result.Triangles.push_back({ i, j, k });
    stack.push_back({ i, j });
    stack.push_back({ j, k });
  }
  return result;
}

std::vector<Tet> EdgeRemovalTets(
  Index a, Index b, const std::vector<Index>& link, const EdgeRemoval& removal)
{
  std::vector<Tet> tets;
  for (const auto& t : removal.Triangles)
  {
    const Index li = link[t[0]], lj = link[t[1]], lk = link[t[2]];
    tets.push_back({ li, lk, lj, a });
    tets.push_back({ li, lj, lk, b });
  }
  return tets;
}
} // namespace localremesh
