// The tets around one node as their corner points, with the node's corner of
// each marked: what a search for the node's position evaluates, the node at a
// trial point and every other corner where the caller has it (the mesh's
// points, or positions a search has moved them to).
#pragma once

#include "Mesh/TetMesh.h"

#include <array>
#include <vector>

namespace localremesh
{
struct StarCorners
{
  std::vector<std::array<Vec3, 4>> Corners;
  std::vector<int> Centre; ///< which corner of each tet is the node's

  /// From `tets` (each with `centre` once: a node id or kNewNode), the other
  /// corners at point(node); false when a tet lacks the centre.
  template <class PointOf>
  bool Gather(const std::vector<Tet>& tets, Index centre, PointOf point)
  {
    this->Corners.clear();
    this->Centre.clear();
    for (const Tet& n : tets)
    {
      const int at = LocalIndex(n, centre);
      if (at < 0)
      {
        return false;
      }
      std::array<Vec3, 4> p;
      for (int k = 0; k < 4; ++k)
      {
        p[k] = k == at ? Vec3{ 0, 0, 0 } : point(n[k]);
      }
      this->Corners.push_back(p);
      this->Centre.push_back(at);
    }
    return true;
  }
  bool Gather(const TetMesh& mesh, const std::vector<Tet>& tets, Index centre)
  {
    return this->Gather(tets, centre, [&mesh](Index v) -> const Vec3& { return mesh.Point(v); });
  }
  bool Empty() const { return this->Corners.empty(); }
  /// The largest distance from x to a corner that is not the node's.
  double Reach(const Vec3& x) const
  {
    double reach = 0.0;
    for (std::size_t i = 0; i < this->Corners.size(); ++i)
    {
      for (int k = 0; k < 4; ++k)
      {
        reach = k == this->Centre[i] ? reach : std::max(reach, Norm(this->Corners[i][k] - x));
      }
    }
    return reach;
  }
};
} // namespace localremesh
