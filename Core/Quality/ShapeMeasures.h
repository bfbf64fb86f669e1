// Classical tetrahedron shape measures of the paper's §2.1 (Eqs. 1-4).
// All are finite for flat, zero-volume and inverted tets.
#pragma once

#include "Quality/TetGeometry.h"

#include <algorithm>
#include <cmath>

namespace localremesh
{
constexpr double kDegreesPerRadian = 180.0 / M_PI;

/// Ideal dihedral angle of the regular tetrahedron, acos(1/3) = 70.53 deg (Eq. 4).
extern const double kIdealDihedral;

/// Eq. 1: sign(V) 12 (9 V^2)^(1/3) / sum l^2; 1 for the regular tet.
double ShapeFactor(const TetGeometry& g);
/// Eq. 2: 3 r / R (inradius over circumradius), in [0, 1]; 0 when flat.
double NormalizedShapeRatio(const TetGeometry& g);
/// Eq. 3 exactly as printed: V / sum l^2 (signed, dimension of a length).
double QS(const TetGeometry& g);
/// Dimensionless QS: 6 sqrt(2) V / l_rms^3, scaled to 1 for the regular tet
/// (the reciprocal of verdict's aspect gamma).
double QSNormalized(const TetGeometry& g);
/// The dihedral angle at edge i is between the faces opposite the two nodes of
/// edge 5 - i; with their outward area vectors n1, n2, cos = -n1.n2 / (|n1||n2|)
/// and sin = |Det| |e| / (|n1||n2|). Scaled by |n1||n2|, atan2 of the two is
/// accurate near 0 and pi, where flat tets live. (Inline, like the two below:
/// every objective evaluation of a sweep runs them.)
inline double DihedralAngle(const TetGeometry& g, int i)
{
  const Vec3& n1 = g.FaceNormal[kTetEdges[5 - i][0]];
  const Vec3& n2 = g.FaceNormal[kTetEdges[5 - i][1]];
  const double sine = std::abs(g.Det) * std::sqrt(g.Length2[i]);
  const double cosine = -Dot(n1, n2);
  return (sine == 0.0 && cosine == 0.0) ? 0.0 : std::atan2(sine, cosine);
}
/// The edges of the smallest and of the largest dihedral angle, picked by their
/// cosines (a face without area counts as angle 0).
inline void ExtremeDihedralEdges(const TetGeometry& g, int& smallest, int& largest)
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
/// Interior dihedral angle at each edge (kTetEdges order), radians in [0, pi].
/// Computed from |V| so that an inverted tet gets the angles of its mirror image.
void DihedralAngles(const TetGeometry& g, double angles[6]);
/// The smallest and largest of DihedralAngles(), evaluating two arctangents
/// instead of six (the angle is monotone in its normalised cosine).
inline void DihedralAngleRange(const TetGeometry& g, double& minAngle, double& maxAngle)
{
  int smallest, largest;
  ExtremeDihedralEdges(g, smallest, largest);
  minAngle = DihedralAngle(g, smallest);
  maxAngle = DihedralAngle(g, largest);
}
/// Smallest sine of the six dihedral angles: 0 when flat (either way), 0.943
/// for the regular tet. The usual objective of topological improvement.
double MinDihedralSine(const TetGeometry& g);
/// Eq. 4 with dihedral angles: 1 for the regular tet, 0 when flat.
inline double EquiangleSkew(double minDihedral, double maxDihedral)
{
  const double skew = std::max((maxDihedral - kIdealDihedral) / (M_PI - kIdealDihedral),
    (kIdealDihedral - minDihedral) / kIdealDihedral);
  return std::clamp(1.0 - skew, 0.0, 1.0);
}
} // namespace localremesh
