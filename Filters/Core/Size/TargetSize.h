// The edge length a mesh was made for, per node: what Local Remesh keeps over
// the steps of a loop (collapses remove nodes, stretching makes long edges).
#pragma once

#include "Mesh/PointSource.h"
#include "Mesh/TetMesh.h"

#include <vector>

namespace localremesh
{
/// The point array of target edge lengths Local Remesh writes for a loop's next
/// step, and reads back when no SizeArray is chosen.
constexpr const char* kTargetSizeArray = "TargetSize";

/// Mean length of the edges at each node (each edge counted once per tet it is
/// in, so a node's value leans toward the edges of its many-tet directions);
/// 0 for a node without tets.
std::vector<double> MeshEdgeLengths(const TetMesh& mesh);

/// The target edge length at nodes (a, b): the mean of the ends' values.
inline double EdgeTarget(const std::vector<double>& size, Index a, Index b)
{
  return 0.5 * (size[a] + size[b]);
}

/// Values of nodes created or moved by `events` (in order), from their sources
/// as they were then; grows `size` to `nodes` entries.
void ReplayEvents(std::vector<double>& size, Index nodes, const std::vector<PointEvent>& events, std::size_t first = 0);
} // namespace localremesh
