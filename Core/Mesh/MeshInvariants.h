// The promises every stage keeps (docs/design.md, "Rules every stage keeps"),
// checked between a stage's input and output: conforming, no tet inverted
// that was not inverted before, volume kept, the locked surface (boundary,
// interfaces, faces next to non-tet cells) identical, unchanged nodes
// bit-identical. Tests of every stage use it, and so does the Check Mesh
// Invariants filter.
#pragma once

#include "Mesh/MeshLocks.h"
#include "Mesh/TetMesh.h"

#include <string>
#include <vector>

namespace localremesh
{
/// Relative difference allowed between the volumes before and after.
constexpr double kDefaultVolumeTolerance = 1e-12;

/// A mesh as a stage sees it: tets (adjacency built), region per tet slot
/// (may be empty) and the triangles of its non-tet cells.
struct MeshWithLocks
{
  const TetMesh* Mesh = nullptr;
  std::vector<std::int64_t> Regions;
  FaceSet NonTetFaces;
};

struct InvariantReport
{
  std::vector<std::string> Violations; ///< empty when every invariant holds
  Index PointsKept = 0, PointsMoved = 0, PointsCreated = 0, PointsDeleted = 0;
  Index InvertedBefore = 0, InvertedAfter = 0;
  double VolumeBefore = 0, VolumeAfter = 0;
  bool Passed() const { return this->Violations.empty(); }
};

/// What a stage may change.
struct InvariantRules
{
  /// A kept node whose coordinates changed counts as moved, a violation unless this.
  bool AllowMoved = false;
  double VolumeTolerance = kDefaultVolumeTolerance;
  /// Planar boundary patches may be triangulated otherwise
  /// (DegenerateRemovalOptions::FlipPlanarBoundary; CompareLockedSurfaces).
  bool PlanarPatchesMayChange = false;
};

/// `originalPoint[i]` is the input node that output node i is (kNoIndex for a
/// new node); empty means output node i is input node i.
InvariantReport CheckInvariants(const MeshWithLocks& before, const MeshWithLocks& after,
  const std::vector<Index>& originalPoint, const InvariantRules& rules);
} // namespace localremesh
