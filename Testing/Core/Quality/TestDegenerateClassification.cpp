#include "Quality/DegenerateClassification.h"
#include "Quality/Predicates.h"
#include "TestShapes.h"

#include <gtest/gtest.h>

using namespace localremesh;

namespace
{
DegenerateType ClassifyApex(const Vec3& apex, const ClassificationThresholds& t = {})
{
  Vec3 p[4];
  fixtures::Fig1Tet(apex, p);
  return Classify(ComputeTetQuality(p), Orient3D(p[0], p[1], p[2], p[3]), t);
}
}

TEST(DegenerateClassification, Figure2Types)
{
  EXPECT_EQ(ClassifyApex(fixtures::RegularApex()), Fine);
  EXPECT_EQ(ClassifyApex(fixtures::TypeIApex()), TypeI);
  EXPECT_EQ(ClassifyApex(fixtures::TypeIIApex()), TypeII);
  EXPECT_EQ(ClassifyApex(fixtures::TypeIIIApex()), TypeIII);
  EXPECT_EQ(ClassifyApex(fixtures::TypeIVApex()), TypeIV);
}

TEST(DegenerateClassification, InvertedAndZeroVolume)
{
  EXPECT_EQ(ClassifyApex({ 1.0, 0.5, -0.3 }), Inverted);
  EXPECT_EQ(ClassifyApex({ 1.0, 0.5, 0.0 }), Inverted); // V = 0 exactly
}

TEST(DegenerateClassification, PriorityIVThenIIThenIIIThenI)
{
  // Over the centroid but very close to node 0 would be III and IV: IV wins.
  ClassificationThresholds loose;
  loose.SE = 0.9; // every flat tet has a "short" edge now
  EXPECT_EQ(ClassifyApex(fixtures::TypeIIApex(), loose), TypeIV);
  // A Type II apex is also over the base (NF real, low EAS): II beats III.
  Vec3 p[4];
  fixtures::Fig1Tet(fixtures::TypeIIApex(), p);
  EXPECT_TRUE(ComputeTetQuality(p).NFDetail.ProjectsInside);
  EXPECT_EQ(ClassifyApex(fixtures::TypeIIApex()), TypeII);
  // With NE switched off it becomes Type III.
  ClassificationThresholds noNE;
  noNE.NE = 0.0;
  EXPECT_EQ(ClassifyApex(fixtures::TypeIIApex(), noNE), TypeIII);
  // Thresholds are honoured: Type I needs EE below its threshold.
  ClassificationThresholds noEE;
  noEE.EE = 0.0;
  EXPECT_EQ(ClassifyApex(fixtures::TypeIApex(), noEE), Fine);
}

TEST(DegenerateClassification, Names)
{
  EXPECT_STREQ(DegenerateTypeName(TypeIII), "Type III");
  EXPECT_STREQ(DegenerateTypeName(NotATet), "Not a tet");
  EXPECT_EQ(DegenerateTypeKey(NotATet), "NotATet");
  EXPECT_EQ(DegenerateTypeKey(TypeIII), "TypeIII");
  EXPECT_EQ(DegenerateTypeKey(Inverted), "Inverted");
  EXPECT_EQ(kNumberOfDegenerateTypes, 7);
}
