#include "ShapeMeasures.h"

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

namespace
{
// Angle between the two faces on edge i = (a, b): the angle between u = c - a and
// w = d - a projected normal to e. Scaled by |e|^2, its sine is |Det| |e| and its
// cosine (u.w)|e|^2 - (u.e)(w.e); atan2 of the two keeps it accurate near 0 and pi.
void DihedralSineCosine(const TetGeometry& g, int i, double& sine, double& cosine)
{
  const Vec3& e = g.Edge[i];
  const int a = kTetEdges[i][0];
  const Vec3 u = g.P[kTetEdges[5 - i][0]] - g.P[a];
  const Vec3 w = g.P[kTetEdges[5 - i][1]] - g.P[a];
  sine = std::abs(g.Det) * g.Length[i];
  cosine = Dot(u, w) * g.Length2[i] - Dot(u, e) * Dot(w, e);
}

double Angle(double sine, double cosine)
{
  return (sine == 0.0 && cosine == 0.0) ? 0.0 : std::atan2(sine, cosine);
}
}

void DihedralAngles(const TetGeometry& g, double angles[6])
{
  for (int i = 0; i < 6; ++i)
  {
    double sine, cosine;
    DihedralSineCosine(g, i, sine, cosine);
    angles[i] = Angle(sine, cosine);
  }
}

void DihedralAngleRange(const TetGeometry& g, double& minAngle, double& maxAngle)
{
  double sines[6], cosines[6], normalised[6];
  for (int i = 0; i < 6; ++i)
  {
    DihedralSineCosine(g, i, sines[i], cosines[i]);
    const double length = std::sqrt(sines[i] * sines[i] + cosines[i] * cosines[i]);
    normalised[i] = length > 0.0 ? cosines[i] / length : 1.0; // degenerate: angle 0
  }
  // the largest cosine is the smallest angle
  const auto [low, high] = std::minmax_element(normalised, normalised + 6);
  const int smallest = static_cast<int>(high - normalised);
  const int largest = static_cast<int>(low - normalised);
  minAngle = Angle(sines[smallest], cosines[smallest]);
  maxAngle = Angle(sines[largest], cosines[largest]);
}

double MinDihedralSine(const TetGeometry& g)
{
  double smallest = 1.0;
  for (int i = 0; i < 6; ++i)
  {
    double sine, cosine;
    DihedralSineCosine(g, i, sine, cosine);
    const double length = std::sqrt(sine * sine + cosine * cosine);
    smallest = std::min(smallest, length > 0.0 ? sine / length : 0.0);
  }
  return smallest;
}

double EquiangleSkew(double minDihedral, double maxDihedral)
{
  const double pi = std::acos(-1.0);
  const double skew = std::max((maxDihedral - kIdealDihedral) / (pi - kIdealDihedral),
    (kIdealDihedral - minDihedral) / kIdealDihedral);
  return std::clamp(1.0 - skew, 0.0, 1.0);
}
} // namespace localremesh
