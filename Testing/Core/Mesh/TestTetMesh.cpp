#include "Quality/Predicates.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <thread>

using namespace localremesh;

namespace
{
Index CountBoundaryFaces(const TetMesh& mesh)
{
  Index count = 0;
  for (Index t = 0; t < mesh.NumberOfSlots(); ++t)
    for (int f = 0; f < 4 && mesh.IsAlive(t); ++f)
      count += mesh.Neighbour(t, f) == kNoIndex;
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

TEST(TetMesh, OrientationCheckFindsPositiveNeighboursThatOverlap)
{
  const TetMesh cube = fixtures::KuhnCube(3);
  EXPECT_EQ(cube.CheckOrientation(), "");
  // two positive tets on the face (0, 1, 2), both apexes above it
  const std::vector<Vec3> points = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { 0.2, 0.2, 0.5 } };
  std::vector<Tet> tets = { { 0, 1, 2, 3 }, { 0, 1, 2, 4 } };
  for (Tet& t : tets)
  {
    if (Orient3D(points[t[0]], points[t[1]], points[t[2]], points[t[3]]) < 0)
      std::swap(t[0], t[1]);
  }
  TetMesh overlapping(points, tets);
  ASSERT_EQ(overlapping.BuildAdjacency(), "");
  EXPECT_EQ(overlapping.CheckAdjacency(), "");
  EXPECT_NE(overlapping.CheckOrientation(), "");
  // a tet written the other way is inverted, as tangled input may be: not compared
  std::vector<Tet> kuhn = fixtures::TetsOf(cube);
  std::swap(kuhn[40][0], kuhn[40][1]);
  TetMesh swapped(cube.GetPoints(), kuhn);
  ASSERT_EQ(swapped.BuildAdjacency(), "");
  EXPECT_EQ(swapped.CheckOrientation(), "");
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
  while (mesh.Neighbour(t, 0) == kNoIndex)
    ++t;
  const Index u = mesh.Neighbour(t, 0);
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
  std::string why;
  EXPECT_TRUE(mesh.ReplaceTets({ 0, 1 }, { kept }, false, &why).empty());
  EXPECT_EQ(why, "the new tets do not fill the cavity conformingly");
  EXPECT_EQ(mesh.NumberOfTets(), 48); // left as it was
  EXPECT_EQ(mesh.CheckAdjacency(), "");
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

TEST(TetMesh, AdjacencyBuiltOnTwoThreadsIsTheSerialOne)
{
  const ParallelForFunction twoThreads = [](std::int64_t n, const std::function<void(std::int64_t, std::int64_t)>& body) {
    std::thread other(body, n / 2, n);
    body(0, n / 2);
    other.join();
  };
  const TetMesh cube = fixtures::KuhnCube(20); // 9,261 nodes: three chunks of buckets
  TetMesh serial(cube.GetPoints(), [&] {
    std::vector<Tet> tets;
    for (Index t = 0; t < cube.NumberOfSlots(); ++t)
      tets.push_back(cube.Nodes(t));
    return tets;
  }());
  TetMesh parallel = serial;
  ASSERT_EQ(serial.BuildAdjacency(), "");
  ASSERT_EQ(parallel.BuildAdjacency({}, twoThreads), "");
  for (Index t = 0; t < serial.NumberOfSlots(); ++t)
    for (int f = 0; f < 4; ++f)
      ASSERT_EQ(serial.Neighbour(t, f), parallel.Neighbour(t, f)) << t << " " << f;
  // the same face named when faces in two chunks are shared by three tets:
  // the lowest slot's
  std::vector<Vec3> points = cube.GetPoints();
  std::vector<Tet> tets;
  for (Index t = 0; t < cube.NumberOfSlots(); ++t)
    tets.push_back(cube.Nodes(t));
  const Index far = static_cast<Index>(points.size()), near = far + 1;
  points.push_back({ 5, 5, 5 });
  points.push_back({ -5, -5, -5 });
  const Tet high = tets.back(), low = tets[3];
  tets.push_back({ high[0], high[1], high[2], far });
  tets.push_back({ low[0], low[1], low[2], near });
  const std::string one = TetMesh(points, tets).BuildAdjacency();
  EXPECT_NE(one.find("shared by 3"), std::string::npos) << one;
  EXPECT_EQ(TetMesh(points, tets).BuildAdjacency({}, twoThreads), one);
}

TEST(TetMesh, SubMeshHasTheAdjacencyItsTetsWouldBuild)
{
  const TetMesh mesh = fixtures::KuhnCube(3);
  std::vector<Index> slots;
  for (Index t = 0; t < mesh.NumberOfSlots(); t += 3)
    slots.push_back(t);
  std::vector<Index> nodes;
  const TetMesh part = mesh.SubMesh(slots, nodes);
  ASSERT_EQ(part.NumberOfSlots(), Index(slots.size()));
  std::vector<Vec3> points;
  for (Index v : nodes)
    points.push_back(mesh.Point(v));
  std::vector<Tet> tets;
  for (std::size_t i = 0; i < slots.size(); ++i)
  {
    Tet n = part.Nodes(Index(i));
    for (int k = 0; k < 4; ++k)
      EXPECT_EQ(nodes[n[k]], mesh.Nodes(slots[i])[k]); // same tet, same order
    tets.push_back(n);
  }
  TetMesh built(points, tets);
  ASSERT_EQ(built.BuildAdjacency(), "");
  EXPECT_EQ(part.CheckAdjacency(), "");
  for (Index t = 0; t < part.NumberOfSlots(); ++t)
    for (int f = 0; f < 4; ++f)
      EXPECT_EQ(part.Neighbour(t, f), built.Neighbour(t, f));
  for (Index v = 0; v < part.NumberOfPoints(); ++v)
    EXPECT_EQ(part.VertexStar(v).size(), built.VertexStar(v).size());
}

TEST(TetMesh, ReplaceTetsRefusesAFaceATetOutsideTheCavityHas)
{
  // A = (p q r s) and B = (p q r t) share face pqr; their 2-3 flip makes the
  // faces stp, stq, str. In a tangled mesh C = (s t p u) may have one of them
  // already (D = (p q t u) joins C to B): the flip would make stp a face of
  // three tets.
  const Index p = 0, q = 1, r = 2, s = 3, t = 4, u = 5;
  const std::vector<Vec3> points = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { 0, 0, -1 }, { 1, 1, 1 } };
  const std::vector<Tet> flipped = { { s, t, p, q }, { s, t, q, r }, { s, t, r, p } };
  TetMesh tangled(points, { { p, q, r, s }, { p, q, r, t }, { s, t, p, u }, { p, q, t, u } });
  ASSERT_EQ(tangled.BuildAdjacency(), "");
  std::string why;
  EXPECT_TRUE(tangled.ReplaceTets({ 0, 1 }, flipped, false, &why).empty());
  EXPECT_EQ(why, "a new face is a face of a tet outside the cavity");
  EXPECT_EQ(tangled.NumberOfTets(), 4); // left as it was
  EXPECT_EQ(tangled.CheckAdjacency(), "");
  // without C the same flip is made
  TetMesh plain(points, { { p, q, r, s }, { p, q, r, t }, { p, q, t, u } });
  ASSERT_EQ(plain.BuildAdjacency(), "");
  EXPECT_EQ(plain.ReplaceTets({ 0, 1 }, flipped).size(), 3u);
  EXPECT_EQ(plain.CheckAdjacency(), "");
}
