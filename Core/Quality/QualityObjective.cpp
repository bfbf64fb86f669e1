#include "Quality/QualityObjective.h"

#include "Quality/Predicates.h"
#include "Quality/ShapeMeasures.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace localremesh
{
namespace
{
/// Polynomial arctangent of y / x (y >= 0): within 1.2e-5 rad of std::atan2
/// (Abramowitz & Stegun 4.4.47 on the octant).
double ApproximateAngle(double y, double x)
{
  const double ax = std::abs(x);
  const bool steep = y > ax;
  const double r = steep ? ax / y : (ax > 0.0 ? y / ax : 0.0);
  const double r2 = r * r;
  double angle = r * (0.9998660 + r2 * (-0.3302995 + r2 * (0.1801410 + r2 * (-0.0851330 + r2 * 0.0208351))));
  if (steep)
  {
    angle = 0.5 * M_PI - angle;
  }
  return x < 0.0 ? M_PI - angle : angle;
}

/// EAS of the tet from the polynomial angles: within 1e-5 of the exact value
/// (dEAS/dangle is at most 1 / kIdealDihedral).
double ApproximateEquiangleSkew(const TetGeometry& g)
{
  int smallest, largest;
  ExtremeDihedralEdges(g, smallest, largest);
  const auto angle = [&g](int i) {
    const Vec3& n1 = g.FaceNormal[kTetEdges[5 - i][0]];
    const Vec3& n2 = g.FaceNormal[kTetEdges[5 - i][1]];
    return ApproximateAngle(std::abs(g.Det) * std::sqrt(g.Length2[i]), -Dot(n1, n2));
  };
  return EquiangleSkew(angle(smallest), angle(largest));
}

/// Ten times the approximation's bound: a tet this far outside the window is
/// outside it exactly too.
constexpr double kWindowMargin = 1e-4;
} // namespace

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

double TetObjectiveWithin(const ObjectiveWindow& window, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d)
{
  const Objective objective = window.Of;
  const double low = window.Low, high = window.High;
  assert(low < high);
  if (objective != Objective::EAS)
  {
    return std::clamp(TetObjective(objective, a, b, c, d), low, high);
  }
  if (Orient3D(a, b, c, d) <= 0)
  {
    return std::max(kInvalidTetQuality, low);
  }
  const TetGeometry g(a, b, c, d, false);
  const double estimate = ApproximateEquiangleSkew(g);
  if (estimate <= low - kWindowMargin)
  {
    return low;
  }
  if (estimate >= high + kWindowMargin)
  {
    return high;
  }
  double smallest, largest;
  DihedralAngleRange(g, smallest, largest);
  return std::clamp(EquiangleSkew(smallest, largest), low, high);
}
const char* ObjectiveName(Objective objective)
{
  switch (objective)
  {
    case Objective::EAS:
      return "EAS";
    case Objective::SF:
      return "SF";
    case Objective::NSR:
      return "NSR";
    case Objective::MinSine:
      return "Min sine of dihedral angles";
  }
  return "Unknown";
}
} // namespace localremesh
