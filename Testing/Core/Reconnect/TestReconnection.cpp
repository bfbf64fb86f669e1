#include "Base/TetTopology.h"
#include "Mesh/MeshInvariants.h"
#include "Reconnect/Reconnection.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <random>
#include <thread>

using namespace localremesh;

namespace
{
struct ReconnectRun
{
  TetMesh Before, After;
  ReconnectionReport Report;
  std::vector<Index> Origin;
};

ReconnectRun Reconnected(
  const ReconnectionOptions& options, std::vector<std::int64_t> regions = {}, const StageContext& context = {})
{
  ReconnectRun run{ fixtures::DeformedKuhnCube(6, 0.35, 5), {}, {}, {} };
  run.After = run.Before;
  run.Origin.resize(run.After.NumberOfSlots());
  for (Index t = 0; t < run.After.NumberOfSlots(); ++t)
    run.Origin[t] = t;
  run.Report = fixtures::ReconnectLoose(run.After, regions, run.Origin, options, context);
  return run;
}

}

TEST(Reconnection, ImprovesADeformedCubeAndKeepsEveryInvariant)
{
  ReconnectionOptions options;
  const ReconnectRun run = Reconnected(options);
  const InvariantReport check = CheckInvariants({ &run.Before, {}, {} }, { &run.After, {}, {} }, {}, {});
  for (const auto& v : check.Violations)
    ADD_FAILURE() << v;
  EXPECT_EQ(check.PointsMoved, 0);
  EXPECT_EQ(check.PointsCreated, 0);
  EXPECT_GT(run.Report.MinAfter, run.Report.MinBefore);
  EXPECT_GT(run.Report.MeanAfter, run.Report.MeanBefore);
  std::int64_t flips = 0;
  for (auto n : run.Report.EdgeRemovals)
    flips += n;
  for (auto n : run.Report.FaceRemovals)
    flips += n;
  EXPECT_GT(flips, 0);
  EXPECT_GT(run.Report.EdgeRemovals[3], 0); // 3-2 flips
  EXPECT_GT(run.Report.FaceRemovals[1], 0); // 2-3 flips
  for (std::size_t i = 0; i < run.Report.BelowBefore.size(); ++i)
    EXPECT_LE(run.Report.BelowAfter[i], run.Report.BelowBefore[i]);
  // every tet inherits from a tet of the input
  for (Index t = 0; t < run.After.NumberOfSlots(); ++t)
    if (run.After.IsAlive(t))
      EXPECT_TRUE(run.Origin[t] >= 0 && run.Origin[t] < run.Before.NumberOfSlots());
}

TEST(Reconnection, ChangeMadeSeesEveryChangeOfTheReport)
{
  ReconnectionOptions options;
  std::vector<ReconnectionChange> changes;
  options.ChangeMade = [&changes](const ReconnectionChange& change) { changes.push_back(change); };
  const ReconnectRun run = Reconnected(options);
  std::vector<std::int64_t> edges(run.Report.EdgeRemovals.size(), 0), faces(run.Report.FaceRemovals.size(), 0);
  for (const ReconnectionChange& change : changes)
  {
    EXPECT_GT(change.QualityAfter, change.QualityBefore);
    auto& histogram = change.EdgeRemoval ? edges : faces;
    ASSERT_GE(change.Size, change.EdgeRemoval ? 3 : 1);
    ASSERT_LT(change.Size, static_cast<int>(histogram.size()));
    ++histogram[change.Size];
  }
  EXPECT_GT(changes.size(), 0u);
  EXPECT_EQ(edges, run.Report.EdgeRemovals);
  EXPECT_EQ(faces, run.Report.FaceRemovals);
  // the same records, in the same order, when the search runs on two threads
  std::vector<ReconnectionChange> parallel;
  options.ChangeMade = [&parallel](const ReconnectionChange& change) { parallel.push_back(change); };
  StageContext twoThreads;
  twoThreads.ParallelFor = fixtures::TwoThreads;
  Reconnected(options, {}, twoThreads);
  ASSERT_EQ(parallel.size(), changes.size());
  for (std::size_t i = 0; i < changes.size(); ++i)
  {
    EXPECT_EQ(parallel[i].EdgeRemoval, changes[i].EdgeRemoval);
    EXPECT_EQ(parallel[i].Size, changes[i].Size);
    EXPECT_EQ(parallel[i].QualityBefore, changes[i].QualityBefore);
    EXPECT_EQ(parallel[i].QualityAfter, changes[i].QualityAfter);
  }
}

