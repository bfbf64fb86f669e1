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

#include <functional>
#include <vector>

namespace localremesh
{
/// The highest EAS (Eq. 4 with dihedral angles) that any tet at a locked edge
/// of tet t can have in any mesh with the same locked faces: the smallest
/// wedge of t's locked edges over the ideal dihedral angle; 1 when none bounds it.
double SurfaceBound(const TetMesh& mesh, Index t, const LockedFaceSet& locked);

/// The cell array that flags the tets a removal gave up for their bound, with
/// the bound (0 on every other tet).
constexpr const char* kSurfaceBoundArray = "SurfaceBound";

/// A degenerate tet left because its SurfaceBound is under the degenerate
/// threshold, by its nodes (sorted): stages after the removal renumber slots.
struct BoundedTet
{
  Tet Nodes{};
  double Bound = 1.0;
};

/// The kSurfaceBoundArray of a stage's output: for each of its `cells` cells,
/// whose nodes are `nodesOf(c)` in output point ids (any order; kNoIndex for a
/// cell that is no tet), the bound of the tet of `bounded` with those nodes, or
/// 0. `coreNodes` gives the core node of each output point (empty: the same).
std::vector<double> SurfaceBoundsOfCells(const std::vector<BoundedTet>& bounded, std::size_t cells,
  const std::function<Tet(std::size_t)>& nodesOf, const std::vector<Index>& coreNodes);
} // namespace localremesh
