// The kinds of cavity edit the stages make, one code each: written per new tet
// (the RepairType cell array) and counted in the reports.
#pragma once

namespace localremesh
{
/// What made a tet (RepairType's value): a repair of Remove Degenerate Tets (the
/// values of Type I-IV are the classification's), a reconnection, a size change.
enum class EditKind : int
{
  None = 0,
  TypeI = 1,   ///< split both crossing diagonals, collapse the edge between the new nodes
  TypeII = 2,  ///< split the edge of the smallest NE, collapse the new node with the node opposite
  TypeIII = 3, ///< collapse the shortest apex edge toward the basal node
  TypeIV = 4,  ///< collapse the shortest edge, the node left at its midpoint
  Relocation = 5, ///< beyond the paper: a free node of the tet moves, its connectivity kept
  Insertion = 6,  ///< beyond the paper: an edge of the tet split at the best point near it
  Reconnected = 7, ///< not a repair: tets made by a reconnection pass (RepairType's value)
  SplitLong = 8,     ///< size control (Local Remesh): a long edge split at its midpoint (Fig. 4)
  CollapseShort = 9, ///< size control: a short edge collapsed toward its kept end (Fig. 5)
  Refilled = 10      ///< beyond the paper: a tangled cavity refilled from a new node (Untangling.h)
};

} // namespace localremesh
