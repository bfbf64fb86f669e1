// What Compute EE/NE Quality reports of a mesh: every measure of a tet, its
// Type I-IV class, and statistics over the tets that merge across threads
// and pieces.
#pragma once

#include "Base/RunningStatistics.h"
#include "Quality/DegenerateClassification.h"
#include "Quality/TetQuality.h"

#include <iterator>

namespace localremesh
{
/// One measure of TetQuality as a named column (the cell arrays, in order).
struct QualityMeasure
{
  const char* Name;
  double TetQuality::*Field;
};
inline constexpr QualityMeasure kQualityMeasures[] = {
  { "SF", &TetQuality::SF },
  { "NSR", &TetQuality::NSR },
  { "QS", &TetQuality::QS },
  { "QSNormalized", &TetQuality::QSNormalized },
  { "EAS", &TetQuality::EAS },
  { "MinDihedralAngle", &TetQuality::MinDihedral },
  { "MaxDihedralAngle", &TetQuality::MaxDihedral },
  { "EE", &TetQuality::EE },
  { "NE", &TetQuality::NE },
  { "SE", &TetQuality::SE },
  { "NF", &TetQuality::NF },
};
inline constexpr int kNumberOfQualityMeasures = int(std::size(kQualityMeasures));

/// A tet's measures and class (Classify with the exact orientation).
struct TetRating
{
  TetQuality Quality;
  DegenerateType Type = Fine;
};
TetRating RateTet(const Vec3 (&p)[4], const ClassificationThresholds& thresholds);

/// The measures' statistics over the rated tets and the count of each type
/// (non-tet cells counted as NotATet, left out of the statistics).
struct QualitySummary
{
  RunningStatistics Measures[kNumberOfQualityMeasures];
  CountsByType Counts{};

  void Add(const TetRating& rating);
  void AddNonTet() { ++this->Counts[0]; }
  void Merge(const QualitySummary& other);
};
} // namespace localremesh
