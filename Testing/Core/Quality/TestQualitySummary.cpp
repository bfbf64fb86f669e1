#include "Quality/QualitySummary.h"
#include "TestShapes.h"

#include <gtest/gtest.h>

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
