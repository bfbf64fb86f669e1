#include "Api/ThreadLoop.h"

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

namespace localremesh
{
namespace api
{
namespace
{
/// A short loop is a batch of tries of very unequal cost (a size change with
/// its neighbourhood reconnected can take 40 times another): one per chunk
/// balances the threads, as the filters' vtkSMPTools loop does.
constexpr std::int64_t kOnePerChunk = 256;
}

int ThreadCount(int threads)
{
  return threads > 0 ? threads : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

ParallelForFunction ThreadLoop(int threads)
{
  const int count = ThreadCount(threads);
  if (count == 1)
  {
    return {};
  }
  return [count](std::int64_t n, const std::function<void(std::int64_t, std::int64_t)>& body) {
    const std::int64_t chunk = n <= kOnePerChunk ? 1 : std::max<std::int64_t>(1, n / (8 * count));
    std::atomic<std::int64_t> next{ 0 };
    const auto work = [&]() {
      for (std::int64_t begin = next.fetch_add(chunk); begin < n; begin = next.fetch_add(chunk))
      {
        body(begin, std::min(n, begin + chunk));
      }
    };
    const int helpers = static_cast<int>(std::min<std::int64_t>(count, (n + chunk - 1) / chunk)) - 1;
    std::vector<std::thread> pool;
    pool.reserve(std::max(helpers, 0));
    for (int t = 0; t < helpers; ++t)
    {
      pool.emplace_back(work);
    }
    work();
    for (std::thread& t : pool)
    {
      t.join();
    }
  };
}
} // namespace api
} // namespace localremesh
