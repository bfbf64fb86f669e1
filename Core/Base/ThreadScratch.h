// Scratch space of the hot paths (the dynamic programmes, star walks, local
// copies), one set per running thread, kept from one parallel loop to the next.
//
// Why not thread_local vectors: vtkSMPTools' STDThread backend (VTK 9.2) starts
// new threads for every loop, so such vectors were allocated again in every
// loop, and each registered its destructor under the dynamic loader's lock,
// for which the threads queued in pvpython, with ParaView's hundreds of
// libraries loaded (bench/RESULTS-loop.md, run Z). Instead RunParallel lends
// every chunk of a loop a set from a pool (ScratchLease); a thread that asks
// outside any lease keeps the set it gets for its lifetime (the main thread:
// one set).
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

namespace localremesh
{
namespace detail
{
struct ScratchItem
{
  virtual ~ScratchItem() = default;
};
template <typename T>
struct ScratchOf final : ScratchItem
{
  T Value{};
};
/// One object per slot, made when first asked for.
struct ScratchSet
{
  std::vector<std::unique_ptr<ScratchItem>> Items;
};
ScratchSet& HeldScratch();
std::size_t NewScratchIndex();
} // namespace detail

/// A call site's scratch object, one per thread: declare the slot `static
/// const` where it is used; Get() gives this thread's T as the last use on
/// this thread left it.
template <typename T>
class ScratchSlot
{
public:
  ScratchSlot()
    : Index(detail::NewScratchIndex())
  {
  }
  T& Get() const
  {
    auto& items = detail::HeldScratch().Items;
    if (items.size() <= this->Index)
    {
      items.resize(this->Index + 1);
    }
    if (!items[this->Index])
    {
      items[this->Index] = std::make_unique<detail::ScratchOf<T>>();
    }
    return static_cast<detail::ScratchOf<T>&>(*items[this->Index]).Value;
  }

private:
  std::size_t Index;
};

/// Lends the calling thread a scratch set from the pool for the lease's scope,
/// unless it holds one already (a nested lease, or a thread that keeps its own).
class ScratchLease
{
public:
  ScratchLease();
  ~ScratchLease();
  ScratchLease(const ScratchLease&) = delete;
  ScratchLease& operator=(const ScratchLease&) = delete;

private:
  bool Lent = false;
};

/// One whole run (a filter's execution): the calling thread works on a leased
/// set, and when the run ends every set no thread holds is freed, so that a
/// ParaView session keeps no scratch space (sized to the last mesh) between runs.
class ScratchRun
{
public:
  ScratchRun() = default;
  ~ScratchRun();
  ScratchRun(const ScratchRun&) = delete;
  ScratchRun& operator=(const ScratchRun&) = delete;

private:
  std::unique_ptr<ScratchLease> Lease = std::make_unique<ScratchLease>();
};
} // namespace localremesh
