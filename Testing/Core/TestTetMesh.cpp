#include "Predicates.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

using namespace localremesh;

namespace
{
Index CountBoundaryFaces(const TetMesh& mesh)
{
  Index count = 0;
  for (Index t = 0; t < mesh.NumberOfSlots(); ++t)
    for (int f = 0; f < 4 && mesh.IsAlive(t); ++f)
      count += mesh.Neighbor(t, f) == kNoIndex;
  return count;
}
bool Has(const Tet& t, Index v)
{
  return std::find(t.begin(), t.end(), v) != t.end();
}
}

TEST(TetMesh, AdjacencyOfKuhnCube)
{
  const int n = 4;
  TetMesh mesh = fixtures::KuhnCube(n);
  EXPECT_EQ(mesh.NumberOfTets(), 6 * n * n * n);
  EXPECT_EQ(mesh.CheckAdjacency(), "");
  EXPECT_EQ(CountBoundaryFaces(mesh), 12 * n * n); // two triangles per boundary square
}

TEST(TetMesh, VertexStarMatchesBruteForce)
{
  TetMesh mesh = fixtures::KuhnCube(3);
  for (Index v = 0; v < mesh.NumberOfPoints(); ++v)
  {
    const auto star = mesh.VertexStar(v);
    Index expected = 0;
    for (Index t = 0; t < mesh.NumberOfSlots(); ++t)
      expected += Has(mesh.Nodes(t), v);
    ASSERT_EQ(Index(star.size()), expected) << "node " << v;
    for (Index t : star)
      EXPECT_TRUE(Has(mesh.Nodes(t), v));
  }
  // an interior node of Kuhn's triangulation is in 24 tets
  EXPECT_EQ(mesh.VertexStar(1 + 4 * (1 + 4 * 1)).size(), 24u);
}

TEST(TetMesh, EdgeRingsAreOrderedAndOriented)
{
  TetMesh mesh = fixtures::KuhnCube(3);
  int closed = 0, open = 0;
  for (Index t = 0; t < mesh.NumberOfSlots(); ++t)
  {
    for (int e = 0; e < 6; ++e)
    {
      static const int edges[6][2] = { { 0, 1 }, { 0, 2 }, { 0, 3 }, { 1, 2 }, { 1, 3 }, { 2, 3 } };
      const Index a = mesh.Nodes(t)[edges[e][0]], b = mesh.Nodes(t)[edges[e][1]];
      TetMesh::EdgeRing ring;
      ASSERT_TRUE(mesh.GetEdgeRing(a, b, t, ring));
      Index expected = 0;
      for (Index s = 0; s < mesh.NumberOfSlots(); ++s)
        expected += Has(mesh.Nodes(s), a) && Has(mesh.Nodes(s), b);
      ASSERT_EQ(Index(ring.Ring.size()), expected);
      ASSERT_EQ(ring.Link.size(), ring.Ring.size() + (ring.Closed ? 0 : 1));
      (ring.Closed ? closed : open)++;
      for (std::size_t i = 0; i < ring.Ring.size(); ++i)
      {
        const Index c = ring.Link[i], d = ring.Link[(i + 1) % ring.Link.size()];
        const Tet& nodes = mesh.Nodes(ring.Ring[i]);
        EXPECT_TRUE(Has(nodes, a) && Has(nodes, b) && Has(nodes, c) && Has(nodes, d));
        EXPECT_EQ(Orient3D(mesh.Point(a), mesh.Point(b), mesh.Point(c), mesh.Point(d)), 1);
      }
    }
  }
  EXPECT_GT(closed, 0);
  EXPECT_GT(open, 0);
}

TEST(TetMesh, ReplaceTetsDoesTwoThreeAndThreeTwoFlips)
{
  TetMesh mesh = fixtures::KuhnCube(3);
  const Index tets = mesh.NumberOfTets(), slots = mesh.NumberOfSlots();
  // an interior face: tet t and its neighbour across face 0
  Index t = 0;
  while (mesh.Neighbor(t, 0) == kNoIndex)
    ++t;
  const Index u = mesh.Neighbor(t, 0);
  const Tet a = mesh.Nodes(t), b = mesh.Nodes(u);
  Index apexU = kNoIndex;
  for (Index v : b)
    if (!Has(a, v))
      apexU = v;
  const Index d = a[0], e = apexU, f0 = a[1], f1 = a[2], f2 = a[3];
  const std::vector<Tet> three = { { f0, f1, d, e }, { f1, f2, d, e }, { f2, f0, d, e } };
  const auto added = mesh.ReplaceTets({ t, u }, three);
  EXPECT_EQ(added.size(), 3u);
  EXPECT_EQ(mesh.NumberOfTets(), tets + 1);
  EXPECT_EQ(mesh.NumberOfSlots(), slots + 1); // two freed slots reused
  EXPECT_EQ(mesh.CheckAdjacency(), "");
  // and back (3-2)
  mesh.ReplaceTets(added, { a, b });
  EXPECT_EQ(mesh.NumberOfTets(), tets);
  EXPECT_EQ(mesh.CheckAdjacency(), "");
  EXPECT_EQ(CountBoundaryFaces(mesh), 12 * 9);
}

TEST(TetMesh, ReplaceTetsRejectsAHole)
{
  TetMesh mesh = fixtures::KuhnCube(2);
  const Tet kept = mesh.Nodes(0);
  EXPECT_THROW(mesh.ReplaceTets({ 0, 1 }, { kept }), std::logic_error);
}

TEST(TetMesh, BadInputIsReported)
{
  const std::vector<Vec3> p = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { 1, 1, 1 } };
  EXPECT_NE(TetMesh(p, { { 0, 1, 2, 7 } }).BuildAdjacency().find("outside"), std::string::npos);
  EXPECT_NE(TetMesh(p, { { 0, 1, 1, 3 } }).BuildAdjacency().find("repeats"), std::string::npos);
  EXPECT_NE(TetMesh(p, { { 0, 1, 2, 3 }, { 1, 0, 2, 3 } }).BuildAdjacency().find("duplicate"),
    std::string::npos);
  // three tets on one face
  EXPECT_NE(TetMesh(p, { { 0, 1, 2, 3 }, { 0, 2, 1, 4 }, { 0, 1, 2, 4 } })
              .BuildAdjacency()
              .find("shared by 3"),
    std::string::npos);
  EXPECT_EQ(TetMesh(p, { { 0, 1, 2, 3 }, { 1, 2, 3, 4 } }).BuildAdjacency(), "");
}
