#include "Quality/Predicates.h"

#include <gtest/gtest.h>

#include <random>

using namespace localremesh;

TEST(Predicates, OrientationConvention)
{
  const Vec3 a{ 0, 0, 0 }, b{ 1, 0, 0 }, c{ 0, 1, 0 }, d{ 0, 0, 1 };
  EXPECT_EQ(Orient3D(a, b, c, d), 1); // VTK's positive tetrahedron
  EXPECT_EQ(Orient3D(b, a, c, d), -1);
  EXPECT_EQ(Orient3D(a, b, c, Vec3{ 0.3, 0.3, 0.0 }), 0);
}

TEST(Predicates, ExactOnNearlyCoplanarPoints)
{
  // Integer coordinates below 2^20 are exact doubles and their determinant is
  // exact in 128-bit integers, but not in double arithmetic.
  std::mt19937_64 rng(1);
  std::uniform_int_distribution<std::int64_t> big(-(1 << 20), 1 << 20);
  std::uniform_int_distribution<std::int64_t> small(-2, 2);
  int naiveWrong = 0;
  for (int trial = 0; trial < 20000; ++trial)
  {
    std::int64_t p[4][3];
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k)
        p[i][k] = big(rng);
    // d near the plane of a, b, c: an integer combination plus a tiny offset
    const std::int64_t s = small(rng), t = small(rng);
    for (int k = 0; k < 3; ++k)
      p[3][k] = p[0][k] + s * (p[1][k] - p[0][k]) + t * (p[2][k] - p[0][k]) + small(rng) * (k == 2);
    __int128 m[3][3];
    double md[3][3];
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k)
      {
        m[i][k] = p[i + 1][k] - p[0][k];
        md[i][k] = static_cast<double>(m[i][k]);
      }
    const __int128 exact = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
      m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
      m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    const double naive = md[0][0] * (md[1][1] * md[2][2] - md[1][2] * md[2][1]) -
      md[0][1] * (md[1][0] * md[2][2] - md[1][2] * md[2][0]) +
      md[0][2] * (md[1][0] * md[2][1] - md[1][1] * md[2][0]);
    const int sign = exact > 0 ? 1 : (exact < 0 ? -1 : 0);
    naiveWrong += sign != (naive > 0 ? 1 : (naive < 0 ? -1 : 0));
    Vec3 v[4];
    for (int i = 0; i < 4; ++i)
      v[i] = { double(p[i][0]), double(p[i][1]), double(p[i][2]) };
    ASSERT_EQ(Orient3D(v[0], v[1], v[2], v[3]), sign) << "trial " << trial;
  }
  // the cases are hard enough that plain doubles get some of them wrong
  EXPECT_GT(naiveWrong, 0);
}
