// A mesh under edit together with what travels with it (issue 25): per tet slot
// its region, the input tet it inherits cell data from and the kind of edit
// that made it; the faces of its non-tet cells; and the log of its nodes'
// events and deletions, which the writers replay on point data. The stages
// take it whole, so that no edit can update one companion and forget another.
#pragma once

#include "Mesh/CavityEdit.h"
#include "Mesh/EditStamps.h"
#include "Mesh/EditKind.h"
#include "Mesh/MeshLocks.h"
#include "Mesh/PointSource.h"
#include "Mesh/TetMesh.h"

#include <cstdint>
#include <vector>

namespace localremesh
{
struct TrackedMesh
{
  TetMesh Mesh;
  std::vector<std::int64_t> Regions; ///< per tet slot; empty: one region
  std::vector<Index> Origin;         ///< per tet slot: the input tet its cell data comes from
  std::vector<std::uint8_t> Kind;    ///< per tet slot: the EditKind that made it (0: untouched)
  FaceSet NonTetFaces;               ///< the triangles of the non-tet cells (locked)
  std::vector<PointEvent> Events;    ///< nodes created or moved, in order
  std::vector<Index> Deleted;        ///< nodes removed
  EditStamps Stamps;                 ///< every Apply's, at the nodes of the tets it made

  /// Every slot of Mesh as its own origin, untouched, with no events: the
  /// state of an input before a stage edits it.
  void StartTracking();
  /// Kind sized to every slot of Mesh (an edit makes slots; new ones untouched).
  void CoverSlots() { this->Kind.resize(this->Mesh.NumberOfSlots(), 0); }

  /// Makes an edit whose Added has no kNewNode: its tets replace Removed
  /// (TetMesh::ReplaceTets; `untangled` as there), each new slot gets its
  /// parent's origin, the cavity's region (an edit never joins two) and
  /// `kind`, and is logged in Made and Stamps. Returns the new slots (slot i for Added[i]),
  /// or nothing, the mesh as it was, when the mesh refuses the edit.
  std::vector<Index> Apply(const CavityEdit& edit, EditKind kind, bool untangled = false);

  /// The slots Apply made, in order (a slot again when made again), for a
  /// stage to read what a sweep made and then clear.
  std::vector<Index> Made;
};
} // namespace localremesh
