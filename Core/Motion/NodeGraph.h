// Per-node lists the mesh motion needs (§2.4): the tets at each node, for
// assembling the stiffness row by row, and the nodes sharing an edge with it,
// for the sparsity pattern and the breadth-first search of the rigid layers.
#pragma once

#include "Base/ParallelFor.h"
#include "Mesh/TetMesh.h"

#include <cstdint>
#include <vector>

namespace localremesh
{
/// A list per node, stored compressed: node v's items are Items[Offsets[v]] up
/// to Items[Offsets[v + 1]].
struct NodeLists
{
  std::vector<std::int64_t> Offsets; ///< NumberOfPoints() + 1 entries
  std::vector<Index> Items;

  Index Size(Index v) const { return static_cast<Index>(this->Offsets[v + 1] - this->Offsets[v]); }
  const Index* begin(Index v) const { return this->Items.data() + this->Offsets[v]; }
  const Index* end(Index v) const { return this->Items.data() + this->Offsets[v + 1]; }
};

/// The live tets at each node, in increasing slot order (so sums over them run
/// in the same order whichever node asks: the assembled matrix is exactly
/// symmetric).
NodeLists NodeTets(const TetMesh& mesh);

/// The nodes sharing a tet (hence an edge) with each node, sorted, without the
/// node itself.
NodeLists NodeNeighbours(const TetMesh& mesh, const NodeLists& tets, const ParallelForFunction& parallelFor = {});

/// Both lists, built once for the motion's two uses of them (rigid layers, assembly).
struct NodeGraph
{
  NodeLists Tets, Neighbours;
  explicit NodeGraph(const TetMesh& mesh, const ParallelForFunction& parallelFor = {})
    : Tets(NodeTets(mesh))
    , Neighbours(NodeNeighbours(mesh, this->Tets, parallelFor))
  {
  }
};
} // namespace localremesh
