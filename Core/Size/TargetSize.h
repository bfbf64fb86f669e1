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

/// The edge length a mesh was made for, per node (0 for a node without tets):
/// the geometric mean of the mean length of its edges and of the edge of the
/// regular tet of its tets' mean volume (times kEdgePerVolumeLength). Both, as
/// neither alone keeps the node count when Local Remesh takes the size from a
/// deformed mesh: the edges follow every stretch and squash of the motion, the
/// volumes miss that a shear's long edges are long. On the gmsh cubes at 0.1
/// and 0.06 sheared, stretched and compressed as in §3.2, the nodes changed by
/// -13.9..-2.8% with the edges alone, +4.8..+16.5% with the volumes alone,
/// -6.4..+4.8% with their mean (undeformed: the same nodes either way).
std::vector<double> MeshSizes(const TetMesh& mesh);

/// A mesh's mean edge length at a node over the regular-tet length of its tets'
/// mean volume: the median per node over undeformed meshes of gmsh (cubes at 0.1
/// and 0.06, the sphere duct at 0.157 and 0.08) and TetGen (the -pq1.414 cube) is
/// 1.058-1.082 (1.34 on the sheared cubes).
constexpr double kEdgePerVolumeLength = 1.07;

/// The target edge length at nodes (a, b): the mean of the ends' values.
inline double EdgeTarget(const std::vector<double>& size, Index a, Index b)
{
  return 0.5 * (size[a] + size[b]);
}

/// Values of nodes created or moved by `events` (in order), from their sources
/// as they were then; grows `size` to `nodes` entries.
void ReplayEvents(std::vector<double>& size, Index nodes, const std::vector<PointEvent>& events, std::size_t first = 0);
} // namespace localremesh
