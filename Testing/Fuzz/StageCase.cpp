#include "StageCase.h"

#include "TestMeshes.h"

#include "Mesh/TetMesh.h"
#include "Quality/Predicates.h"
#include "Reconnect/Reconnection.h"
#include "Remesh/LocalRemesh.h"
#include "Repair/DegenerateRemoval.h"
#include "Repair/StarKernel.h"
#include "Size/TargetSize.h"

#include <numeric>

namespace localremesh::fuzz
{
namespace
{
/// Reads the bytes in turn; past the end, zeros.
class Bytes
{
public:
  Bytes(const std::uint8_t* data, std::size_t size)
    : Data(data)
    , Size(size)
  {
  }
  std::uint8_t Next() { return this->At < this->Size ? this->Data[this->At++] : 0; }
  double Unit() { return this->Next() / 255.0; } ///< in [0, 1]
  bool Left() const { return this->At < this->Size; }

private:
  const std::uint8_t* Data;
  std::size_t Size, At = 0;
};

/// Node v's star has a kernel (a point where every tet of it is positive).
bool HasKernel(const TetMesh& mesh, Index v)
{
  StarCorners star;
  star.Gather(mesh, fixtures::StarTetsOf(mesh, v), v);
  Vec3 x;
  const double reach = star.Reach(mesh.Point(v));
  return DeepestKernelPoint(star, mesh.Point(v), reach, x) > 1e-6 * reach;
}
} // namespace

std::vector<std::string> RunStageCase(const std::uint8_t* data, std::size_t size)
{
  Bytes in(data, size);
  const int n = 2 + in.Next() % 2; // 2-3 cells a side: 48-162 tets
  const int stage = in.Next() % 4;
  const double squash = 1.0 + in.Next() % 5; // z' = z / squash
  const std::uint8_t flags = in.Next();
  const bool tangled = flags & 1; // keep moves that invert tets
  const TetMesh cube = fixtures::KuhnCube(n);
  std::vector<Vec3> points = cube.GetPoints();
  const std::vector<Tet> tets = fixtures::TetsOf(cube);
  // interior nodes moved by up to half a cell, or toward the centroid of the
  // face opposite them in one of their tets (flat tets of every type), or, in
  // tangled cases, through it (an interior face, or next to the boundary a
  // locked one: inverted tets to untangle)
  for (Index v = 0; v < cube.NumberOfPoints() && in.Left(); ++v)
  {
    if (fixtures::OnUnitCubeBoundary(points[v]))
    {
      continue;
    }
    const Vec3 old = points[v];
    const std::uint8_t how = in.Next();
    if (how % 3 == 0)
    {
      points[v] = { old[0] + (in.Unit() - 0.5) / n, old[1] + (in.Unit() - 0.5) / n, old[2] + (in.Unit() - 0.5) / n };
    }
    else if (how % 3 == 1)
    {
      const std::vector<Index> star = cube.VertexStar(v);
      const Tet& t = tets[star[in.Next() % star.size()]];
      Vec3 centre = { 0, 0, 0 };
      for (Index w : t)
      {
        centre = centre + (w == v ? 0.0 : 1.0 / 3.0) * points[w];
      }
      const double f = tangled && (how & 0x80) ? 1.0 + 0.6 * in.Unit() : in.Unit();
      points[v] = (1.0 - f) * old + f * centre;
    }
    if (!tangled && !fixtures::StarIsPositive(cube, points, v))
    {
      points[v] = old;
    }
  }
  for (Vec3& p : points)
  {
    p[2] /= squash;
  }
  TetMesh input(points, tets);
  input.BuildAdjacency();
  std::vector<std::int64_t> region;
  if (flags & 2)
  {
    region = fixtures::HalfRegions(input);
  }
  else if (flags & 4)
  {
    for (Index t = 0; t < input.NumberOfSlots(); ++t)
    {
      region.push_back(in.Next() % 3);
    }
  }

  TrackedMesh tracked = fixtures::Tracked(input, region);
  TetMesh& mesh = tracked.Mesh;
  std::vector<std::int64_t>& outRegion = tracked.Regions;
  switch (stage)
  {
    case 0:
      Reconnect(tracked, {});
      break;
    case 1:
      RemoveDegenerateTets(tracked, {});
      break;
    case 2:
    {
      std::vector<double> target = MeshSizes(fixtures::KuhnCube(n));
      RunLocalRemesh(tracked, target, {});
      break;
    }
    default:
      Reconnect(tracked, {});
      RemoveDegenerateTets(tracked, {});
  }
  TetMesh after;
  std::vector<std::string> violations =
    fixtures::CheckEdited(input, region, mesh, outRegion, after).Violations;
  if (stage != 0)
  {
    // the removal untangles every inverted tet with a free node whose star has a kernel
    const LockedFaceSet locked(mesh, ComputeLocks(mesh, outRegion, {}));
    for (Index t = 0; t < mesh.NumberOfSlots(); ++t)
    {
      Vec3 p[4];
      mesh.GetTetPoints(t, p);
      if (mesh.IsAlive(t) && Orient3D(p[0], p[1], p[2], p[3]) <= 0)
      {
        for (Index v : mesh.Nodes(t))
        {
          if (!locked.IsLockedPoint(v) && HasKernel(mesh, v))
          {
            violations.push_back("inverted tet " + std::to_string(t) + " left, its free node " + std::to_string(v) +
              " with a non-empty star kernel");
          }
        }
      }
    }
  }
  const std::string adjacency = mesh.CheckAdjacency();
  if (!adjacency.empty())
  {
    violations.push_back("adjacency: " + adjacency);
  }
  return violations;
}
} // namespace localremesh::fuzz
