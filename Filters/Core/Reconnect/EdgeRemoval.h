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

/// `link` is the ring of nodes around ab, ordered so that the ring tets are
/// (a, b, link[i], link[i+1]) positively oriented (TetMesh::GetEdgeRing's order).
/// Only results above `floor` matter to the caller: triangles that cannot lift
/// a sub-polygon above it are not evaluated, and a Quality <= floor is only
/// known to be <= floor. The default floor makes the result exact. Tets at or
/// below `bar` (at most floor) are not rated exactly: whether the Quality is
/// above bar is still told right.
EdgeRemoval BestEdgeRemoval(const Vec3& a, const Vec3& b, const std::vector<Vec3>& link,
  Objective objective, double floor = -2.0, double bar = -2.0);

/// The tets replacing the ring: for triangle (i, j, k), (L_i, L_k, L_j, a) and
/// (L_i, L_j, L_k, b).
std::vector<Tet> EdgeRemovalTets(
  Index a, Index b, const std::vector<Index>& link, const EdgeRemoval& removal);

/// Quality of the worse of the two tets over triangle (i, j, k) of the link.
double EdgeRemovalTriangleQuality(const Vec3& a, const Vec3& b, const Vec3& li, const Vec3& lj,
  const Vec3& lk, Objective objective);
} // namespace localremesh
