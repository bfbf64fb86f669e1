#include "Quality/ShapeMeasures.h"
#include "Quality/TetQuality.h"
#include "TestShapes.h"

#include <gtest/gtest.h>

#include <random>

using namespace localremesh;

TEST(ShapeMeasures, RegularTetIsOne)
{
  Vec3 p[4];
  fixtures::Fig1Tet(fixtures::RegularApex(), p);
  const TetQuality q = ComputeTetQuality(p);
  EXPECT_NEAR(q.SF, 1.0, 1e-12);
  EXPECT_NEAR(q.NSR, 1.0, 1e-12);
  EXPECT_NEAR(q.EAS, 1.0, 1e-12);
  EXPECT_NEAR(q.QSNormalized, 1.0, 1e-12);
  EXPECT_NEAR(q.MinDihedral, 70.528779365509308, 1e-9);
  EXPECT_NEAR(q.MaxDihedral, 70.528779365509308, 1e-9);
  // Eq. 3 as printed, for edge 2: V = 8 / (6 sqrt 2), sum l^2 = 24.
  EXPECT_NEAR(q.QS, 8.0 / (6.0 * std::sqrt(2.0)) / 24.0, 1e-12);
}

TEST(ShapeMeasures, InvertedTetHasNegativeSignedMeasures)
{
  Vec3 p[4];
  fixtures::Fig1Tet(fixtures::RegularApex(), p);
  std::swap(p[0], p[1]);
  const TetQuality q = ComputeTetQuality(p);
  EXPECT_NEAR(q.SF, -1.0, 1e-12);
  EXPECT_NEAR(q.QSNormalized, -1.0, 1e-12);
  EXPECT_LT(q.QS, 0.0);
  // unsigned shape measures describe the mirror image
  EXPECT_NEAR(q.NSR, 1.0, 1e-12);
  EXPECT_NEAR(q.EAS, 1.0, 1e-12);
}

TEST(ShapeMeasures, FlatAndCollapsedTetsAreFinite)
{
  const Vec3 apexes[] = { { 1.0, 0.5, 0.0 }, { 0.0, 0.0, 0.0 }, { 1.0, 0.0, 0.0 },
    { 5.0, 5.0, 0.0 } };
  for (const Vec3& apex : apexes)
  {
    Vec3 p[4];
    fixtures::Fig1Tet(apex, p);
    const TetQuality q = ComputeTetQuality(p);
    for (double v : { q.SF, q.NSR, q.QS, q.QSNormalized, q.EAS, q.MinDihedral, q.MaxDihedral,
           q.EE, q.NE, q.SE, q.NF })
    {
      EXPECT_TRUE(std::isfinite(v));
    }
    EXPECT_EQ(q.SF, 0.0);
    EXPECT_EQ(q.NSR, 0.0);
    EXPECT_EQ(q.EAS, 0.0);
  }
  // all four nodes in one point
  Vec3 p[4] = { { 1, 1, 1 }, { 1, 1, 1 }, { 1, 1, 1 }, { 1, 1, 1 } };
  const TetQuality q = ComputeTetQuality(p);
  EXPECT_EQ(q.SF, 0.0);
  EXPECT_EQ(q.SE, 0.0);
  EXPECT_TRUE(std::isfinite(q.EAS));
}

namespace
{
void RandomTet(std::mt19937& rng, Vec3 (&p)[4])
{
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  do
  {
    for (auto& x : p)
    {
      x = { u(rng), u(rng), u(rng) };
    }
  } while (TetGeometry(p).Det <= 1e-3);
}
}

TEST(ShapeMeasures, NSRMatchesInradiusOverCircumradius)
{
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial)
  {
    Vec3 p[4];
    RandomTet(rng, p);
    const TetGeometry g(p);
    double area = 0.0;
    for (const auto& n : g.FaceNormal)
    {
      area += 0.5 * Norm(n);
    }
    const double r = 3.0 * g.Volume() / area;
    // circumcentre c: |c - p_i|^2 equal for all i -> 2 (p_i - p_0).c = |p_i|^2 - |p_0|^2
    double m[3][4];
    for (int i = 0; i < 3; ++i)
    {
      for (int k = 0; k < 3; ++k)
      {
        m[i][k] = 2.0 * (p[i + 1][k] - p[0][k]);
      }
      m[i][3] = Norm2(p[i + 1]) - Norm2(p[0]);
    }
    auto det3 = [](double a[3][3]) {
      return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
        a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
        a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
    };
    double a[3][3];
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k)
        a[i][k] = m[i][k];
    const double d = det3(a);
    Vec3 c;
    for (int col = 0; col < 3; ++col)
    {
      double b[3][3];
      for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k)
          b[i][k] = k == col ? m[i][3] : m[i][k];
      c[col] = det3(b) / d;
    }
    const double R = Norm(c - p[0]);
    EXPECT_NEAR(NormalizedShapeRatio(g), 3.0 * r / R, 1e-9);
  }
}

TEST(ShapeMeasures, DihedralAnglesMatchFaceNormals)
{
  std::mt19937 rng(11);
  for (int trial = 0; trial < 200; ++trial)
  {
    Vec3 p[4];
    RandomTet(rng, p);
    const TetGeometry g(p);
    double angles[6];
    DihedralAngles(g, angles);
    double sum = 0.0;
    for (int i = 0; i < 6; ++i)
    {
      // the two faces on edge i are those opposite the nodes of edge 5-i
      const Vec3& n1 = g.FaceNormal[kTetEdges[5 - i][0]];
      const Vec3& n2 = g.FaceNormal[kTetEdges[5 - i][1]];
      const double expected = std::acos(-Dot(n1, n2) / (Norm(n1) * Norm(n2)));
      EXPECT_NEAR(angles[i], expected, 1e-9);
      sum += angles[i];
    }
    // the dihedral angles of a tet sum to between 2 pi and 3 pi
    EXPECT_GT(sum, 2.0 * M_PI);
    EXPECT_LT(sum, 3.0 * M_PI);
  }
}
