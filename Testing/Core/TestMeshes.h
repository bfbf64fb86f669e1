// Small conforming meshes for the core tests.
#pragma once

#include "Mesh/TetMesh.h"
#include "Mesh/TrackedMesh.h"
#include "Quality/Predicates.h"
#include "Reconnect/Reconnection.h"

#include <algorithm>
#include <functional>
#include <thread>
#include <numeric>

namespace localremesh::fixtures
{
/// The unit cube cut into n^3 cells of 6 tets each (Kuhn's triangulation: every
/// tet follows a monotone path from a cell's low corner to its high corner),
/// positively oriented.
inline TetMesh KuhnCube(int n)
{
  std::vector<Vec3> points;
  auto id = [n](int i, int j, int k) { return Index(i + (n + 1) * (j + (n + 1) * k)); };
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i)
        points.push_back({ double(i) / n, double(j) / n, double(k) / n });
  std::vector<Tet> tets;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
      {
        int axes[3] = { 0, 1, 2 };
        do
        {
          int c[3] = { i, j, k };
          Tet t;
          t[0] = id(c[0], c[1], c[2]);
          for (int s = 0; s < 3; ++s)
          {
            ++c[axes[s]];
            t[s + 1] = id(c[0], c[1], c[2]);
          }
          if (Orient3D(points[t[0]], points[t[1]], points[t[2]], points[t[3]]) < 0)
          {
            std::swap(t[2], t[3]);
          }
          tets.push_back(t);
        } while (std::next_permutation(axes, axes + 3));
      }
  TetMesh mesh(points, tets);
  mesh.BuildAdjacency();
  return mesh;
}

/// KuhnCube(n) without the tets whose centroid lies in [lo, hi]^3: a cube with
/// a cubic hole, whose surface is an inner boundary.
inline TetMesh CubeWithHole(int n, double lo, double hi)
{
  const TetMesh cube = fixtures::KuhnCube(n);
  std::vector<Tet> tets;
  for (Index t = 0; t < cube.NumberOfSlots(); ++t)
  {
    Vec3 c = { 0, 0, 0 };
    for (Index v : cube.Nodes(t))
      c = c + 0.25 * cube.Point(v);
    const bool inside = c[0] > lo && c[0] < hi && c[1] > lo && c[1] < hi && c[2] > lo && c[2] < hi;
    if (!inside)
      tets.push_back(cube.Nodes(t));
  }
  TetMesh mesh(cube.GetPoints(), tets);
  mesh.BuildAdjacency();
  return mesh;
}

/// A point on the boundary of the unit cube (KuhnCube's boundary nodes).
inline bool OnUnitCubeBoundary(const Vec3& p)
{
  return std::any_of(p.begin(), p.end(), [](double x) { return x == 0.0 || x == 1.0; });
}

/// The tets of `cube` at node v are all positive with the nodes at `points`.
inline bool StarIsPositive(const TetMesh& cube, const std::vector<Vec3>& points, Index v)
{
  const std::vector<Index> star = cube.VertexStar(v);
  return std::all_of(star.begin(), star.end(), [&](Index t) {
    const Tet& k = cube.Nodes(t);
    return Orient3D(points[k[0]], points[k[1]], points[k[2]], points[k[3]]) > 0;
  });
}

/// The nodes of the tets around node v.
inline std::vector<Tet> StarTetsOf(const TetMesh& mesh, Index v)
{
  std::vector<Tet> tets;
  for (Index t : mesh.VertexStar(v))
    tets.push_back(mesh.Nodes(t));
  return tets;
}

/// The tets of a mesh without free slots, as a list.
inline std::vector<Tet> TetsOf(const TetMesh& mesh)
{
  std::vector<Tet> tets;
  for (Index t = 0; t < mesh.NumberOfSlots(); ++t)
    tets.push_back(mesh.Nodes(t));
  return tets;
}

/// `mesh` as a stage's input: tracked from here, with `region` (may be empty).
inline TrackedMesh Tracked(TetMesh mesh, std::vector<std::int64_t> region = {})
{
  TrackedMesh tracked;
  tracked.Mesh = std::move(mesh);
  tracked.Regions = std::move(region);
  tracked.StartTracking();
  return tracked;
}

/// Runs body(begin, end) on two threads, each a part of [0, n).
inline void TwoThreads(std::int64_t n, const std::function<void(std::int64_t, std::int64_t)>& body)
{
  std::thread other(body, n / 2, n);
  body(0, n / 2);
  other.join();
}

