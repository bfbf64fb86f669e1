// What the locked surface lets a tet reach (beyond the paper; issue 24): the
// faces of the boundary and of interfaces never change, so neither does the
// wedge between two of them around a locked edge. Every tet that fills such a
// wedge has a dihedral angle at the edge no larger than the wedge's, and one of
// them always will: a wedge under 14.1 degrees (EAS 0.2, the degenerate
// threshold of §3.2) leaves a degenerate tet there whatever is repaired.
// (A locked triangle alone bounds nothing so: the best apex over a cap of
// 175-179.5 degrees gives EAS 0.56, over a 7-degree needle 0.84.)
#pragma once

#include "Mesh/MeshLocks.h"
#include "Mesh/TetMesh.h"

namespace localremesh
{
/// The highest EAS (Eq. 4 with dihedral angles) that any tet at a locked edge
/// of tet t can have in any mesh with the same locked faces: the smallest
/// wedge of t's locked edges over the ideal dihedral angle; 1 when none bounds it.
double SurfaceBound(const TetMesh& mesh, Index t, const LockedFaceSet& locked);
} // namespace localremesh
