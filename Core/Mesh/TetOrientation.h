// Whether a tet of the mesh is positively oriented, by the exact predicate:
// the test every stage uses to call a tet inverted or flat (not positive).
#pragma once

#include "Mesh/TetMesh.h"
#include "Quality/Predicates.h"

namespace localremesh
{
inline bool IsPositiveTet(const TetMesh& mesh, Index t)
{
  Vec3 p[4];
  mesh.GetTetPoints(t, p);
  return Orient3D(p[0], p[1], p[2], p[3]) > 0;
}
} // namespace localremesh
