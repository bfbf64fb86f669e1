// A moving-boundary loop through LocalRemesh's C++ library alone
// (find_package(LocalRemesh), LocalRemesh::Core): a box of tets with a cubic
// hole, the "structure", whose surface moves back and forth along x. Every
// step the solver's part gives the displacement of the boundary (the
// structure's surface moves, the outer box stays), Pseudo-Elastic Deform moves
// the rest of the mesh and Local Remesh repairs it, as the ParaView loop does.
// Each step is checked: no inverted tet, the outer boundary unchanged, the
// structure's surface where the motion put it. Exit status 1 when a check fails.
#include "Api/Stages.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <map>
#include <set>

namespace api = localremesh::api;
using localremesh::Vec3; // std::array<double, 3>, with its operators in localremesh
using localremesh::operator-;
using Tet = std::array<std::int64_t, 4>;

static double Volume(const api::ArrayMesh& mesh, const Tet& t)
{
  const Vec3 &a = mesh.Points[t[0]], &b = mesh.Points[t[1]], &c = mesh.Points[t[2]], &d = mesh.Points[t[3]];
  return localremesh::Dot(localremesh::Cross(b - a, c - a), d - a) / 6;
}

// The box [-1, 1]^3 as n^3 cubes, each cut into Kuhn's 6 tets around its
// diagonal, without the hole^3 cubes at the centre (the structure).
static api::ArrayMesh BoxWithHole(int n, int hole)
{
  api::ArrayMesh mesh;
  auto node = [n](int i, int j, int k) { return std::int64_t(i + (n + 1) * (j + (n + 1) * k)); };
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i)
        mesh.Points.push_back({ -1 + 2.0 * i / n, -1 + 2.0 * j / n, -1 + 2.0 * k / n });
  const int axes[6][3] = { { 0, 1, 2 }, { 0, 2, 1 }, { 1, 0, 2 }, { 1, 2, 0 }, { 2, 0, 1 }, { 2, 1, 0 } };
  auto inHole = [&](int c) { return c >= (n - hole) / 2 && c < (n - hole) / 2 + hole; };
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
      {
        if (inHole(i) && inHole(j) && inHole(k))
          continue;
        for (const auto& order : axes)
        { // the path from corner (0,0,0) to (1,1,1) along the three axes in this order
          int corner[3] = { 0, 0, 0 };
          Tet tet{ node(i, j, k), 0, 0, 0 };
          for (int a = 0; a < 3; ++a)
          {
            corner[order[a]] = 1;
            tet[a + 1] = node(i + corner[0], j + corner[1], k + corner[2]);
          }
          if (Volume(mesh, tet) < 0)
            std::swap(tet[2], tet[3]);
          mesh.Tets.push_back(tet);
        }
      }
  return mesh;
}

// The nodes on a face that only one tet has.
static std::vector<std::int64_t> BoundaryNodes(const api::ArrayMesh& mesh)
{
  std::map<std::array<std::int64_t, 3>, int> faces;
  for (const Tet& t : mesh.Tets)
    for (int f = 0; f < 4; ++f)
    {
      std::array<std::int64_t, 3> face{ t[(f + 1) % 4], t[(f + 2) % 4], t[(f + 3) % 4] };
      std::sort(face.begin(), face.end());
      ++faces[face];
    }
  std::set<std::int64_t> nodes;
  for (const auto& [face, tets] : faces)
    if (tets == 1)
      nodes.insert(face.begin(), face.end());
  return { nodes.begin(), nodes.end() };
}

static double MaxNorm(const Vec3& p)
{
  return std::max({ std::abs(p[0]), std::abs(p[1]), std::abs(p[2]) });
}

int main()
{
  const int cells = 10, hole = 2;          // cubes of 0.2; the structure is [-0.2, 0.2]^3
  const double halfWidth = double(hole) / cells;
  const double amplitude = 0.3;            // the structure's travel along x: +-1.5 cubes
  const int stepsPerPeriod = 10, periods = 2;
  const double pi = std::acos(-1.0);
  auto position = [&](int step) { return amplitude * std::sin(2 * pi * step / stepsPerPeriod); };

  api::ArrayMesh mesh = BoxWithHole(cells, hole);
  auto outerBoundary = [](const api::ArrayMesh& m) {
    std::vector<Vec3> points;
    for (std::int64_t v : BoundaryNodes(m))
      if (MaxNorm(m.Points[v]) == 1.0)
        points.push_back(m.Points[v]);
    std::sort(points.begin(), points.end());
    return points;
  };
  const std::vector<Vec3> outerAtStart = outerBoundary(mesh);
  std::printf("start: %zu nodes, %zu tets, %zu on the outer boundary\n", mesh.Points.size(),
    mesh.Tets.size(), outerAtStart.size());

  bool passed = true;
  try
  {
    for (int step = 1; step <= stepsPerPeriod * periods; ++step)
    {
      const auto start = std::chrono::steady_clock::now();
      // The solver's part: this step's motion of the boundary nodes (the
      // structure's surface by dx, the outer box not at all). The other
      // nodes' values are not read: Pseudo-Elastic Deform solves for them.
      const double dx = position(step) - position(step - 1);
      api::DataArray displacement{ "Displacement", 3, false, std::vector<double>(3 * mesh.Points.size(), 0.0) };
      for (std::int64_t v : BoundaryNodes(mesh))
        if (MaxNorm(mesh.Points[v]) < 1.0)
          displacement.Values[3 * v] = dx;
      mesh.SetPointArray(std::move(displacement));

      api::ArrayMesh moved = api::PseudoElasticDeform(mesh);
      // Local Remesh writes the point array TargetSize and, carried with the
      // mesh into the next step, reads it again (the first step's size is the
      // mesh's own): the mesh keeps the size it started with.
      mesh = api::LocalRemesh(moved);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

      // The checks.
      std::size_t inverted = 0;
      for (const Tet& t : mesh.Tets)
        inverted += Volume(mesh, t) <= 0;
      std::size_t offSurface = 0;
      for (std::int64_t v : BoundaryNodes(mesh))
      {
        const Vec3& p = mesh.Points[v];
        if (MaxNorm(p) < 1.0 && std::abs(MaxNorm(p - Vec3{ position(step), 0, 0 }) - halfWidth) > 1e-9)
          ++offSurface;
      }
      const bool outerKept = outerBoundary(mesh) == outerAtStart;
      double minDihedral = -1;
      if (const api::SummaryEntry* entry = mesh.FindSummary("MinDihedralAngle"))
        for (std::size_t c = 0; c < entry->Components.size(); ++c)
          if (entry->Components[c] == "After")
            minDihedral = entry->Values[c];
      const bool ok = inverted == 0 && offSurface == 0 && outerKept && mesh.FindPointArray("TargetSize");
      std::printf("step %2d: structure at x = %+.3f, %zu tets, min dihedral %.2f deg, %.3f s%s\n", step,
        position(step), mesh.Tets.size(), minDihedral, seconds, ok ? "" : "  FAILED");
      if (!ok)
        std::printf("  inverted tets %zu, structure nodes off its surface %zu, outer boundary %s\n", inverted,
          offSurface, outerKept ? "kept" : "CHANGED");
      passed = passed && ok;
    }
  }
  catch (const std::exception& e) // api::InputError: the filters' words for bad input
  {
    std::printf("cpp_loop: error: %s\n", e.what());
    return 1;
  }
  std::printf(passed ? "cpp_loop: all checks passed\n" : "cpp_loop: a check FAILED\n");
  return passed ? 0 : 1;
}
