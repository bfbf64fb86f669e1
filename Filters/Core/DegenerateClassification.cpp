#include "DegenerateClassification.h"

namespace localremesh
{
DegenerateType Classify(
  const TetQuality& q, int orientation, const ClassificationThresholds& thresholds)
{
  if (orientation <= 0)
  {
    return Inverted;
  }
  if (q.SE < thresholds.SE)
  {
    return TypeIV;
  }
  if (q.NE < thresholds.NE)
  {
    return TypeII;
  }
  if (q.EAS < thresholds.EAS && q.NFDetail.ProjectsInside)
  {
    return TypeIII;
  }
  if (q.EE < thresholds.EE && q.EEDetail.Crossing)
  {
    return TypeI;
  }
  return Fine;
}

const char* DegenerateTypeName(int type)
{
  switch (type)
  {
    case NotATet:
      return "Not a tet";
    case Fine:
      return "Fine";
    case TypeI:
      return "Type I";
    case TypeII:
      return "Type II";
    case TypeIII:
      return "Type III";
    case TypeIV:
      return "Type IV";
    case Inverted:
      return "Inverted";
    default:
      return "Unknown";
  }
}
} // namespace localremesh
