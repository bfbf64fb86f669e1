#include "Base/TetTopology.h"
#include "Mesh/LockedSurface.h"
#include "Quality/Predicates.h"

#include <OpenMesh/Core/System/omstream.hh>

#include <algorithm>
#include <tuple>
#include <unordered_map>

namespace localremesh
{
void BuildLockedSurface(const TetMesh& mesh, const MeshLocks& locks,
  const std::vector<std::int64_t>& regions, LockedSurface& surface)
{
  SurfaceMesh& m = surface.Mesh;
  m.clear();
  m.add_property(surface.PointId);
  m.add_property(surface.Regions);
  m.add_property(surface.Kind);
  surface.SplitFaces = 0;

  std::unordered_map<Index, SurfaceMesh::VertexHandle> vertexOf;
  auto addVertex = [&](Index v) {
    const Vec3& p = mesh.Point(v);
    const auto vh = m.add_vertex(SurfaceMesh::Point(p[0], p[1], p[2]));
    m.property(surface.PointId, vh) = v;
    return vh;
  };
  for (Index t = 0; t < mesh.NumberOfSlots(); ++t)
  {
    if (!mesh.IsAlive(t))
    {
      continue;
    }
    for (int f = 0; f < 4; ++f)
    {
      const FaceKind kind = locks.Kind(t, f);
      if (kind == FaceKind::Interior)
      {
        continue;
      }
      const Index n = mesh.Neighbour(t, f);
      std::array<std::int64_t, 2> pair = { regions.empty() ? 0 : regions[t],
        LockedSurface::kOutside };
      if (n != kNoIndex)
      {
        pair[1] = regions[n];
        if (pair[0] > pair[1])
        {
          continue; // the other side adds it
        }
      }
      const Tet& nodes = mesh.Nodes(t);
      std::array<Index, 3> corners;
      std::vector<SurfaceMesh::VertexHandle> handles;
      for (int k = 0; k < 3; ++k)
      {
        corners[k] = nodes[kTetFaces[f][k]];
        auto it = vertexOf.find(corners[k]);
        if (it == vertexOf.end())
        {
          it = vertexOf.emplace(corners[k], addVertex(corners[k])).first;
        }
        handles.push_back(it->second);
      }
      // OpenMesh reports a non-manifold face on its error stream; we handle it.
      omerr().disable();
      auto fh = m.add_face(handles);
      omerr().enable();
      if (!fh.is_valid())
      {
        // non-manifold here: give the face vertices of its own
        handles = { addVertex(corners[0]), addVertex(corners[1]), addVertex(corners[2]) };
        fh = m.add_face(handles);
        ++surface.SplitFaces;
      }
      m.property(surface.Regions, fh) = pair;
      m.property(surface.Kind, fh) = kind;
    }
  }
}

namespace
{
using FaceRecord = std::tuple<std::array<double, 9>, std::int64_t, std::int64_t, int>;

std::vector<FaceRecord> CanonicalFaces(const LockedSurface& s)
{
  std::vector<FaceRecord> records;
  const SurfaceMesh& m = s.Mesh;
  for (auto fh : m.faces())
  {
    std::array<SurfaceMesh::Point, 3> p;
    int k = 0;
    for (auto vh : m.fv_range(fh))
    {
      p[k++] = m.point(vh);
    }
    // rotate (keeping orientation) so the lexicographically smallest corner leads
    const auto less = [](const SurfaceMesh::Point& x, const SurfaceMesh::Point& y) {
      return std::lexicographical_compare(x.data(), x.data() + 3, y.data(), y.data() + 3);
    };
    const int first = static_cast<int>(std::min_element(p.begin(), p.end(), less) - p.begin());
    std::array<double, 9> coords;
    for (int i = 0; i < 3; ++i)
    {
      for (int c = 0; c < 3; ++c)
      {
        coords[3 * i + c] = p[(first + i) % 3][c];
      }
    }
    const auto& regions = m.property(s.Regions, fh);
    records.emplace_back(
      coords, regions[0], regions[1], static_cast<int>(m.property(s.Kind, fh)));
  }
  std::sort(records.begin(), records.end());
  return records;
}
using Corner = Vec3;

Corner CornerOf(const FaceRecord& f, int k)
{
  const auto& c = std::get<0>(f);
  return { c[3 * k], c[3 * k + 1], c[3 * k + 2] };
}

/// The faces of `faces` in the plane of face `first` (exactly, with its region
/// pair, and facing the same way), taken out of `faces`.
std::vector<FaceRecord> TakePlane(std::vector<FaceRecord>& faces, const FaceRecord& first)
{
  const Vec3 p = CornerOf(first, 0), q = CornerOf(first, 1), r = CornerOf(first, 2);
  const Vec3 normal = Cross(q - p, r - p);
  std::vector<FaceRecord> plane;
  auto inPlane = [&](const FaceRecord& f) {
    for (int k = 0; k < 3; ++k)
    {
      if (Orient3D(p, q, r, CornerOf(f, k)) != 0)
      {
        return false;
      }
    }
    const Vec3 a = CornerOf(f, 0);
    return std::get<1>(f) == std::get<1>(first) && std::get<2>(f) == std::get<2>(first) &&
      std::get<3>(f) == std::get<3>(first) && Dot(Cross(CornerOf(f, 1) - a, CornerOf(f, 2) - a), normal) > 0;
  };
  const auto split = std::stable_partition(faces.begin(), faces.end(), [&](const FaceRecord& f) { return !inPlane(f); });
  plane.assign(split, faces.end());
  faces.erase(split, faces.end());
  return plane;
}

/// The directed edges of `faces` whose reverse is not one of them, sorted.
std::vector<std::array<Corner, 2>> Outline(const std::vector<FaceRecord>& faces)
{
  std::vector<std::array<Corner, 2>> edges, outline;
  for (const FaceRecord& f : faces)
  {
    for (int k = 0; k < 3; ++k)
    {
      edges.push_back({ CornerOf(f, k), CornerOf(f, (k + 1) % 3) });
    }
  }
  std::sort(edges.begin(), edges.end());
  for (const auto& e : edges)
  {
    if (!std::binary_search(edges.begin(), edges.end(), std::array<Corner, 2>{ e[1], e[0] }))
    {
      outline.push_back(e);
    }
  }
  return outline;
}

/// Empty when the faces only one side has (`onlyA`, `onlyB`) are planar
/// patches of the boundary retriangulated (CompareLockedSurfaces).
std::string ComparePlanarPatches(std::vector<FaceRecord> onlyA, std::vector<FaceRecord> onlyB)
{
  while (!onlyA.empty() || !onlyB.empty())
  {
    const FaceRecord first = onlyA.empty() ? onlyB.front() : onlyA.front();
    if (std::get<3>(first) != static_cast<int>(FaceKind::Boundary))
    {
      return "a locked face that is not on the boundary changed";
    }
    const std::vector<FaceRecord> planeA = TakePlane(onlyA, first), planeB = TakePlane(onlyB, first);
    if (planeA.empty() || planeB.empty() || Outline(planeA) != Outline(planeB))
    {
      const Corner c = CornerOf(first, 0);
      return "boundary faces at (" + std::to_string(c[0]) + ", " + std::to_string(c[1]) + ", " +
        std::to_string(c[2]) + ") changed, not as a planar patch retriangulated";
    }
  }
  return {};
}

} // namespace

std::string CompareLockedSurfaces(const LockedSurface& a, const LockedSurface& b, bool planarPatchesMayChange)
{
  const auto fa = CanonicalFaces(a);
  const auto fb = CanonicalFaces(b);
  if (planarPatchesMayChange)
  {
    std::vector<FaceRecord> onlyA, onlyB;
    std::set_difference(fa.begin(), fa.end(), fb.begin(), fb.end(), std::back_inserter(onlyA));
    std::set_difference(fb.begin(), fb.end(), fa.begin(), fa.end(), std::back_inserter(onlyB));
    return ComparePlanarPatches(std::move(onlyA), std::move(onlyB));
  }
  if (fa.size() != fb.size())
  {
    return "locked surfaces have " + std::to_string(fa.size()) + " and " +
      std::to_string(fb.size()) + " faces";
  }
  for (std::size_t i = 0; i < fa.size(); ++i)
  {
    if (fa[i] != fb[i])
    {
      const auto& c = std::get<0>(fa[i]);
      return "locked face with first corner (" + std::to_string(c[0]) + ", " +
        std::to_string(c[1]) + ", " + std::to_string(c[2]) + ") differs";
    }
  }
  return {};
}
} // namespace localremesh
