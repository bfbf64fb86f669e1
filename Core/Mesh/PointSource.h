// Where the point data of a node a repair creates or moves comes from: a
// weighted sum of the nodes around its position as they were before the edit,
// so that a linear field comes out exact (two nodes on an edge, or the four of
// the tet that contains the position).
#pragma once

#include "Mesh/TetMesh.h"

#include <array>

namespace localremesh
{
struct PointSource
{
  std::array<Index, 4> Nodes{ kNoIndex, kNoIndex, kNoIndex, kNoIndex };
  std::array<double, 4> Weights{};
  int Size = 0;

  /// (1 - t) a + t b
  static PointSource OnEdge(Index a, Index b, double t)
  {
    PointSource s;
    s.Nodes = { a, b, kNoIndex, kNoIndex };
    s.Weights = { 1.0 - t, t, 0.0, 0.0 };
    s.Size = 2;
    return s;
  }
};

/// What happened to a node: the event log replays on point data in order.
struct PointEvent
{
  Index Node;         ///< a new node, or one that moved
  PointSource Source; ///< its data from these nodes as they were then
};

/// x in tet n of the mesh by its barycentric coordinates (any below zero, from
/// round-off, clamped to zero and the rest scaled to sum to one).
PointSource InTet(const TetMesh& mesh, const Tet& n, const Vec3& x);
} // namespace localremesh
