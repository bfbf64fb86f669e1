#include "Quality/TetQuality.h"

#include <algorithm>
#include <cmath>

namespace localremesh
{
TetQuality ComputeTetQuality(const Vec3 (&p)[4])
{
  const TetGeometry g(p);
  TetQuality q;
  q.SF = ShapeFactor(g);
  q.NSR = NormalizedShapeRatio(g);
  q.QS = QS(g);
  q.QSNormalized = QSNormalized(g);

  double minAngle, maxAngle;
  DihedralAngleRange(g, minAngle, maxAngle);
  q.EAS = EquiangleSkew(minAngle, maxAngle);
  q.MinDihedral = minAngle * kDegreesPerRadian;
  q.MaxDihedral = maxAngle * kDegreesPerRadian;

  q.EEDetail = MinEdgeEdgeDistance(g);
  q.NEDetail = MinNodeEdgeDistance(g);
  q.NFDetail = MinNodeFaceDistance(g);
  const double shortest = ShortestEdge(g, &q.ShortestEdgeIndex);
  if (g.MeanEdge > 0.0)
  {
    q.EE = q.EEDetail.Distance / g.MeanEdge;
    q.NE = q.NEDetail.Distance / g.MeanEdge;
    q.SE = shortest / g.MeanEdge;
    q.NF = q.NFDetail.Distance / g.MeanEdge;
  }
  return q;
}
} // namespace localremesh
