#include "TetGeometry.h"

namespace localremesh
{
TetGeometry::TetGeometry(const Vec3 (&p)[4], bool edgeLengths)
{
  for (int i = 0; i < 4; ++i)
  {
    this->P[i] = p[i];
  }
  this->SumLength2 = 0.0;
  double sumLength = 0.0;
  for (int i = 0; i < 6; ++i)
  {
    this->Edge[i] = p[kTetEdges[i][1]] - p[kTetEdges[i][0]];
    this->Length2[i] = Norm2(this->Edge[i]);
    this->Length[i] = edgeLengths ? std::sqrt(this->Length2[i]) : 0.0;
    this->SumLength2 += this->Length2[i];
    sumLength += this->Length[i];
  }
  this->MeanEdge = sumLength / 6.0;
  this->Det = Dot(this->Edge[0], Cross(this->Edge[1], this->Edge[2]));
  for (int f = 0; f < 4; ++f)
  {
    const Vec3& a = p[kTetFaces[f][0]];
    this->FaceNormal[f] = Cross(p[kTetFaces[f][1]] - a, p[kTetFaces[f][2]] - a);
    this->FaceNormalLength[f] = Norm(this->FaceNormal[f]);
  }
}
} // namespace localremesh