/// Reconnect on a mesh with loose companions (a test's own), through a tracked
/// mesh; `regions` and `origin` come back updated. (Options' callbacks must
/// not read `mesh`: it is in the tracked mesh meanwhile.)
inline ReconnectionReport ReconnectLoose(TetMesh& mesh, std::vector<std::int64_t>& regions,
  std::vector<Index>& origin, const ReconnectionOptions& options, const StageContext& context = {})
{
  TrackedMesh tracked;
  tracked.Mesh = std::move(mesh);
  tracked.Regions = std::move(regions);
  tracked.Origin = std::move(origin);
  tracked.CoverSlots();
  const ReconnectionReport report = Reconnect(tracked, options, context);
  mesh = std::move(tracked.Mesh);
  regions = std::move(tracked.Regions);
  origin = std::move(tracked.Origin);
  return report;
}
} // namespace localremesh::fixtures

#include <random>

namespace localremesh::fixtures
{
/// KuhnCube(n) with interior nodes jittered (by up to `jitter` cell widths,
/// keeping every tet positive) and then squashed to z' = z / 3: a mesh full of
/// flat tets, like the paper's compressed cube (squash 1: jittered only).
inline TetMesh DeformedKuhnCube(int n, double jitter, unsigned seed, double squash = 3.0)
{
  TetMesh cube = KuhnCube(n);
  std::vector<Vec3> points = cube.GetPoints();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-jitter / n, jitter / n);
  for (Index v = 0; v < cube.NumberOfPoints(); ++v)
  {
    Vec3& p = points[v];
    if (OnUnitCubeBoundary(p))
      continue;
    const Vec3 old = p;
    for (int attempt = 0; attempt < 20; ++attempt)
    {
      p = { old[0] + u(rng), old[1] + u(rng), old[2] + u(rng) };
      if (StarIsPositive(cube, points, v))
        break;
      p = old;
    }
  }
  for (Vec3& p : points)
    p[2] /= squash;
  TetMesh mesh(points, TetsOf(cube));
  mesh.BuildAdjacency();
  return mesh;
}
} // namespace localremesh::fixtures

namespace localremesh::fixtures
{
/// Region 0 for tets with centroid x < 1/2, region 1 beyond: an interface plane.
inline std::vector<std::int64_t> HalfRegions(const TetMesh& mesh)
{
  std::vector<std::int64_t> regions(mesh.NumberOfSlots());
  for (Index t = 0; t < mesh.NumberOfSlots(); ++t)
  {
    double x = 0.0;
    for (Index v : mesh.Nodes(t))
      x += mesh.Point(v)[0] / 4.0;
    regions[t] = x < 0.5 ? 0 : 1;
  }
  return regions;
}
} // namespace localremesh::fixtures

#include "Mesh/MeshInvariants.h"

namespace localremesh::fixtures
{
// The mesh without the nodes no tet uses (what the filter writes), and for each
// of its nodes the node it was.
inline TetMesh Compacted(const TetMesh& mesh, std::vector<Index>& original)
{
  std::vector<Index> renumber(mesh.NumberOfPoints(), kNoIndex);
  std::vector<Vec3> points;
  original.clear();
  for (Index v = 0; v < mesh.NumberOfPoints(); ++v)
  {
    if (mesh.IncidentTet(v) != kNoIndex)
    {
      renumber[v] = static_cast<Index>(points.size());
      points.push_back(mesh.Point(v));
      original.push_back(v);
    }
  }
  std::vector<Tet> tets;
  for (Index t = 0; t < mesh.NumberOfSlots(); ++t)
  {
    if (mesh.IsAlive(t))
    {
      Tet n = mesh.Nodes(t);
      for (Index& v : n)
      {
        v = renumber[v];
      }
      tets.push_back(n);
    }
  }
  TetMesh out(points, tets);
  out.BuildAdjacency();
  return out;
}


/// The invariants between `input` and `mesh`, an edited copy of it (nodes
/// appended, deleted ones unused): `after` gets the mesh as a filter writes it.
/// Kept nodes may move; `planarPatches`: InvariantRules::PlanarPatchesMayChange.
inline InvariantReport CheckEdited(const TetMesh& input, const std::vector<std::int64_t>& inputRegion,
  const TetMesh& mesh, const std::vector<std::int64_t>& region, TetMesh& after, bool planarPatches = false)
{
  std::vector<Index> original;
  after = Compacted(mesh, original);
  for (Index& o : original)
  {
    o = o < input.NumberOfPoints() ? o : kNoIndex;
  }
  std::vector<std::int64_t> outRegion;
  for (Index t = 0; t < mesh.NumberOfSlots() && !region.empty(); ++t)
  {
    if (mesh.IsAlive(t))
    {
      outRegion.push_back(region[t]);
    }
  }
  InvariantRules rules;
  rules.AllowMoved = true;
  rules.PlanarPatchesMayChange = planarPatches;
  return CheckInvariants({ &input, inputRegion, {} }, { &after, outRegion, {} }, original, rules);
}
} // namespace localremesh::fixtures
