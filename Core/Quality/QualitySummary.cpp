#include "Quality/QualitySummary.h"

#include "Quality/Predicates.h"

namespace localremesh
{
TetRating RateTet(const Vec3 (&p)[4], const ClassificationThresholds& thresholds)
{
  TetRating r;
  r.Quality = ComputeTetQuality(p);
  r.Type = Classify(r.Quality, Orient3D(p[0], p[1], p[2], p[3]), thresholds);
  return r;
}

void QualitySummary::Add(const TetRating& rating)
{
  for (int m = 0; m < kNumberOfQualityMeasures; ++m)
  {
    this->Measures[m].Add(rating.Quality.*kQualityMeasures[m].Field);
  }
  ++this->Counts[rating.Type - NotATet];
}

void QualitySummary::Merge(const QualitySummary& other)
{
  for (int m = 0; m < kNumberOfQualityMeasures; ++m)
  {
    this->Measures[m].Merge(other.Measures[m]);
  }
  for (int i = 0; i < kNumberOfDegenerateTypes; ++i)
  {
    this->Counts[i] += other.Counts[i];
  }
}
} // namespace localremesh
