// The locked faces (boundary, region interfaces, faces next to non-tet cells)
// as an OpenMesh triangle mesh carrying the region pair of each face. The
// invariant checker (MeshInvariants) compares it before and after a stage; the
// stages themselves read their locks from MeshLocks.
#pragma once

#include "Mesh/MeshLocks.h"

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

namespace localremesh
{
struct LockedSurfaceTraits : public OpenMesh::DefaultTraits
{
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
};
using SurfaceMesh = OpenMesh::TriMesh_ArrayKernelT<LockedSurfaceTraits>;

struct LockedSurface
{
  SurfaceMesh Mesh;
  OpenMesh::VPropHandleT<Index> PointId;  ///< node of the tet mesh
  /// Region on the inside (the tet the face is oriented out of) and on the
  /// other side; the outside is kOutside for boundary and non-tet faces.
  OpenMesh::FPropHandleT<std::array<std::int64_t, 2>> Regions;
  OpenMesh::FPropHandleT<FaceKind> Kind;
  /// Faces OpenMesh could not attach manifoldly (edges of three or more locked
  /// faces, where interfaces meet the boundary) got their own copy of their
  /// vertices; this counts those faces.
  Index SplitFaces = 0;

  static constexpr std::int64_t kOutside = INT64_MIN;
};

/// Builds the surface. Interface faces appear once, oriented out of the tet
/// of smaller region value.
void BuildLockedSurface(const TetMesh& mesh, const MeshLocks& locks,
  const std::vector<std::int64_t>& regions, LockedSurface& surface);

/// Empty when both surfaces have the same faces, with bit-identical corner
/// coordinates, the same orientation, kind and region pair; otherwise a
/// description of the first difference. Independent of node numbering.
/// `planarPatchesMayChange` (ReconnectionOptions::PlanarBoundary): boundary
/// faces may differ where those of each side lie exactly in one plane, with
/// the region and the orientation of the plane's, and the faces that differ
/// have the same outline (directed edges, bit for bit) on both sides: the
/// same part of the plane, triangulated otherwise.
std::string CompareLockedSurfaces(const LockedSurface& a, const LockedSurface& b, bool planarPatchesMayChange = false);
} // namespace localremesh
