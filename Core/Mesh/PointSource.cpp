#include "Mesh/PointSource.h"

#include "Quality/TetGeometry.h"

#include <algorithm>

namespace localremesh
{
PointSource InTet(const TetMesh& mesh, const Tet& n, const Vec3& x)
{
  Vec3 p[4];
  for (int k = 0; k < 4; ++k)
  {
    p[k] = mesh.Point(n[k]);
  }
  const TetGeometry g(p, false);
  PointSource s;
  s.Nodes = n;
  s.Size = 4;
  double sum = 0.0;
  for (int k = 0; k < 4; ++k)
  {
    s.Weights[k] = g.Det != 0.0 ? std::max(0.0, g.Barycentric(k, x)) : 0.25;
    sum += s.Weights[k];
  }
  for (double& w : s.Weights)
  {
    w = sum > 0.0 ? w / sum : 0.25;
  }
  return s;
}
} // namespace localremesh
