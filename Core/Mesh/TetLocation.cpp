#include "Mesh/TetLocation.h"

#include "Quality/TetGeometry.h"

#include <algorithm>

namespace localremesh
{
Vec3 Centroid(const TetMesh& mesh, const Tet& t)
{
  Vec3 c = { 0, 0, 0 };
  for (Index v : t)
  {
    c = c + 0.25 * mesh.Point(v);
  }
  return c;
}

std::size_t ContainingTet(const TetMesh& mesh, const std::vector<Tet>& tets, const Vec3& x)
{
  std::size_t best = 0;
  double bestValue = -1e300;
  for (std::size_t i = 0; i < tets.size(); ++i)
  {
    Vec3 p[4];
    for (int k = 0; k < 4; ++k)
    {
      p[k] = mesh.Point(tets[i][k]);
    }
    const TetGeometry g(p);
    if (g.Det == 0.0)
    {
      continue;
    }
    double smallest = 1e300;
    for (int f = 0; f < 4; ++f)
    {
      smallest = std::min(smallest, g.Barycentric(f, x));
    }
    if (smallest > bestValue)
    {
      bestValue = smallest;
      best = i;
    }
  }
  return best;
}
} // namespace localremesh
