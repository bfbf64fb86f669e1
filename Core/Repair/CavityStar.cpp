#include "Repair/CavityStar.h"

#include "Base/TetTopology.h"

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
      const Index n = mesh.Neighbour(t, f);
      if (n == kNoIndex || !std::binary_search(cavity.begin(), cavity.end(), n))
      {
        boundary.push_back({ t, f });
      }
    }
  }
  return boundary;
}

void StarTets(const TetMesh& mesh, const std::vector<CavityFace>& boundary, Index centre, CavityEdit& edit,
  std::vector<CavityFace>& dropped)
{
  std::vector<Tet>& tets = edit.Added;
  std::vector<Index>& parents = edit.Parents;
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
} // namespace localremesh
