// How the core runs a loop in parallel without depending on VTK: the VTK
// filters pass a ParallelForFunction over vtkSMPTools, the core calls it
// through RunParallel.
#pragma once

#include "Base/ThreadScratch.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <functional>
#include <vector>

namespace localremesh
{
using ParallelForFunction =
  std::function<void(std::int64_t n, const std::function<void(std::int64_t, std::int64_t)>& body)>;

/// body over [0, n): through parallelFor when set and n is at least
/// `parallelMinimum` (each chunk with scratch space lent: ThreadScratch.h),
/// else in one call (none when n is 0).
inline void RunParallel(const ParallelForFunction& parallelFor, std::int64_t n,
  const std::function<void(std::int64_t, std::int64_t)>& body, std::int64_t parallelMinimum = 1)
{
  if (parallelFor && n >= parallelMinimum)
  {
    parallelFor(n, [&body](std::int64_t begin, std::int64_t end) {
      const ScratchLease lease;
      body(begin, end);
    });
  }
  else if (n > 0)
  {
    body(0, n);
  }
}

/// part(begin, end) of each chunk of `chunk` indices of [0, n), found in
/// parallel (from `parallelMinimum` indices on), in chunk order: what joins
/// them in order gets the same on any number of threads.
template <typename Result, typename Part>
std::vector<Result> ParallelChunks(const ParallelForFunction& parallelFor, std::int64_t n, std::int64_t chunk,
  const Part& part, std::int64_t parallelMinimum = 1)
{
  std::vector<Result> results(static_cast<std::size_t>((n + chunk - 1) / chunk));
  RunParallel(
    parallelFor, static_cast<std::int64_t>(results.size()),
    [&](std::int64_t first, std::int64_t last) {
      for (std::int64_t c = first; c < last; ++c)
      {
        results[c] = part(c * chunk, std::min(n, (c + 1) * chunk));
      }
    },
    (parallelMinimum + chunk - 1) / chunk);
  return results;
}

/// K sums over [0, n) of part(begin, end) (which returns the K sums of its
/// range), in fixed blocks: each block's in order, then the blocks' in order,
/// so the same on any number of threads; in parallel from `parallelMinimum`.
template <std::size_t K, typename Part>
std::array<double, K> ParallelSums(
  const ParallelForFunction& parallelFor, std::int64_t n, const Part& part, std::int64_t parallelMinimum = 1)
{
  std::array<double, K> total{};
  for (const std::array<double, K>& s : ParallelChunks<std::array<double, K>>(parallelFor, n, 4096, part, parallelMinimum))
  {
    for (std::size_t k = 0; k < K; ++k)
    {
      total[k] += s[k];
    }
  }
  return total;
}
} // namespace localremesh
