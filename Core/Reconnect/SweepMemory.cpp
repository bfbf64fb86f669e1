#include "Reconnect/SweepMemory.h"

#include "Mesh/MeshStatistics.h"

#include "Reconnect/Reconnection.h"

#include <algorithm>
#include <atomic>
#include <cstring>

namespace localremesh
{
namespace
{
// splitmix64's finaliser: every input bit reaches every output bit.
std::uint64_t Mix(std::uint64_t x)
{
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

std::uint64_t Combine(std::uint64_t seed, std::uint64_t value)
{
  return Mix(seed ^ Mix(value));
}

std::uint64_t Bits(double x)
{
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}
} // namespace

std::uint64_t SweepOptionsKey(const ReconnectionOptions& options)
{
  std::uint64_t key = Combine(0, static_cast<std::uint64_t>(options.Quality));
  key = Combine(key, static_cast<std::uint64_t>(options.MaxRingSize));
  key = Combine(key, options.MultiFaceRemoval ? 1 : 0);
  key = Combine(key, static_cast<std::uint64_t>(options.MaxFaces));
  key = options.PlanarBoundary ? Combine(key, 1) : key; // (the keys without it as before)
  return Combine(key, Bits(options.MinimumImprovement));
}

std::vector<std::uint64_t> NeighbourhoodKeys(const TetMesh& mesh, const std::vector<std::int64_t>& region,
  std::uint64_t optionsKey, const ParallelForFunction& parallelFor)
{
  const Index slots = mesh.NumberOfSlots();
  // each node by its coordinates, then each tet by its corners (in its own
  // order) and region
  std::vector<std::uint64_t> node(mesh.NumberOfPoints());
  RunParallel(parallelFor, mesh.NumberOfPoints(), [&](std::int64_t begin, std::int64_t end) {
    for (Index v = static_cast<Index>(begin); v < static_cast<Index>(end); ++v)
    {
      const Vec3& p = mesh.Point(v);
      node[v] = Combine(Combine(Mix(Bits(p[0])), Bits(p[1])), Bits(p[2]));
    }
  });
  std::vector<std::uint64_t> own(slots, 0);
  RunParallel(parallelFor, slots, [&](std::int64_t begin, std::int64_t end) {
    for (Index t = static_cast<Index>(begin); t < static_cast<Index>(end); ++t)
    {
      if (mesh.IsAlive(t))
      {
        const Tet& n = mesh.Nodes(t);
        const std::uint64_t h = Combine(region.empty() ? 0 : static_cast<std::uint64_t>(region[t]), node[n[0]]);
        own[t] = Combine(Combine(Combine(h, node[n[1]]), node[n[2]]), node[n[3]]);
      }
    }
  });
  // each node by the tets around it: a sum, so the order of the tets does not matter
  std::vector<std::uint64_t> around(mesh.NumberOfPoints(), 0);
  for (Index t = 0; t < slots; ++t)
  {
    for (Index v : mesh.Nodes(t))
    {
      around[v] += own[t]; // (0 for a free slot)
    }
  }
  std::vector<std::uint64_t> keys(slots, 0);
  RunParallel(parallelFor, slots, [&](std::int64_t begin, std::int64_t end) {
    for (Index t = static_cast<Index>(begin); t < static_cast<Index>(end); ++t)
    {
      if (mesh.IsAlive(t))
      {
        std::uint64_t k = Combine(optionsKey, own[t]);
        for (Index v : mesh.Nodes(t))
        {
          k = Combine(k, around[v]);
        }
        keys[t] = k | 1; // (never 0)
      }
    }
  });
  return keys;
}

bool NothingToGain(const TrackedMesh& tracked, const ReconnectionOptions& options, const StageContext& context,
  ReconnectionReport& report)
{
  const TetMesh& mesh = tracked.Mesh;
  const Index slots = mesh.NumberOfSlots();
  if (!context.SweepMemory || context.SweepMemory->size() != static_cast<std::size_t>(slots) ||
    options.ThresholdSweep.empty())
  {
    return false;
  }
  const std::vector<std::uint64_t>& memory = *context.SweepMemory;
  // One pass rates every tet for the summaries, and stops early (a run whose
  // mesh moved, every key changed) at a tet below the top threshold whose key
  // does not hold.
  const double top = *std::max_element(options.ThresholdSweep.begin(), options.ThresholdSweep.end());
  const std::vector<std::uint64_t> keys = NeighbourhoodKeys(mesh, tracked.Regions, SweepOptionsKey(options), context.ParallelFor);
  std::vector<double> quality(slots, kInvalidTetQuality);
  std::atomic<bool> lookAgain{ false };
  RunParallel(context.ParallelFor, slots, [&](std::int64_t begin, std::int64_t end) {
    for (Index t = static_cast<Index>(begin); t < static_cast<Index>(end) && !lookAgain.load(std::memory_order_relaxed); ++t)
    {
      if (mesh.IsAlive(t))
      {
        const Tet& n = mesh.Nodes(t);
        quality[t] =
          TetObjective(options.Quality, mesh.Point(n[0]), mesh.Point(n[1]), mesh.Point(n[2]), mesh.Point(n[3]));
        if (quality[t] < top && memory[t] != keys[t])
        {
          lookAgain = true;
        }
      }
    }
  });
  if (lookAgain)
  {
    return false;
  }
  ObjectiveSummary before = SummariseObjective(mesh, quality, options.ThresholdSweep);
  report.MinBefore = before.Minimum;
  report.MeanBefore = before.Mean;
  report.InvertedBefore = before.Inverted;
  report.BelowBefore = std::move(before.Below);
  if (report.InvertedBefore > 0)
  {
    return false; // (a tangled mesh is swept whatever it remembers)
  }
  report.EdgeRemovals.assign(options.MaxRingSize + 1, 0);
  report.FaceRemovals.assign(options.MaxFaces + 1, 0);
  report.MinAfter = report.MinBefore;
  report.MeanAfter = report.MeanBefore;
  report.InvertedAfter = report.InvertedBefore;
  report.BelowAfter = report.BelowBefore;
  return true;
}
} // namespace localremesh
