// TetObjectiveWithin against TetObjective: the clamp of the exact value, bit
// for bit, however close the window's ends lie to it and however flat the tet.
#include "Quality/QualityObjective.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

using namespace localremesh;

TEST(QualityObjective, WithinIsTheClampedObjective)
{
  std::mt19937 random(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto point = [&] { return Vec3{ unit(random), unit(random), unit(random) }; };
  int inside = 0, outside = 0;
  for (int trial = 0; trial < 200000; ++trial)
  {
    Vec3 p[4] = { point(), point(), point(), point() };
    if (trial % 3 == 0) // flatten toward the plane of the first three
    {
      const double t = std::pow(10.0, -12.0 * unit(random));
      p[3] = (1.0 - t) * ((1.0 / 3.0) * (p[0] + p[1] + p[2])) + t * p[3];
    }
    for (const Objective objective : { Objective::EAS, Objective::MinSine })
    {
      const double exact = TetObjective(objective, p[0], p[1], p[2], p[3]);
      // ends at random, and ends just beside the value (where the estimate cannot decide)
      const double near = std::pow(10.0, -8.0 * unit(random)) * (unit(random) < 0.5 ? -1.0 : 1.0);
      double low = trial % 2 ? unit(random) - 0.2 : exact + std::min(near, 0.0) - 1e-3 * unit(random);
      double high = trial % 2 ? low + unit(random) : exact + std::max(near, 0.0) + 1e-3 * unit(random);
      if (!(low < high))
      {
        high = low + 1e-6;
      }
      const double within = TetObjectiveWithin({ objective, low, high }, p[0], p[1], p[2], p[3]);
      ASSERT_EQ(within, std::clamp(exact, low, high)) << "trial " << trial;
      (exact > low && exact < high ? inside : outside) += 1;
    }
  }
  EXPECT_GT(inside, 1000);
  EXPECT_GT(outside, 1000);
}
