#include "Base/ParallelFor.h"
#include "Base/ThreadScratch.h"

#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <set>
#include <thread>

using namespace localremesh;

namespace
{
const ScratchSlot<std::vector<int>> slot;

// What a lease on a new thread finds in the slot (and the slot's address).
std::pair<std::vector<int>, const void*> SeenOnANewThread(int write)
{
  std::pair<std::vector<int>, const void*> seen;
  std::thread([&] {
    const ScratchLease lease;
    std::vector<int>& v = slot.Get();
    seen = { v, &v };
    v.push_back(write);
  }).join();
  return seen;
}
}

// The point of the pool: a thread that ends hands its scratch on, so a loop
// on new threads (vtkSMPTools' STDThread backend) finds it as left.
TEST(ThreadScratch, ALeaseEndedOnOneThreadIsLentToTheNextThread)
{
  const auto first = SeenOnANewThread(7);
  const auto second = SeenOnANewThread(8);
  EXPECT_EQ(second.second, first.second);
  ASSERT_FALSE(second.first.empty());
  EXPECT_EQ(second.first.back(), 7);
}

TEST(ThreadScratch, ThreadsInParallelGetTheirOwnAndANestedLeaseKeepsTheOuterOne)
{
  std::set<const void*> seen;
  std::mutex m;
  const ParallelForFunction twoThreads = [](std::int64_t n, const std::function<void(std::int64_t, std::int64_t)>& body) {
    std::thread other(body, n / 2, n);
    body(0, n / 2);
    other.join();
  };
  std::atomic<int> inside{ 0 };
  RunParallel(twoThreads, 2, [&](std::int64_t, std::int64_t) {
    const void* outer = &slot.Get();
    {
      const ScratchLease nested;
      EXPECT_EQ(&slot.Get(), outer);
    }
    EXPECT_EQ(&slot.Get(), outer);
    ++inside;
    while (inside < 2) // both chunks hold their set at once
      std::this_thread::yield();
    const std::lock_guard<std::mutex> lock(m);
    seen.insert(outer);
  });
  EXPECT_EQ(seen.size(), 2u);
}

TEST(ThreadScratch, ARunFreesTheSetsWhenItEnds)
{
  std::thread([] {
    const ScratchRun run;
    slot.Get().assign(5, 1);
  }).join();
  // the next thread starts from a new, empty set
  EXPECT_TRUE(SeenOnANewThread(9).first.empty());
}
