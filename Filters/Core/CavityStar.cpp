#include "CavityStar.h"

#include "TetGeometry.h"
#include "TetTopology.h"

#include <algorithm>

namespace localremesh
{
std::vector<CavityFace> CavityBoundary(const TetMesh& mesh, const std::vector<Index>& cavity)
{
  std::vector<CavityFace> boundary;
  for (Index t : cavity)
  {
    for (int f = 0; f < 4; ++f)
    {
      const Index n = mesh.Neighbor(t, f);
      if (n == kNoIndex || !std::binary_search(cavity.begin(), cavity.end(), n))
      {
        boundary.push_back({ t, f });
      }
    }
  }
  return boundary;
}

void StarTets(const TetMesh& mesh, const std::vector<CavityFace>& boundary, Index centre,
  std::vector<Tet>& tets, std::vector<Index>& parents, std::vector<CavityFace>& dropped)
{
  tets.clear();
  parents.clear();
  dropped.clear();
  for (const CavityFace& face : boundary)
  {
    Tet t = mesh.Nodes(face.Owner);
    if (std::find(t.begin(), t.end(), centre) != t.end() && t[face.Face] != centre)
    {
      dropped.push_back(face);
      continue;
    }
    t[face.Face] = centre;
    tets.push_back(t);
    parents.push_back(face.Owner);
  }
}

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
