#include "Quality/ShapeMeasures.h"

#include <algorithm>
#include <cmath>

namespace localremesh
{
const double kIdealDihedral = std::acos(1.0 / 3.0);

double ShapeFactor(const TetGeometry& g)
{
  if (g.SumLength2 <= 0.0 || g.Det == 0.0)
  {
    return 0.0;
  }
  // 9 V^2 = Det^2 / 4.
  const double value = 12.0 * std::cbrt(g.Det * g.Det / 4.0) / g.SumLength2;
  return g.Det > 0.0 ? value : -value;
}

double NormalizedShapeRatio(const TetGeometry& g)
{
  // r = 3|V| / A and R = |N| / (12 |V|), N = |a|^2 (b x c) + |b|^2 (c x a) + |c|^2 (a x b)
  // for the edges a, b, c from vertex 0, so 3r/R = 108 V^2 / (A |N|) = 3 Det^2 / (A |N|):
  // a form that stays finite as V -> 0.
  const Vec3& a = g.Edge[0];
  const Vec3& b = g.Edge[1];
  const Vec3& c = g.Edge[2];
  const Vec3 n = g.Length2[0] * Cross(b, c) + g.Length2[1] * Cross(c, a) + g.Length2[2] * Cross(a, b);
  double area = 0.0;
  for (double length : g.FaceNormalLength)
  {
    area += 0.5 * length;
  }
  const double denominator = area * Norm(n);
  if (denominator <= 0.0)
  {
    return 0.0;
  }
  return std::min(1.0, 3.0 * g.Det * g.Det / denominator);
}

double QS(const TetGeometry& g)
{
  return g.SumLength2 > 0.0 ? g.Volume() / g.SumLength2 : 0.0;
}

double QSNormalized(const TetGeometry& g)
{
  if (g.SumLength2 <= 0.0)
  {
    return 0.0;
  }
  const double lrms = std::sqrt(g.SumLength2 / 6.0);
  return 6.0 * std::sqrt(2.0) * g.Volume() / (lrms * lrms * lrms);
}

void DihedralAngles(const TetGeometry& g, double angles[6])
{
  for (int i = 0; i < 6; ++i)
  {
    angles[i] = DihedralAngle(g, i);
  }
}

double MinDihedralSine(const TetGeometry& g)
{
  // the sine is smallest at the angle farthest from 90 degrees: an extreme one
  int smallest, largest;
  ExtremeDihedralEdges(g, smallest, largest);
  return std::min(std::sin(DihedralAngle(g, smallest)), std::sin(DihedralAngle(g, largest)));
}
} // namespace localremesh
