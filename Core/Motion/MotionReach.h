// How far the pseudo-elastic solve reaches (beyond the paper, §2.4 solves the
// whole domain). A body's motion decays away from it (in 3D elasticity like the
// body's size over the distance), so far from every moving boundary the free
// nodes hardly move, yet a whole-domain solve pays for them all. Truncated, the
// solve covers the nodes within Reach x the moving boundary's extent (the
// diagonal of its bounding box) of it, and holds the nodes past that at zero
// displacement, as a wall would: cost follows the moving boundary, not the
// domain. Figures of what the truncation costs in quality: docs/user-guide.md.
#pragma once

#include "Motion/NodeGraph.h"

#include <vector>

namespace localremesh
{
struct MotionReachReport
{
  double Distance = 0.0; ///< the reach (0: the whole domain)
  Index Held = 0;        ///< free nodes held at zero displacement beyond it
};

/// Marks `prescribed` (with zero `displacement`) every free node farther than
/// `reach` times the moving boundary's extent from the moving boundary (the
/// prescribed nodes with a nonzero displacement), distances measured to the
/// nearest moving node propagated along edges (nodes reached through the
/// region only). reach <= 0, or no moving node: nothing changes.
MotionReachReport HoldBeyondReach(const TetMesh& mesh, const NodeLists& neighbours, double reach,
  std::vector<char>& prescribed, std::vector<Vec3>& displacement);
} // namespace localremesh
