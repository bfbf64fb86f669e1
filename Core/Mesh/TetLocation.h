// Where a point lies among tets of the mesh: the centroid of a tet, and the tet
// of a set that contains a point (how new tets and nodes choose the input cell
// their data comes from).
#pragma once

#include "Mesh/TetMesh.h"

#include <vector>

namespace localremesh
{
Vec3 Centroid(const TetMesh& mesh, const Tet& t);

/// Which of `tets` (node ids of mesh) contains x: the one whose smallest
/// barycentric coordinate of x is largest (exactly the container when there is
/// one). Data parents of new tets are chosen so.
std::size_t ContainingTet(const TetMesh& mesh, const std::vector<Tet>& tets, const Vec3& x);
} // namespace localremesh
