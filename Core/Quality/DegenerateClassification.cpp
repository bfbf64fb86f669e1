#include "Quality/DegenerateClassification.h"

#include "Quality/Predicates.h"

#include <cctype>

namespace localremesh
{
DegenerateType Classify(
  const TetQuality& q, int orientation, const ClassificationThresholds& thresholds)
{
  if (orientation <= 0)
  {
    return Inverted;
  }
  // Only low-quality tets are degenerate: §3.2 classifies "each element with EAS < 0.2"; a tet
  // with a short NE but good angles is not flat and no repair of it raises the quality.
  if (!(q.EAS < thresholds.EAS))
  {
    return Fine;
  }
  if (q.SE < thresholds.SE)
  {
    return TypeIV;
  }
  if (q.NE < thresholds.NE)
  {
    return TypeII;
  }
  if (q.NFDetail.ProjectsInside)
  {
    return TypeIII;
  }
  if (q.EE < thresholds.EE && q.EEDetail.Crossing)
  {
    return TypeI;
  }
  return Fine;
}

DegenerateType ClassifyTet(const Vec3 (&p)[4], const ClassificationThresholds& thresholds, double* eas,
  double* minDihedral)
{
  double low, high;
  DihedralAngleRange(TetGeometry(p), low, high);
  const double value = EquiangleSkew(low, high); // as ComputeTetQuality computes them
  if (eas)
  {
    *eas = value;
  }
  if (minDihedral)
  {
    *minDihedral = low * kDegreesPerRadian;
  }
  const int orientation = Orient3D(p[0], p[1], p[2], p[3]);
  if (orientation <= 0 || !(value < thresholds.EAS))
  {
    return orientation <= 0 ? Inverted : Fine;
  }
  return Classify(ComputeTetQuality(p), orientation, thresholds);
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

std::string DegenerateTypeKey(int type)
{
  std::string key;
  bool wordStart = true;
  for (const char* c = DegenerateTypeName(type); *c; ++c)
  {
    if (*c == ' ')
    {
      wordStart = true;
      continue;
    }
    key += wordStart ? char(std::toupper(static_cast<unsigned char>(*c))) : *c;
    wordStart = false;
  }
  return key;
}
} // namespace localremesh
