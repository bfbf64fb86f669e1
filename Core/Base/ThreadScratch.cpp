#include "Base/ThreadScratch.h"

#include <atomic>
#include <mutex>

namespace localremesh
{
namespace
{
std::mutex PoolMutex;
std::vector<std::unique_ptr<detail::ScratchSet>>& Pool()
{
  static std::vector<std::unique_ptr<detail::ScratchSet>> pool; // the sets no thread holds
  return pool;
}

std::unique_ptr<detail::ScratchSet> Take()
{
  const std::lock_guard<std::mutex> lock(PoolMutex);
  auto& pool = Pool();
  if (pool.empty())
  {
    return std::make_unique<detail::ScratchSet>();
  }
  std::unique_ptr<detail::ScratchSet> set = std::move(pool.back());
  pool.pop_back();
  return set;
}

// (a plain pointer: nothing to destroy when a thread ends)
thread_local detail::ScratchSet* Held = nullptr;
} // namespace

namespace detail
{
ScratchSet& HeldScratch()
{
  if (!Held)
  {
    Held = Take().release(); // outside any lease: the thread's own for good
  }
  return *Held;
}

std::size_t NewScratchIndex()
{
  static std::atomic<std::size_t> next{ 0 };
  return next++;
}
} // namespace detail

ScratchLease::ScratchLease()
{
  if (!Held)
  {
    Held = Take().release();
    this->Lent = true;
  }
}

ScratchLease::~ScratchLease()
{
  if (this->Lent)
  {
    const std::lock_guard<std::mutex> lock(PoolMutex);
    Pool().emplace_back(Held);
    Held = nullptr;
  }
}

ScratchRun::~ScratchRun()
{
  this->Lease.reset();
  const std::lock_guard<std::mutex> lock(PoolMutex);
  Pool().clear();
}
} // namespace localremesh
