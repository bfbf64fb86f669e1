// The per-tetrahedron quantities every quality measure is built from, computed
// once: edge vectors and lengths, signed volume, face area vectors.
#pragma once

#include "TetTopology.h"
#include "Vec3.h"

namespace localremesh
{
struct TetGeometry
{
  Vec3 P[4];
  Vec3 Edge[6];      ///< P[b] - P[a] for edge (a, b)
  double Length2[6]; ///< squared edge lengths
  double Length[6];  ///< edge lengths (only when constructed with edge lengths)
  double SumLength2; ///< sum of squared edge lengths (Eqs. 1, 3)
  double MeanEdge;   ///< mean edge length: the unit of EE, NE, SE, NF (idem)
  double Det;        ///< det[P1-P0, P2-P0, P3-P0] = 6 V, signed
  Vec3 FaceNormal[4]; ///< outward area vector of face f, |.| = 2 * area
  double FaceNormalLength[4]; ///< |FaceNormal[f]|

  /// The six square roots of the edge lengths are skipped when
  /// `edgeLengths` is false (the shape measures do not need them).
  explicit TetGeometry(const Vec3 (&p)[4], bool edgeLengths = true);
  double Volume() const { return Det / 6.0; }
  /// Barycentric coordinate of x for vertex f: its signed height over face f,
  /// as a fraction of the vertex's (Det != 0).
  double Barycentric(int f, const Vec3& x) const
  {
    return -Dot(FaceNormal[f], x - P[kTetFaces[f][0]]) / Det;
  }
};
} // namespace localremesh