TEST(Reconnection, InterfacesStay)
{
  TetMesh probe = fixtures::DeformedKuhnCube(6, 0.35, 5);
  const auto regions = fixtures::HalfRegions(probe);
  ReconnectionOptions options;
  const ReconnectRun run = Reconnected(options, regions);
  // regions of the output: the origin's region
  std::vector<std::int64_t> after(run.After.NumberOfSlots());
  for (Index t = 0; t < run.After.NumberOfSlots(); ++t)
    after[t] = run.After.IsAlive(t) ? regions[run.Origin[t]] : 0;
  const InvariantReport check =
    CheckInvariants({ &run.Before, regions, {} }, { &run.After, after, {} }, {}, {});
  for (const auto& v : check.Violations)
    ADD_FAILURE() << v;
}

TEST(Reconnection, SecondRunOnlyImproves)
{
  ReconnectionOptions options;
  ReconnectRun run = Reconnected(options);
  std::vector<std::int64_t> regions;
  const ReconnectionReport again =
    fixtures::ReconnectLoose(run.After, regions, run.Origin, options);
  EXPECT_GE(again.MinAfter, again.MinBefore);
  EXPECT_DOUBLE_EQ(again.MinBefore, run.Report.MinAfter);
  EXPECT_EQ(run.After.CheckAdjacency(), "");
}

TEST(Reconnection, EdgeRemovalOnlyAndRingLimit)
{
  ReconnectionOptions options;
  options.MultiFaceRemoval = false;
  options.MaxRingSize = 4;
  const ReconnectRun run = Reconnected(options);
  for (auto n : run.Report.FaceRemovals)
    EXPECT_EQ(n, 0);
  for (std::size_t m = 5; m < run.Report.EdgeRemovals.size(); ++m)
    EXPECT_EQ(run.Report.EdgeRemovals[m], 0);
  EXPECT_GT(run.Report.EdgeRemovals[3] + run.Report.EdgeRemovals[4], 0);
}

TEST(Reconnection, MinimumImprovementMeansFewerChanges)
{
  ReconnectionOptions options;
  const ReconnectRun all = Reconnected(options);
  options.MinimumImprovement = 0.2;
  const ReconnectRun fewer = Reconnected(options);
  auto total = [](const ReconnectionReport& r) {
    std::int64_t n = 0;
    for (auto x : r.EdgeRemovals)
      n += x;
    for (auto x : r.FaceRemovals)
      n += x;
    return n;
  };
  EXPECT_LT(total(fewer.Report), total(all.Report));
}

TEST(Reconnection, AbortLeavesAValidMesh)
{
  StageContext aborting;
  int calls = 0;
  aborting.Progress = [&calls](double) { return ++calls < 2; };
  const ReconnectRun run = Reconnected({}, {}, aborting);
  EXPECT_TRUE(run.Report.Aborted);
  EXPECT_EQ(run.After.CheckAdjacency(), "");
}

TEST(Reconnection, ParallelSearchGivesTheSequentialResult)
{
  ReconnectionOptions options;
  const ReconnectRun sequential = Reconnected(options);
  // two threads, each a half of every batch
  StageContext twoThreads;
  twoThreads.ParallelFor = fixtures::TwoThreads;
  const ReconnectRun parallel = Reconnected(options, {}, twoThreads);
  ASSERT_EQ(parallel.After.NumberOfSlots(), sequential.After.NumberOfSlots());
  for (Index t = 0; t < parallel.After.NumberOfSlots(); ++t)
  {
    ASSERT_EQ(parallel.After.IsAlive(t), sequential.After.IsAlive(t));
    if (parallel.After.IsAlive(t))
      ASSERT_EQ(parallel.After.Nodes(t), sequential.After.Nodes(t));
  }
  EXPECT_EQ(parallel.Report.EdgeRemovals, sequential.Report.EdgeRemovals);
  EXPECT_EQ(parallel.Report.FaceRemovals, sequential.Report.FaceRemovals);
}

