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
// The dihedral angle at edge i is between the faces opposite the two nodes of
// edge 5 - i; with their outward area vectors n1, n2, cos = -n1.n2 / (|n1||n2|)
// and sin = |Det| |e| / (|n1||n2|). Scaled by |n1||n2|, atan2 of the two is
// accurate near 0 and pi, where flat tets live.
double DihedralAngle(const TetGeometry& g, int i)
{
  const Vec3& n1 = g.FaceNormal[kTetEdges[5 - i][0]];
  const Vec3& n2 = g.FaceNormal[kTetEdges[5 - i][1]];
  const double sine = std::abs(g.Det) * std::sqrt(g.Length2[i]);
  const double cosine = -Dot(n1, n2);
  return (sine == 0.0 && cosine == 0.0) ? 0.0 : std::atan2(sine, cosine);
}

// The edges of the smallest and of the largest dihedral angle, picked by their
// cosines (a face without area counts as angle 0).
void ExtremeDihedralEdges(const TetGeometry& g, int& smallest, int& largest)
{
  double cosines[6];
  for (int i = 0; i < 6; ++i)
  {
    const int k = kTetEdges[5 - i][0], l = kTetEdges[5 - i][1];
    const double scale = g.FaceNormalLength[k] * g.FaceNormalLength[l];
    cosines[i] = scale > 0.0 ? -Dot(g.FaceNormal[k], g.FaceNormal[l]) / scale : 1.0;
  }
  const auto [low, high] = std::minmax_element(cosines, cosines + 6);
  smallest = static_cast<int>(high - cosines);
  largest = static_cast<int>(low - cosines);
}
}

void DihedralAngles(const TetGeometry& g, double angles[6])
{
  for (int i = 0; i < 6; ++i)
  {
    angles[i] = DihedralAngle(g, i);
  }
}

void DihedralAngleRange(const TetGeometry& g, double& minAngle, double& maxAngle)
{
  int smallest, largest;
  ExtremeDihedralEdges(g, smallest, largest);
  minAngle = DihedralAngle(g, smallest);
  maxAngle = DihedralAngle(g, largest);
}

double MinDihedralSine(const TetGeometry& g)
{
  // the sine is smallest at the angle farthest from 90 degrees: an extreme one
  int smallest, largest;
  ExtremeDihedralEdges(g, smallest, largest);
  return std::min(std::sin(DihedralAngle(g, smallest)), std::sin(DihedralAngle(g, largest)));
}

double EquiangleSkew(double minDihedral, double maxDihedral)
{
  const double pi = std::acos(-1.0);
  const double skew = std::max((maxDihedral - kIdealDihedral) / (pi - kIdealDihedral),
    (kIdealDihedral - minDihedral) / kIdealDihedral);
  return std::clamp(1.0 - skew, 0.0, 1.0);
}
} // namespace localremesh
