#include "Reconnect/Reconnection.h"
#include "Reconnect/SweepMemory.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <numeric>
#include <set>

using namespace localremesh;

namespace
{
struct Swept
{
  TetMesh Mesh;
  std::vector<std::int64_t> Regions;
  std::vector<Index> Origin;
  std::vector<std::uint64_t> Memory;
  ReconnectionReport Report;
};

/// A jittered, squashed cube reconnected once, remembering.
Swept SweptOnce(const ReconnectionOptions& options, StageContext context = {})
{
  Swept s{ fixtures::DeformedKuhnCube(6, 0.35, 5), {}, {}, {}, {} };
  s.Origin.resize(s.Mesh.NumberOfSlots());
  std::iota(s.Origin.begin(), s.Origin.end(), 0);
  context.SweepMemory = &s.Memory;
  s.Report = fixtures::ReconnectLoose(s.Mesh, s.Regions, s.Origin, options, context);
  return s;
}

// NothingToGain on the swept mesh with its memory.
bool NothingLeft(Swept& s, const ReconnectionOptions& options, ReconnectionReport& report)
{
  StageContext remembering;
  remembering.SweepMemory = &s.Memory;
  return NothingToGain(fixtures::Tracked(s.Mesh, s.Regions), options, remembering, report);
}

std::vector<Tet> LiveTets(const TetMesh& mesh)
{
  std::vector<Tet> tets;
  for (Index t = 0; t < mesh.NumberOfSlots(); ++t)
  {
    if (mesh.IsAlive(t))
    {
      tets.push_back(mesh.Nodes(t));
    }
  }
  return tets;
}
} // namespace

TEST(SweepMemory, ASweepRemembersWhatItLookedAtAndTheNextHasNothingToDo)
{
  const ReconnectionOptions options;
  Swept s = SweptOnce(options);
  ASSERT_GT(s.Report.Changes(), 0);
  ASSERT_EQ(s.Memory.size(), static_cast<std::size_t>(s.Mesh.NumberOfSlots()));
  std::int64_t remembered = 0;
  for (Index t = 0; t < s.Mesh.NumberOfSlots(); ++t)
  {
    remembered += s.Memory[t] != 0;
    EXPECT_TRUE(s.Mesh.IsAlive(t) || s.Memory[t] == 0);
  }
  EXPECT_GE(remembered, s.Report.BelowAfter.back()); // every tet still below the top threshold
  ReconnectionReport unchanged;
  EXPECT_TRUE(NothingLeft(s, options, unchanged));
  EXPECT_EQ(unchanged.BelowBefore, s.Report.BelowAfter);
  EXPECT_EQ(unchanged.BelowAfter, s.Report.BelowAfter);
  EXPECT_DOUBLE_EQ(unchanged.MinBefore, s.Report.MinAfter);
  EXPECT_EQ(unchanged.Changes(), 0);
  // and a sweep given the memory looks at nothing, so changes nothing
  const std::vector<Tet> before = LiveTets(s.Mesh);
  StageContext again;
  again.SweepMemory = &s.Memory;
  EXPECT_EQ(fixtures::ReconnectLoose(s.Mesh, s.Regions, s.Origin, options, again).Changes(), 0);
  EXPECT_EQ(LiveTets(s.Mesh), before);
}

TEST(SweepMemory, RememberingDoesNotChangeTheFirstSweep)
{
  const ReconnectionOptions options;
  Swept remembering = SweptOnce(options);
  TetMesh plain = fixtures::DeformedKuhnCube(6, 0.35, 5);
  std::vector<std::int64_t> regions;
  std::vector<Index> origin(plain.NumberOfSlots());
  std::iota(origin.begin(), origin.end(), 0);
  fixtures::ReconnectLoose(plain, regions, origin, options);
  EXPECT_EQ(LiveTets(plain), LiveTets(remembering.Mesh));
}

TEST(SweepMemory, AMovedNodeChangesTheKeysAroundItAndNoOthers)
{
  const ReconnectionOptions options;
  Swept s = SweptOnce(options);
  const std::uint64_t key = SweepOptionsKey(options);
  const std::vector<std::uint64_t> before = NeighbourhoodKeys(s.Mesh, s.Regions, key, nullptr);
  // a node of a remembered tet (one below the top threshold), moved by a hair
  Index remembered = 0;
  while (s.Memory[remembered] == 0)
  {
    ++remembered;
  }
  const Index v = s.Mesh.Nodes(remembered)[0];
  Vec3 p = s.Mesh.Point(v);
  p[0] = std::nextafter(p[0], 2.0);
  s.Mesh.SetPoint(v, p);
  const std::vector<std::uint64_t> after = NeighbourhoodKeys(s.Mesh, s.Regions, key, nullptr);
  std::set<Index> near; // the nodes of the tets around v: their sums saw v's tets change
  for (Index t : s.Mesh.VertexStar(v))
  {
    near.insert(s.Mesh.Nodes(t).begin(), s.Mesh.Nodes(t).end());
  }
  std::int64_t changed = 0;
  for (Index t = 0; t < s.Mesh.NumberOfSlots(); ++t)
  {
    if (!s.Mesh.IsAlive(t))
    {
      continue;
    }
    const Tet& n = s.Mesh.Nodes(t);
    const bool touches = near.count(n[0]) || near.count(n[1]) || near.count(n[2]) || near.count(n[3]);
    EXPECT_EQ(before[t] != after[t], touches) << "tet " << t;
    changed += before[t] != after[t];
  }
  EXPECT_GT(changed, 0);
  ReconnectionReport report;
  EXPECT_FALSE(NothingLeft(s, options, report));
}

TEST(SweepMemory, TheKeysTellTheOptionsThatDecideAChangeApart)
{
  const ReconnectionOptions base;
  auto differs = [&base](auto change) {
    ReconnectionOptions other = base;
    change(other);
    return SweepOptionsKey(other) != SweepOptionsKey(base);
  };
  EXPECT_TRUE(differs([](ReconnectionOptions& o) { o.Quality = Objective::SF; }));
  EXPECT_TRUE(differs([](ReconnectionOptions& o) { o.MaxRingSize = 6; }));
  EXPECT_TRUE(differs([](ReconnectionOptions& o) { o.MultiFaceRemoval = false; }));
  EXPECT_TRUE(differs([](ReconnectionOptions& o) { o.MinimumImprovement = 0.05; }));
  // a tet with nothing to gain has nothing at any threshold
  EXPECT_FALSE(differs([](ReconnectionOptions& o) { o.ThresholdSweep = { 0.2 }; }));
  // regions are part of the key
  Swept s = SweptOnce(base);
  std::vector<std::int64_t> regions(s.Mesh.NumberOfSlots(), 0);
  regions[0] = 1;
  EXPECT_NE(NeighbourhoodKeys(s.Mesh, regions, 0, nullptr)[0], NeighbourhoodKeys(s.Mesh, {}, 0, nullptr)[0]);
}

TEST(SweepMemory, AnAbortedSweepRemembersNothing)
{
  StageContext aborting;
  aborting.Progress = [](double) { return false; };
  Swept s = SweptOnce({}, aborting);
  ASSERT_TRUE(s.Report.Aborted);
  for (std::uint64_t k : s.Memory)
  {
    EXPECT_EQ(k, 0u);
  }
}
