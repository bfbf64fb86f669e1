#include "Mesh/Conformity.h"

#include "Mesh/FaceBuckets.h"

#include <algorithm>
#include <mutex>

namespace localremesh
{
std::string RepeatedNodeProblem(const std::string& tet, Index node)
{
  return tet + " repeats node " + std::to_string(node);
}

std::string OverSharedFaceProblem(const FaceKeyType& face, const std::string& tet, std::int64_t tets)
{
  return "face (" + std::to_string(face[0]) + ", " + std::to_string(face[1]) + ", " + std::to_string(face[2]) +
    ") of " + tet + " is shared by " + std::to_string(tets) + " tets (non-manifold or duplicate tets)";
}

OverSharedFaces FindOverSharedFaces(
  const std::vector<Tet>& tets, Index numberOfPoints, const ParallelForFunction& parallelFor)
{
  // each face's other two nodes packed in one key
  FaceBuckets<std::uint64_t> buckets = BucketFaces<std::uint64_t>(
    std::int64_t(tets.size()), numberOfPoints, [&tets](std::int64_t t) { return &tets[t]; },
    [](std::int64_t, int, const FaceKeyType& k) { return (std::uint64_t(k[1]) << 32) | std::uint32_t(k[2]); });
  const std::vector<std::int64_t>& offsets = buckets.Offsets;
  std::vector<std::uint64_t>& faces = buckets.Entries;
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
