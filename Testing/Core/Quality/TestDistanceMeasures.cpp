#include "Quality/DistanceMeasures.h"
#include "Quality/TetQuality.h"
#include "TestShapes.h"

#include <gtest/gtest.h>

#include <random>

using namespace localremesh;

namespace
{
// Eq. 6 taken literally: every node against every edge of a face it is in.
double BruteForceNE(const Vec3 (&p)[4])
{
  double best = 1e300;
  for (int e = 0; e < 6; ++e)
  {
    const Vec3& e0 = p[kTetEdges[e][0]];
    const Vec3 edge = p[kTetEdges[e][1]] - e0;
    for (int x = 0; x < 4; ++x)
    {
      if (x != kTetEdges[e][0] && x != kTetEdges[e][1])
      {
        best = std::min(best, Norm(Cross(edge, e0 - p[x])) / Norm(edge));
      }
    }
  }
  return best;
}
// Segment-to-segment distance by dense sampling of one segment and exact
// projection on the other (an upper bound that converges).
double SampledSegmentDistance(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d)
{
  double best = 1e300;
  const Vec3 cd = d - c;
  for (int i = 0; i <= 20000; ++i)
  {
    const Vec3 x = a + (i / 20000.0) * (b - a);
    const double t = std::clamp(Dot(x - c, cd) / Norm2(cd), 0.0, 1.0);
    best = std::min(best, Norm(x - (c + t * cd)));
  }
  return best;
}
}

TEST(DistanceMeasures, NodeEdgeDistanceIsEquation6)
{
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 500; ++trial)
  {
    Vec3 p[4];
    for (auto& x : p)
    {
      x = { u(rng), u(rng), u(rng) };
    }
    const TetGeometry g(p);
    EXPECT_NEAR(MinNodeEdgeDistance(g).Distance, BruteForceNE(p), 1e-12);
  }
}

TEST(DistanceMeasures, EdgeEdgeDistanceIsSegmentDistanceAndEquation5WhenCrossing)
{
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int crossings = 0;
  for (int trial = 0; trial < 300; ++trial)
  {
    Vec3 p[4];
    for (auto& x : p)
    {
      x = { u(rng), u(rng), u(rng) };
    }
    const TetGeometry g(p);
    const EdgeEdgeDistance ee = MinEdgeEdgeDistance(g);
    double sampled = 1e300;
    for (int i = 0; i < 3; ++i)
    {
      const int j = 5 - i;
      sampled = std::min(sampled,
        SampledSegmentDistance(p[kTetEdges[i][0]], p[kTetEdges[i][1]], p[kTetEdges[j][0]],
          p[kTetEdges[j][1]]));
    }
    EXPECT_LE(ee.Distance, sampled + 1e-12);
    EXPECT_NEAR(ee.Distance, sampled, 1e-3);
    if (ee.Crossing)
    {
      ++crossings;
      const Vec3 n = Cross(g.Edge[ee.Edge], g.Edge[5 - ee.Edge]);
      const Vec3 s = p[kTetEdges[5 - ee.Edge][0]] - p[kTetEdges[ee.Edge][0]];
      EXPECT_NEAR(ee.Distance, std::abs(Dot(s, n)) / Norm(n), 1e-12);
    }
  }
  EXPECT_GT(crossings, 20);
}

TEST(DistanceMeasures, Figure2Footprints)
{
  Vec3 p[4];
  fixtures::Fig1Tet(fixtures::TypeIApex(), p);
  TetGeometry g1(p);
  EXPECT_TRUE(MinEdgeEdgeDistance(g1).Crossing);
  EXPECT_FALSE(MinNodeFaceDistance(g1).ProjectsInside);

  fixtures::Fig1Tet(fixtures::TypeIIIApex(), p);
  TetGeometry g3(p);
  const NodeFaceDistance nf = MinNodeFaceDistance(g3);
  EXPECT_TRUE(nf.ProjectsInside);
  EXPECT_EQ(nf.Node, 3);
  EXPECT_NEAR(nf.Distance, 0.02, 1e-12);
  EXPECT_FALSE(MinEdgeEdgeDistance(g3).Crossing);

  fixtures::Fig1Tet(fixtures::TypeIIApex(), p);
  TetGeometry g2(p);
  const NodeEdgeDistance ne = MinNodeEdgeDistance(g2);
  EXPECT_EQ(ne.Node, 3);
  EXPECT_EQ(ne.Edge, kTetEdgeIndex[0][1]);
  EXPECT_NEAR(ne.Distance, std::hypot(0.12, 0.02), 1e-12);

  int shortest = -1;
  fixtures::Fig1Tet(fixtures::TypeIVApex(), p);
  ShortestEdge(TetGeometry(p), &shortest);
  EXPECT_EQ(shortest, kTetEdgeIndex[0][3]);
}

TEST(DistanceMeasures, NormalisedByMeanEdge)
{
  Vec3 p[4];
  fixtures::Fig1Tet(fixtures::RegularApex(), p);
  const TetQuality q = ComputeTetQuality(p);
  EXPECT_NEAR(q.SE, 1.0, 1e-12);
  EXPECT_NEAR(q.NE, std::sqrt(3.0) / 2.0, 1e-12);        // face altitude
  EXPECT_NEAR(q.EE, 1.0 / std::sqrt(2.0), 1e-12);        // opposite-edge distance
  EXPECT_NEAR(q.NF, std::sqrt(2.0 / 3.0), 1e-12);        // tet height
}
