// The per-tetrahedron quantities every quality measure is built from, computed
// once: edge vectors and lengths, signed volume, face area vectors.
#pragma once

#include "Base/TetTopology.h"
#include "Base/Vec3.h"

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
  /// `edgeLengths` is false (the shape measures do not need them). Inline:
  /// the objective of every candidate tet of a sweep is built on it, and the
  /// compiler drops what a measure does not read.
  TetGeometry(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, bool edgeLengths = true)
    : P{ a, b, c, d }
  {
    this->SumLength2 = 0.0;
    double sumLength = 0.0;
    for (int i = 0; i < 6; ++i)
    {
      this->Edge[i] = this->P[kTetEdges[i][1]] - this->P[kTetEdges[i][0]];
      this->Length2[i] = Norm2(this->Edge[i]);
      this->Length[i] = edgeLengths ? std::sqrt(this->Length2[i]) : 0.0;
      this->SumLength2 += this->Length2[i];
      sumLength += this->Length[i];
    }
    this->MeanEdge = sumLength / 6.0;
    this->Det = Dot(this->Edge[0], Cross(this->Edge[1], this->Edge[2]));
    for (int f = 0; f < 4; ++f)
    {
      const Vec3& o = this->P[kTetFaces[f][0]];
      this->FaceNormal[f] = Cross(this->P[kTetFaces[f][1]] - o, this->P[kTetFaces[f][2]] - o);
      this->FaceNormalLength[f] = Norm(this->FaceNormal[f]);
    }
  }
  explicit TetGeometry(const Vec3 (&p)[4], bool edgeLengths = true)
    : TetGeometry(p[0], p[1], p[2], p[3], edgeLengths)
  {
  }
  double Volume() const { return Det / 6.0; }
  /// Barycentric coordinate of x for vertex f: its signed height over face f,
  /// as a fraction of the vertex's (Det != 0).
  double Barycentric(int f, const Vec3& x) const
  {
    return -Dot(FaceNormal[f], x - P[kTetFaces[f][0]]) / Det;
  }
};
} // namespace localremesh