TEST(Reconnection, TangledInputIsNeverMadeWorse)
{
  // jitter interior nodes hard enough to invert tets, without any validity check
  for (unsigned seed : { 1u, 2u, 3u })
  {
    TetMesh cube = fixtures::KuhnCube(5);
    std::vector<Vec3> points = cube.GetPoints();
    std::vector<Tet> tets;
    for (Index t = 0; t < cube.NumberOfSlots(); ++t)
      tets.push_back(cube.Nodes(t));
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-0.18, 0.18);
    for (Vec3& p : points)
    {
      const bool boundary = p[0] == 0 || p[0] == 1 || p[1] == 0 || p[1] == 1 || p[2] == 0 || p[2] == 1;
      if (!boundary)
        p = { p[0] + u(rng), p[1] + u(rng), p[2] + u(rng) };
    }
    TetMesh before(points, tets);
    ASSERT_EQ(before.BuildAdjacency(), "");
    TetMesh after = before;
    std::vector<Index> origin(after.NumberOfSlots());
    for (Index t = 0; t < after.NumberOfSlots(); ++t)
      origin[t] = t;
    std::vector<std::int64_t> regions;
    const ReconnectionReport report =
      fixtures::ReconnectLoose(after, regions, origin, ReconnectionOptions());
    const InvariantReport check = CheckInvariants({ &before, {}, {} }, { &after, {}, {} }, {}, {});
    for (const auto& v : check.Violations)
      ADD_FAILURE() << "seed " << seed << ": " << v;
    ASSERT_GT(report.InvertedBefore, 0) << "seed " << seed;
    EXPECT_LT(report.InvertedAfter, report.InvertedBefore) << "seed " << seed;
    EXPECT_EQ(check.InvertedAfter, report.InvertedAfter);
    // every edge still has one proper ring or fan of tets around it
    for (Index t = 0; t < after.NumberOfSlots(); ++t)
    {
      for (int e = 0; e < 6 && after.IsAlive(t); ++e)
      {
        const Tet& n = after.Nodes(t);
        const Index a = n[kTetEdges[e][0]], b = n[kTetEdges[e][1]];
        TetMesh::EdgeRing ring;
        ASSERT_TRUE(after.GetEdgeRing(a, b, t, ring)) << "seed " << seed;
        Index count = 0;
        for (Index s = 0; s < after.NumberOfSlots(); ++s)
        {
          const Tet& m = after.Nodes(s);
          count += after.IsAlive(s) && std::find(m.begin(), m.end(), a) != m.end() &&
            std::find(m.begin(), m.end(), b) != m.end();
        }
        ASSERT_EQ(Index(ring.Ring.size()), count) << "edge with two separate fans, seed " << seed;
      }
    }
  }
}

// With LookAtNewTetsOnly, every change removes the tet looked at or a tet the
// sweep made: the sweep follows its own tets and leaves the others as they are.
TEST(Reconnection, LookAtNewTetsOnlyFollowsItsOwnTets)
{
  const auto changesAwayFromOwnTets = [](bool newTetsOnly) {
    TrackedMesh tracked = fixtures::Tracked(fixtures::DeformedKuhnCube(6, 0.35, 5));
    const TetMesh& mesh = tracked.Mesh;
    Index worst = 0;
    std::vector<double> quality(mesh.NumberOfSlots());
    for (Index t = 0; t < mesh.NumberOfSlots(); ++t)
    {
      Vec3 p[4];
      mesh.GetTetPoints(t, p);
      quality[t] = TetObjective(Objective::EAS, p[0], p[1], p[2], p[3]);
      worst = quality[t] < quality[worst] ? t : worst;
    }
    std::vector<Tet> before(mesh.NumberOfSlots());
    std::vector<char> own(mesh.NumberOfSlots(), 0), madeNow;
    std::size_t logged = 0; // tracked.Made read so far
    for (Index t = 0; t < mesh.NumberOfSlots(); ++t)
      before[t] = mesh.Nodes(t);
    own[worst] = 1;
    int away = 0, changes = 0;
    ReconnectionOptions options;
    options.ThresholdSweep = { 0.5 };
    options.LookAt = [worst](Index t) { return t == worst; };
    options.LookAtNewTetsOnly = newTetsOnly;
    options.ChangeMade = [&](const ReconnectionChange&) {
      ++changes;
      for (; logged < tracked.Made.size(); ++logged)
      {
        const Index s = tracked.Made[logged];
        madeNow.resize(std::max(madeNow.size(), std::size_t(s) + 1), 0);
        madeNow[s] = 1;
      }
      bool fromOwn = false;
      for (Index t = 0; t < Index(before.size()); ++t)
      {
        const bool removed = before[t][0] != kNoIndex && (!mesh.IsAlive(t) || mesh.Nodes(t) != before[t]);
        fromOwn = fromOwn || (removed && own[t]);
      }
      away += !fromOwn;
      before.resize(mesh.NumberOfSlots(), Tet{ kNoIndex, kNoIndex, kNoIndex, kNoIndex });
      own.resize(mesh.NumberOfSlots(), 0);
      madeNow.resize(mesh.NumberOfSlots(), 0);
      for (Index t = 0; t < mesh.NumberOfSlots(); ++t)
      {
        if (!mesh.IsAlive(t))
          before[t] = Tet{ kNoIndex, kNoIndex, kNoIndex, kNoIndex };
        else if (mesh.Nodes(t) != before[t])
          before[t] = mesh.Nodes(t), own[t] = madeNow[t];
        madeNow[t] = 0;
      }
    };
    Reconnect(tracked, options);
    EXPECT_GT(changes, 1);
    EXPECT_EQ(mesh.CheckAdjacency(), "");
    return away;
  };
  EXPECT_EQ(changesAwayFromOwnTets(true), 0);
  EXPECT_GT(changesAwayFromOwnTets(false), 0); // (what the option changes)
}

