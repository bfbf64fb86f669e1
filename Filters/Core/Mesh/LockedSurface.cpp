#include "Base/TetTopology.h"
#include "Mesh/LockedSurface.h"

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
      const Index n = mesh.Neighbor(t, f);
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
} // namespace

std::string CompareLockedSurfaces(const LockedSurface& a, const LockedSurface& b)
{
  const auto fa = CanonicalFaces(a);
  const auto fb = CanonicalFaces(b);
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
