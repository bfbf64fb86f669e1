// Shewchuk's edge removal (§2.2): the m tets around an interior edge ab are
// replaced by the 2(m-2) tets over a triangulation of the edge's link polygon,
// chosen by dynamic programming to maximise the smallest quality, O(m^3).
// It is a sequence of 2-3 flips ending in a 3-2 flip; m = 3 is the 3-2 flip.
#pragma once

#include "Mesh/TetMesh.h"
#include "Quality/QualityObjective.h"

#include <array>
#include <vector>

namespace localremesh
{
struct EdgeRemoval
{
  double Quality = kInvalidTetQuality;    ///< smallest objective over the new tets
  std::vector<std::array<int, 3>> Triangles; ///< link indices i < j < k, m - 2 of them
};

/// What a caller needs of a removal's Quality. Only results above Floor
/// matter: triangles that cannot lift a sub-polygon above it are not
/// evaluated, and a Quality <= Floor is only known to be <= Floor. The default
/// Floor makes the result exact. Tets at or below Bar (at most Floor) are not
/// rated exactly: whether the Quality is above Bar is still told right.
struct RemovalBounds
{
  double Floor = -2.0;
  double Bar = -2.0;
};

/// `link` is the ring of nodes around ab, ordered so that the ring tets are
/// (a, b, link[i], link[i+1]) positively oriented (TetMesh::GetEdgeRing's order).
EdgeRemoval BestEdgeRemoval(const Vec3& a, const Vec3& b, const std::vector<Vec3>& link, Objective objective,
  RemovalBounds bounds = {});

/// The tets replacing the ring: for triangle (i, j, k), (L_i, L_k, L_j, a) and
/// (L_i, L_j, L_k, b).
std::vector<Tet> EdgeRemovalTets(
  Index a, Index b, const std::vector<Index>& link, const EdgeRemoval& removal);

} // namespace localremesh
