#include "Mesh/Conformity.h"

#include <algorithm>
#include <mutex>

namespace localremesh
{
OverSharedFaces FindOverSharedFaces(
  const std::vector<Tet>& tets, Index numberOfPoints, const ParallelForFunction& parallelFor)
{
  // counting sort of the faces by their smallest node, the other two packed
  // in one key: O(n), each bucket a few dozen keys
  std::vector<std::int64_t> offsets(std::size_t(numberOfPoints) + 1, 0);
  for (const Tet& t : tets)
  {
    for (int f = 0; f < 4; ++f)
    {
      ++offsets[FaceKey(t, f)[0] + 1];
    }
  }
  for (Index v = 0; v < numberOfPoints; ++v)
  {
    offsets[v + 1] += offsets[v];
  }
  std::vector<std::uint64_t> faces(offsets.back());
  {
    std::vector<std::int64_t> fill(offsets.begin(), offsets.end() - 1);
    for (const Tet& t : tets)
    {
      for (int f = 0; f < 4; ++f)
      {
        const FaceKeyType k = FaceKey(t, f);
        faces[fill[k[0]]++] = (std::uint64_t(k[1]) << 32) | std::uint32_t(k[2]);
      }
    }
  }
  OverSharedFaces result;
  std::mutex merge;
  RunParallel(parallelFor, numberOfPoints, [&](std::int64_t begin, std::int64_t end) {
    OverSharedFaces local;
    for (std::int64_t v = begin; v < end; ++v)
    {
      const auto first = faces.begin() + offsets[v], last = faces.begin() + offsets[v + 1];
      std::sort(first, last);
      for (auto run = first; run != last;)
      {
        const auto next = std::find_if(run + 1, last, [&run](std::uint64_t k) { return k != *run; });
        if (next - run > 2)
        {
          if (local.Count++ == 0)
          {
            local.First = { Index(v), Index(*run >> 32), Index(*run & 0xffffffffu) };
            local.FirstShares = int(next - run);
          }
        }
        run = next;
      }
    }
    const std::lock_guard<std::mutex> lock(merge);
    if (local.Count > 0 && (result.Count == 0 || local.First < result.First))
    {
      std::swap(local.Count, result.Count);
      std::swap(local.First, result.First);
      std::swap(local.FirstShares, result.FirstShares);
    }
    result.Count += local.Count;
  });
  // the lowest tet with the first face, for the message
  for (std::size_t t = 0; t < tets.size() && result.Count > 0 && result.FirstTet == kNoIndex; ++t)
  {
    for (int f = 0; f < 4; ++f)
    {
      if (FaceKey(tets[t], f) == result.First)
      {
        result.FirstTet = Index(t);
      }
    }
  }
  return result;
}
} // namespace localremesh
