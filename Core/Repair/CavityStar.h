// The local edit every degenerate repair ends in (§2.3, Figs. 5-8): the tets of
// a cavity are replaced by one node joined to each face of the cavity's
// boundary. Splitting edges and collapsing the edge between two nodes, as the
// figures do step by step, leaves exactly this shape; building it at once lets
// a repair be checked before anything is changed.
#pragma once

#include "Mesh/CavityEdit.h"

#include <vector>

namespace localremesh
{
/// A face of the cavity's boundary: face Face (opposite local node Face) of tet Owner.
struct CavityFace
{
  Index Owner;
  int Face;
};

/// The faces of the cavity's tets (sorted slots) that no other cavity tet shares.
std::vector<CavityFace> CavityBoundary(const TetMesh& mesh, const std::vector<Index>& cavity);

/// Into edit.Added, for each boundary face not containing `centre`: the owner
/// tet with its node opposite the face replaced by `centre` (so orientation
/// carries over when the centre lies on the side of the face the replaced node
/// was on); into edit.Parents the owner of each. Faces that contain the centre
/// go to `dropped`.
void StarTets(const TetMesh& mesh, const std::vector<CavityFace>& boundary, Index centre, CavityEdit& edit,
  std::vector<CavityFace>& dropped);
} // namespace localremesh
