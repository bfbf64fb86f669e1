#include "Mesh/TetScoreCache.h"
#include "Reconnect/Reconnection.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

using namespace localremesh;

namespace
{
// An interior node of the mesh (on no boundary face) and the tets around it.
Index InteriorNode(const TetMesh& mesh)
{
  std::vector<char> boundary(mesh.NumberOfPoints(), 0);
  for (Index t = 0; t < mesh.NumberOfSlots(); ++t)
    for (int f = 0; f < 4; ++f)
      if (mesh.Neighbour(t, f) == kNoIndex)
        for (Index v : FaceKey(mesh.Nodes(t), f))
          boundary[v] = 1;
  return static_cast<Index>(std::find(boundary.begin(), boundary.end(), 0) - boundary.begin());
}

void ExpectSameTets(const TetMesh& a, const TetMesh& b)
{
  ASSERT_EQ(a.NumberOfSlots(), b.NumberOfSlots());
  for (Index t = 0; t < a.NumberOfSlots(); ++t)
  {
    ASSERT_EQ(a.IsAlive(t), b.IsAlive(t));
    if (a.IsAlive(t))
      ASSERT_EQ(a.Nodes(t), b.Nodes(t));
  }
}
}

TEST(TetScoreCache, ForgetsTheTetsThatChangedOrMovedAndOnlyThose)
{
  TetMesh mesh = fixtures::DeformedKuhnCube(3, 0.2, 3);
  TetScoreCache cache(mesh, Objective::EAS, {});
  cache.Sync();
  for (Index t = 0; t < mesh.NumberOfSlots(); ++t)
  {
    EXPECT_FALSE(cache.HasObjective(t));
    cache.SetObjective(t, 0.5);
    cache.SetType(t, Fine, 0.5);
  }
  cache.Sync(); // nothing changed
  for (Index t = 0; t < mesh.NumberOfSlots(); ++t)
    EXPECT_TRUE(cache.HasObjective(t) && cache.HasType(t));

  const Index v = InteriorNode(mesh);
  ASSERT_LT(v, mesh.NumberOfPoints());
  const std::vector<Index> star = mesh.VertexStar(v);
  Vec3 p = mesh.Point(v);
  p[0] += 1e-9;
  mesh.SetPoint(v, p);
  cache.Sync();
  for (Index t = 0; t < mesh.NumberOfSlots(); ++t)
  {
    const bool atV = std::find(star.begin(), star.end(), t) != star.end();
    EXPECT_EQ(cache.HasObjective(t), !atV) << "tet " << t;
    EXPECT_EQ(cache.HasType(t), !atV) << "tet " << t;
  }

  // a slot that holds other nodes: forgotten, even when it is alive again
  for (Index t = 0; t < mesh.NumberOfSlots(); ++t)
    cache.SetObjective(t, 0.5);
  const Index t0 = star.front();
  const Tet old = mesh.Nodes(t0);
  const std::vector<Index> made = mesh.ReplaceTets({ t0 }, { old }); // the same tet in a slot again
  cache.Sync();
  for (Index s : made)
    EXPECT_EQ(cache.HasObjective(s), mesh.Nodes(s) == old && s == t0);
}

TEST(TetScoreCache, SweepsSharingItGiveWhatFreshSweepsGive)
{
  // two sweeps with a node moved between them, once with one cache for both and
  // once with none: a stale entry would change what the second sweep does
  ReconnectionOptions options;
  TrackedMesh shared = fixtures::Tracked(fixtures::DeformedKuhnCube(6, 0.35, 5));
  TrackedMesh fresh = shared;
  TetScoreCache cache(shared.Mesh, options.Quality, {});
  StageContext withCache;
  withCache.Scores = &cache;
  options.ThresholdSweep = { 0.1, 0.2 };
  Reconnect(shared, options, withCache);
  Reconnect(fresh, options);
  ExpectSameTets(shared.Mesh, fresh.Mesh);

  const Index v = InteriorNode(shared.Mesh);
  ASSERT_LT(v, shared.Mesh.NumberOfPoints());
  Vec3 p = shared.Mesh.Point(v);
  // a move small enough to leave every tet positive, large enough to matter
  for (double& x : p)
    x += 0.02;
  shared.Mesh.SetPoint(v, p);
  fresh.Mesh.SetPoint(v, p);
  options.ThresholdSweep = { 0.1, 0.2, 0.3, 0.4 };
  const ReconnectionReport a = Reconnect(shared, options, withCache);
  const ReconnectionReport b = Reconnect(fresh, options);
  ExpectSameTets(shared.Mesh, fresh.Mesh);
  EXPECT_EQ(a.MinBefore, b.MinBefore);
  EXPECT_EQ(a.MinAfter, b.MinAfter);
  EXPECT_GT(a.Changes(), 0);
}
