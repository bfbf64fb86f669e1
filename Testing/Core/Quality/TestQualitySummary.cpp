#include "Quality/QualitySummary.h"
#include "Quality/QualityObjective.h"
#include "TestShapes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace localremesh;

namespace
{
TetRating RateApex(const Vec3& apex)
{
  Vec3 p[4];
  fixtures::Fig1Tet(apex, p);
  return RateTet(p, {});
}
}

TEST(QualitySummary, RatingIsTheMeasuresAndTheClass)
{
  const TetRating r = RateApex(fixtures::TypeIIApex());
  EXPECT_EQ(r.Type, TypeII);
  Vec3 p[4];
  fixtures::Fig1Tet(fixtures::TypeIIApex(), p);
  EXPECT_EQ(r.Quality.EAS, ComputeTetQuality(p).EAS);
  EXPECT_EQ(RateApex({ 1.0, 0.5, -0.3 }).Type, Inverted);
}

TEST(QualitySummary, MergedPartsEqualTheWhole)
{
  const Vec3 apexes[] = { fixtures::RegularApex(), fixtures::TypeIApex(), fixtures::TypeIIIApex(),
    fixtures::TypeIVApex(), { 1.0, 0.5, -0.3 } };
  QualitySummary whole, first, second;
  int i = 0;
  for (const Vec3& apex : apexes)
  {
    const TetRating r = RateApex(apex);
    whole.Add(r);
    (i++ % 2 ? first : second).Add(r);
  }
  whole.AddNonTet();
  first.AddNonTet();
  first.Merge(second);
  EXPECT_EQ(first.Counts, whole.Counts);
  EXPECT_EQ(whole.Counts[0], 1);            // the non-tet
  EXPECT_EQ(whole.Counts[Fine + 1], 1);     // the regular tet
  EXPECT_EQ(whole.Counts[Inverted + 1], 1); // the one below its base
  for (int m = 0; m < kNumberOfQualityMeasures; ++m)
  {
    EXPECT_EQ(first.Measures[m].Count, 5) << kQualityMeasures[m].Name;
    EXPECT_EQ(first.Measures[m].Min, whole.Measures[m].Min) << kQualityMeasures[m].Name;
    EXPECT_EQ(first.Measures[m].Max, whole.Measures[m].Max) << kQualityMeasures[m].Name;
    EXPECT_NEAR(first.Measures[m].Mean(), whole.Measures[m].Mean(), 1e-12) << kQualityMeasures[m].Name;
  }
}

TEST(QualitySummary, MeasuresHoldAcrossTheScaleBounds)
{
  Vec3 unit[4];
  fixtures::Fig1Tet(fixtures::TypeIIApex(), unit);
  const TetRating r = RateTet(unit, {});
  // a mesh spanning the smallest extent, and one reaching the largest coordinate
  for (const double scale : { kSmallestMeshExtent / 2.0, kLargestCoordinate / 2.0 })
  {
    Vec3 p[4];
    for (int i = 0; i < 4; ++i)
    {
      p[i] = scale * unit[i];
    }
    const TetRating s = RateTet(p, {});
    EXPECT_EQ(s.Type, r.Type) << scale;
    for (int m = 0; m < kNumberOfQualityMeasures; ++m)
    {
      const double expected = r.Quality.*kQualityMeasures[m].Field * (m == 2 ? scale : 1.0); // QS is a length
      EXPECT_NEAR(s.Quality.*kQualityMeasures[m].Field, expected, 1e-9 * std::max(1.0, std::abs(expected)))
        << kQualityMeasures[m].Name << " at " << scale;
    }
    for (const Objective o : { Objective::EAS, Objective::SF, Objective::NSR, Objective::MinSine })
    {
      EXPECT_NEAR(TetObjective(o, p[0], p[1], p[2], p[3]), TetObjective(o, unit[0], unit[1], unit[2], unit[3]), 1e-9)
        << ObjectiveName(o) << " at " << scale;
    }
  }
}
