// The rigid region of §2.4: the elements next to a moving boundary move with
// it, so that the deformation is taken up further into the volume, where the
// repairs can act, instead of in the first layers of (often small, boundary
// layer) elements.
#pragma once

#include "Mesh/TetMesh.h"
#include "Motion/NodeGraph.h"

#include <array>
#include <vector>

namespace localremesh
{
/// y = Rotation (x - Centre) + Target (Rotation row-major); a pure translation
/// is kept as such, so that x + Shift is exact.
struct RigidMotion
{
  bool IsTranslation = true;
  Vec3 Shift = { 0, 0, 0 };
  std::array<double, 9> Rotation = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  Vec3 Centre = { 0, 0, 0 };
  Vec3 Target = { 0, 0, 0 };

  /// The displacement this motion gives a point at x.
  Vec3 Displacement(const Vec3& x) const;
};

/// The least-squares rigid motion taking points[i] to points[i] + d[i]
/// (Kabsch: the SVD of the cross-covariance, with the reflection excluded);
/// `misfit` gets the largest distance between a moved point and its target.
/// When every d[i] is the same, that translation, misfit 0.
RigidMotion FitRigidMotion(const std::vector<Vec3>& points, const std::vector<Vec3>& d, double& misfit);

struct RigidLayersReport
{
  Index LayerNodes = 0;   ///< free nodes that became prescribed
  Index Patches = 0;      ///< connected groups of moving prescribed nodes
  Index RigidPatches = 0; ///< of them, those whose motion is rigid
};

/// The moving boundary is the prescribed nodes with a nonzero displacement;
/// its patches are the connected components of the edges between two of them.
/// Every free node within `layers` edges of a patch (breadth-first, through
/// free nodes only) becomes prescribed, unless it is no nearer the patch
/// than a prescribed node that does not move (so that between a moving and a
/// fixed boundary at least half the layers stay free to take up the motion:
/// a sphere moved close to the outlet of a coarse duct pushed nodes through
/// it): when the patch's displacements are
/// reproduced by a rigid motion (to 1e-9 of its diameter + 1e-12 of its
/// largest displacement), with that motion at its own position, otherwise
/// with the inverse-squared-distance mean of its neighbours' in the patch and
/// its earlier layers (so the layers follow the boundary's shape). A node
/// reached from two patches in the same layer goes to the lower patch
/// (patches numbered by their smallest node id).
RigidLayersReport AddRigidLayers(const TetMesh& mesh, const NodeLists& neighbours, int layers,
  std::vector<char>& prescribed, std::vector<Vec3>& displacement);
} // namespace localremesh
