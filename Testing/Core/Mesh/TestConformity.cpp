#include "Mesh/Conformity.h"
#include "Mesh/FaceBuckets.h"

#include <gtest/gtest.h>

using namespace localremesh;

TEST(Conformity, FacesOfThreeOrMoreTetsAreFoundAndNamed)
{
  // three tets on face (0, 1, 2), apexes 3, 4, 5; one more tet elsewhere
  const std::vector<Tet> tets = { { 0, 1, 2, 3 }, { 7, 6, 8, 9 }, { 1, 0, 2, 4 }, { 2, 1, 0, 5 } };
  const OverSharedFaces over = FindOverSharedFaces(tets, 10);
  EXPECT_EQ(over.Count, 1);
  EXPECT_EQ(over.First, (FaceKeyType{ 0, 1, 2 }));
  EXPECT_EQ(over.FirstTet, 0);
  EXPECT_EQ(over.FirstShares, 3);
  EXPECT_EQ(OverSharedFaceProblem(over.First, "cell 0", over.FirstShares),
    "face (0, 1, 2) of cell 0 is shared by 3 tets (non-manifold or duplicate tets)");

  const std::vector<Tet> pair = { { 0, 1, 2, 3 }, { 1, 0, 2, 4 } };
  EXPECT_EQ(FindOverSharedFaces(pair, 5).Count, 0);
  // the adjacency refuses the same faces in the same words
  TetMesh mesh(std::vector<Vec3>(10), tets);
  EXPECT_EQ(mesh.BuildAdjacency(), OverSharedFaceProblem({ 0, 1, 2 }, "tet 0", 3));
}

TEST(Conformity, RepeatedNodes)
{
  EXPECT_EQ(RepeatedNode({ 0, 1, 2, 3 }), kNoIndex);
  EXPECT_EQ(RepeatedNode({ 4, 1, 2, 1 }), 1);
  TetMesh mesh(std::vector<Vec3>(5), { { 4, 1, 2, 1 } });
  EXPECT_EQ(mesh.BuildAdjacency(), RepeatedNodeProblem("tet 0", 1));
}

TEST(FaceBuckets, EveryFaceOnceInItsSmallestNodesBucket)
{
  const std::vector<Tet> tets = { { 3, 1, 2, 0 }, { 4, 1, 2, 3 } };
  const auto buckets = BucketFaces<int>(
    2, 5, [&tets](std::int64_t t) { return &tets[t]; },
    [](std::int64_t t, int f, const FaceKeyType&) { return int(4 * t + f); });
  ASSERT_EQ(buckets.Entries.size(), 8u);
  for (Index v = 0; v < 5; ++v)
  {
    for (auto i = buckets.Offsets[v]; i < buckets.Offsets[v + 1]; ++i)
    {
      const int e = buckets.Entries[i];
      EXPECT_EQ(FaceKey(tets[e / 4], e % 4)[0], v);
    }
  }
  // a tet left out has no faces there
  const auto some = BucketFaces<int>(
    2, 5, [&tets](std::int64_t t) { return t == 1 ? &tets[t] : nullptr; },
    [](std::int64_t t, int f, const FaceKeyType&) { return int(4 * t + f); });
  EXPECT_EQ(some.Entries.size(), 4u);
}
