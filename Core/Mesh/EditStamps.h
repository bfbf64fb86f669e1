// When a tracked mesh's nodes last changed (TrackedMesh::Apply stamps them):
// what lets a stage remember a search on part of the mesh, valid while no edit
// reaches that part.
#pragma once

#include "Mesh/TetMesh.h"

#include <cstdint>
#include <vector>

namespace localremesh
{
struct EditStamps
{
  /// The edits made so far (the last one's stamp).
  std::uint32_t Stamp = 1;
  /// Per node: the Stamp of the last edit that made a tet at it (0: none).
  std::vector<std::uint32_t> Node;

  /// A new edit, which made the tets in `slots`.
  void Edited(const TetMesh& mesh, const std::vector<Index>& slots);
  /// Whether no edit made a tet at a node of `slots` after `stamp`.
  bool UnchangedSince(const TetMesh& mesh, const std::vector<Index>& slots, std::uint32_t stamp) const;
  /// Whether an edit made a tet at node v after `stamp`.
  bool ChangedSince(Index v, std::uint32_t stamp) const
  {
    return v < Index(this->Node.size()) && this->Node[v] > stamp;
  }
};
} // namespace localremesh
