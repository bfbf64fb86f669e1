#include "QualityObjective.h"

#include "Predicates.h"
#include "ShapeMeasures.h"

#include <algorithm>

namespace localremesh
{
double TetObjective(Objective objective, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d)
{
  if (Orient3D(a, b, c, d) <= 0)
  {
    return kInvalidTetQuality;
  }
  const TetGeometry g(a, b, c, d, false); // the shape measures need no edge lengths
  switch (objective)
  {
    case Objective::SF:
      return ShapeFactor(g);
    case Objective::NSR:
      return NormalizedShapeRatio(g);
    case Objective::MinSine:
      return MinDihedralSine(g);
    case Objective::EAS:
    default:
    {
      double low, high;
      DihedralAngleRange(g, low, high);
      return EquiangleSkew(low, high);
    }
  }
}
} // namespace localremesh
