#include "Quality/Predicates.h"
#include "Reconnect/EdgeRemoval.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

using namespace localremesh;

namespace
{
// Best worst-quality over every triangulation of link[i..k], by enumeration.
// The worse of the two tets over triangle (i, j, k) of the link.
double TriangleQuality(const Vec3& a, const Vec3& b, const Vec3& li, const Vec3& lj, const Vec3& lk,
  Objective objective)
{
  return std::min(TetObjective(objective, li, lk, lj, a), TetObjective(objective, li, lj, lk, b));
}

double BruteForce(const Vec3& a, const Vec3& b, const std::vector<Vec3>& link, int i, int k,
  Objective objective)
{
  if (k - i < 2)
  {
    return 2.0;
  }
  double best = -2.0;
  for (int j = i + 1; j < k; ++j)
  {
    best = std::max(best,
      std::min({ BruteForce(a, b, link, i, j, objective), BruteForce(a, b, link, j, k, objective),
        TriangleQuality(a, b, link[i], link[j], link[k], objective) }));
  }
  return best;
}

// A valid ring of m tets around a roughly vertical edge: (a, b, L_i, L_i+1) positive.
bool RandomRing(std::mt19937& rng, int m, Vec3& a, Vec3& b, std::vector<Vec3>& link)
{
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  a = { 0.2 * u(rng), 0.2 * u(rng), 1.0 + 0.5 * u(rng) };
  b = { 0.2 * u(rng), 0.2 * u(rng), -1.0 + 0.5 * u(rng) };
  link.clear();
  for (int i = 0; i < m; ++i)
  {
    // clockwise seen from a, with jitter in angle, radius and height
    const double angle = -2.0 * M_PI * (i + 0.35 * u(rng)) / m;
    const double r = 1.0 + 0.4 * u(rng);
    link.push_back({ r * std::cos(angle), r * std::sin(angle), 0.4 * u(rng) });
  }
  for (int i = 0; i < m; ++i)
  {
    if (Orient3D(a, b, link[i], link[(i + 1) % m]) <= 0)
    {
      return false;
    }
  }
  return true;
}
}

TEST(EdgeRemoval, ThreeTwoFlipOfALongEdgeImproves)
{
  const Vec3 a{ 0, 0, 1.2 }, b{ 0, 0, -1.2 };
  std::vector<Vec3> link;
  for (int i = 0; i < 3; ++i)
  {
    const double angle = -2.0 * M_PI * i / 3.0;
    link.push_back({ std::cos(angle), std::sin(angle), 0.0 });
  }
  double old = 2.0;
  for (int i = 0; i < 3; ++i)
  {
    ASSERT_EQ(Orient3D(a, b, link[i], link[(i + 1) % 3]), 1);
    old = std::min(old, TetObjective(Objective::EAS, a, b, link[i], link[(i + 1) % 3]));
  }
  const EdgeRemoval removal = BestEdgeRemoval(a, b, link, Objective::EAS);
  ASSERT_EQ(removal.Triangles.size(), 1u);
  EXPECT_GT(removal.Quality, old + 0.2);
  const auto tets = EdgeRemovalTets(10, 11, { 0, 1, 2 }, removal);
  ASSERT_EQ(tets.size(), 2u);
  // the two tets are (L0, L2, L1, a) and (L0, L1, L2, b), both positive
  const std::vector<Vec3> p = { link[0], link[1], link[2] };
  EXPECT_EQ(Orient3D(p[0], p[2], p[1], a), 1);
  EXPECT_EQ(Orient3D(p[0], p[1], p[2], b), 1);
}

TEST(EdgeRemoval, BestTriangulationUsesTheShortDiagonal)
{
  // a rhombus link elongated along y: the diagonal L0-L2 (along x) is short
  const Vec3 a{ 0, 0, 0.8 }, b{ 0, 0, -0.8 };
  const std::vector<Vec3> link = { { 0.6, 0, 0 }, { 0, -1.6, 0 }, { -0.6, 0, 0 }, { 0, 1.6, 0 } };
  for (int i = 0; i < 4; ++i)
  {
    ASSERT_EQ(Orient3D(a, b, link[i], link[(i + 1) % 4]), 1);
  }
  const EdgeRemoval removal = BestEdgeRemoval(a, b, link, Objective::EAS);
  ASSERT_EQ(removal.Triangles.size(), 2u);
  for (const auto& t : removal.Triangles)
  {
    EXPECT_TRUE(t[0] == 0 && t[2] == 2 || t[1] == 2 && t[0] == 0) << t[0] << t[1] << t[2];
  }
}

TEST(EdgeRemoval, DynamicProgrammeEqualsBruteForce)
{
  std::mt19937 rng(2024);
  for (Objective objective : { Objective::EAS, Objective::SF, Objective::NSR, Objective::MinSine })
  {
    for (int m = 3; m <= 8; ++m)
    {
      int tested = 0;
      while (tested < 25)
      {
        Vec3 a, b;
        std::vector<Vec3> link;
        if (!RandomRing(rng, m, a, b, link))
        {
          continue;
        }
        ++tested;
        const EdgeRemoval removal = BestEdgeRemoval(a, b, link, objective);
        ASSERT_EQ(removal.Quality, BruteForce(a, b, link, 0, m - 1, objective)) << "m " << m;
        ASSERT_EQ(static_cast<int>(removal.Triangles.size()), m - 2);
        // the reported quality is the worst of the tets it builds
        std::vector<Index> ids(m);
        for (int i = 0; i < m; ++i)
          ids[i] = i;
        double worst = 2.0;
        std::vector<Vec3> all = link;
        all.push_back(a);
        all.push_back(b);
        for (const Tet& t : EdgeRemovalTets(m, m + 1, ids, removal))
          worst = std::min(worst, TetObjective(objective, all[t[0]], all[t[1]], all[t[2]], all[t[3]]));
        ASSERT_EQ(worst, removal.Quality);
        // with a bar (here also the floor), the rest of the programme is not
        // rated exactly, but which side of the bar the best lies is told right,
        // and the same triangulation above it
        for (const double bar : { removal.Quality - 1e-3, removal.Quality - 1e-9, removal.Quality,
               removal.Quality + 1e-9, 0.5 * removal.Quality })
        {
          const EdgeRemoval barred = BestEdgeRemoval(a, b, link, objective, { bar, bar });
          ASSERT_EQ(barred.Quality > bar, removal.Quality > bar) << "m " << m << " bar " << bar;
          if (removal.Quality > bar)
          {
            ASSERT_EQ(barred.Quality, removal.Quality);
            ASSERT_EQ(barred.Triangles, removal.Triangles);
          }
        }
      }
    }
  }
}
