// How the core runs a loop in parallel without depending on VTK: the VTK
// filters pass a ParallelForFunction over vtkSMPTools, the core calls it
// through RunParallel.
#pragma once

#include "Base/ThreadScratch.h"

#include <cstdint>
#include <functional>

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
} // namespace localremesh
