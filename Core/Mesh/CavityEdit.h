// One local edit of a tet mesh, whatever makes it (a flip, a degenerate tet's
// repair, a size change, a try on a copy of a neighbourhood): the tets it
// removes, the tets that replace them, the removed tet each new one inherits
// its cell data from, and the minimum objective before and after (§2.3's rule
// compares the two). TrackedMesh::Apply makes it.
#pragma once

#include "Mesh/TetMesh.h"
#include "Quality/QualityObjective.h"

#include <limits>
#include <vector>

namespace localremesh
{
/// Node id that stands, in Added, for the node an edit creates (a repair's
/// new centre: RepairPlan has its position).
constexpr Index kNewNode = std::numeric_limits<Index>::max();

struct CavityEdit
{
  std::vector<Index> Removed; ///< tet slots
  std::vector<Tet> Added;     ///< node ids; kNewNode for the node the edit creates
  std::vector<Index> Parents; ///< per added tet: the removed slot it inherits from
  double OldQuality = kInvalidTetQuality; ///< minimum objective of the removed tets (unrated: invalid)
  double NewQuality = kInvalidTetQuality; ///< minimum objective of the added tets
  /// The new tets retriangulate a planar boundary patch (TetMesh::ReplaceTets).
  bool ReshapesBoundary = false;

  bool Empty() const { return this->Added.empty(); }
};
} // namespace localremesh
