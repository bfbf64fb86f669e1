// What no stage may change (§2.2): boundary faces, faces between regions,
// faces next to non-tet cells, and every node on them.
#pragma once

#include "Mesh/TetMesh.h"

#include <algorithm>
#include <functional>
#include <set>

namespace localremesh
{
enum class FaceKind : std::uint8_t
{
  Interior = 0,        ///< free: two tets of the same region
  Boundary = 1,        ///< one tet and nothing else behind it
  RegionInterface = 2, ///< two tets of different region value
  NonTetInterface = 3, ///< one tet, a non-tet cell behind it
};

using FaceSet = std::set<std::array<Index, 3>>;

struct MeshLocks
{
  std::vector<FaceKind> Faces;     ///< 4 per tet slot, FaceKind of face f of tet t at 4t+f
  std::vector<char> LockedPoints;  ///< per node
  Index NumberOfLockedFaces[4] = { 0, 0, 0, 0 }; ///< by FaceKind; shared faces counted once

  FaceKind Kind(Index t, int f) const { return this->Faces[4 * t + f]; }
  bool IsLocked(Index t, int f) const { return this->Kind(t, f) != FaceKind::Interior; }
  bool IsLockedPoint(Index v) const { return this->LockedPoints[v] != 0; }
};

/// The locked faces, their edges and nodes, by node ids: lock tests that stay
/// right through local edits (tet slots change; the locked faces do not, but
/// for the planar boundary patches that a flip may retriangulate when asked:
/// ReconnectionOptions::PlanarBoundary; their nodes stay locked, and their new
/// edges, not in Edges, have open rings, which no split or collapse takes).
/// Nodes added later are locked only by LockPoint (a planar boundary split's).
class LockedFaceSet
{
public:
  LockedFaceSet(const TetMesh& mesh, const MeshLocks& locks);
  /// Node v (made on the boundary) stays where it is.
  void LockPoint(Index v)
  {
    this->Points.resize(std::max<std::size_t>(this->Points.size(), v + 1), 0);
    this->Points[v] = 1;
  }
  bool IsLockedPoint(Index v) const { return v < Index(this->Points.size()) && this->Points[v]; }
  bool IsLockedFace(const FaceKeyType& key) const
  {
    return std::binary_search(this->Faces.begin(), this->Faces.end(), key);
  }
  /// An edge of a locked face.
  bool IsLockedEdge(const EdgeKeyType& key) const
  {
    return this->IsLockedPoint(key[0]) && this->IsLockedPoint(key[1]) &&
      std::binary_search(this->Edges.begin(), this->Edges.end(), key);
  }

private:
  std::vector<char> Points;
  std::vector<FaceKeyType> Faces; ///< sorted
  std::vector<EdgeKeyType> Edges; ///< sorted
};

/// The boundary faces a flip of a planar patch may retriangulate
/// (ReconnectionOptions::PlanarBoundary): all but those of non-tet cells
/// (`nonTetFaces` is held by reference).
std::function<bool(const FaceKeyType&)> FreeBoundaryFaces(const FaceSet& nonTetFaces);

/// `regions` (one value per tet slot) may be empty: no interfaces. `nonTetFaces`
/// holds the triangle faces of the mesh's non-tet cells (FaceKey form).
MeshLocks ComputeLocks(
  const TetMesh& mesh, const std::vector<std::int64_t>& regions, const FaceSet& nonTetFaces);
} // namespace localremesh