namespace
{
// Two tets on the quad a c b d of the plane z = 0 (diagonal a b, long), apex e;
// `lift` raises d off the plane.
TetMesh TwoTetsOnAQuad(double lift)
{
  const std::vector<Vec3> points = { { -1, 0, 0 }, { 1, 0, 0 }, { 0, -0.3, 0 }, { 0, 0.3, lift }, { 0, 0, 0.5 } };
  std::vector<Tet> tets = { { 0, 1, 2, 4 }, { 0, 1, 3, 4 } };
  for (Tet& t : tets)
  {
    if (Orient3D(points[t[0]], points[t[1]], points[t[2]], points[t[3]]) < 0)
    {
      std::swap(t[2], t[3]);
    }
  }
  TetMesh mesh(points, tets);
  mesh.BuildAdjacency();
  return mesh;
}

ReconnectionReport ReconnectedQuad(TetMesh& mesh, bool planarBoundary)
{
  std::vector<Index> origin = { 0, 1 };
  std::vector<std::int64_t> regions;
  ReconnectionOptions options;
  if (planarBoundary)
  {
    options.PlanarBoundary = [](const FaceKeyType&) { return true; };
  }
  return fixtures::ReconnectLoose(mesh, regions, origin, options);
}

InvariantReport CheckedQuad(const TetMesh& before, const TetMesh& after, bool planarPatches)
{
  InvariantRules rules;
  rules.PlanarPatchesMayChange = planarPatches;
  return CheckInvariants({ &before, {}, {} }, { &after, {}, {} }, {}, rules);
}
}

// Beyond the paper (issue 24): a boundary edge of a planar patch goes as an
// interior edge does, only when asked, and the checker accepts the new
// triangulation of the patch only under its planar rule.
TEST(Reconnection, PlanarBoundaryFlipsOnlyWhenAskedAndStaysInThePlane)
{
  const TetMesh before = TwoTetsOnAQuad(0);
  TetMesh kept = before, flipped = before;
  EXPECT_EQ(ReconnectedQuad(kept, false).Changes(), 0);
  const ReconnectionReport report = ReconnectedQuad(flipped, true);
  ASSERT_EQ(report.BoundaryFlips, 1);
  EXPECT_EQ(report.EdgeRemovals[2], 1);
  EXPECT_GT(report.MinAfter, report.MinBefore);
  EXPECT_EQ(flipped.CheckAdjacency(), "");
  for (Index t = 0; t < flipped.NumberOfSlots(); ++t)
  {
    if (flipped.IsAlive(t))
    {
      const Tet& n = flipped.Nodes(t);
      EXPECT_TRUE(std::find(n.begin(), n.end(), 2) != n.end() && std::find(n.begin(), n.end(), 3) != n.end())
        << "the new tets hold the other diagonal";
    }
  }
  EXPECT_FALSE(CheckedQuad(before, flipped, false).Violations.empty());
  const InvariantReport planar = CheckedQuad(before, flipped, true);
  for (const auto& v : planar.Violations)
    ADD_FAILURE() << v;
}

TEST(Reconnection, PlanarBoundaryLeavesABentQuadAndTheCheckerCatchesItsFlip)
{
  const TetMesh before = TwoTetsOnAQuad(0.01);
  TetMesh mesh = before;
  EXPECT_EQ(ReconnectedQuad(mesh, true).Changes(), 0);
  // forced: the same flip of the bent quad changes the surface
  std::vector<Tet> added = { { 2, 3, 4, 0 }, { 2, 3, 4, 1 } };
  for (Tet& t : added)
  {
    if (Orient3D(mesh.Point(t[0]), mesh.Point(t[1]), mesh.Point(t[2]), mesh.Point(t[3])) < 0)
    {
      std::swap(t[2], t[3]);
    }
  }
  std::string why;
  ASSERT_EQ(mesh.ReplaceTets({ 0, 1 }, added, false, &why, true).size(), 2u) << why;
  EXPECT_FALSE(CheckedQuad(before, mesh, true).Violations.empty());
}
