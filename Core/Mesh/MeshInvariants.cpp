#include "Mesh/MeshInvariants.h"

#include "Mesh/LockedSurface.h"
#include "Quality/Predicates.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <set>

namespace localremesh
{
namespace
{
// Signed volume, summed in long double so that a million tets keep 1e-12.
long double TotalVolume(const TetMesh& mesh)
{
  long double total = 0.0L;
  for (Index t = 0; t < mesh.NumberOfSlots(); ++t)
  {
    if (!mesh.IsAlive(t))
    {
      continue;
    }
    const Tet& n = mesh.Nodes(t);
    long double e[3][3];
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k)
        e[i][k] = static_cast<long double>(mesh.Point(n[i + 1])[k]) - mesh.Point(n[0])[k];
    total += (e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) -
               e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
               e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0])) /
      6.0L;
  }
  return total;
}

using Corners = std::array<Vec3, 4>;

// The non-positive tets, by their sorted corner coordinates.
std::set<Corners> InvertedTets(const TetMesh& mesh)
{
  std::set<Corners> inverted;
  for (Index t = 0; t < mesh.NumberOfSlots(); ++t)
  {
    if (!mesh.IsAlive(t))
    {
      continue;
    }
    const Tet& n = mesh.Nodes(t);
    if (Orient3D(mesh.Point(n[0]), mesh.Point(n[1]), mesh.Point(n[2]), mesh.Point(n[3])) <= 0)
    {
      Corners c = { mesh.Point(n[0]), mesh.Point(n[1]), mesh.Point(n[2]), mesh.Point(n[3]) };
      std::sort(c.begin(), c.end());
      inverted.insert(c);
    }
  }
  return inverted;
}
} // namespace

InvariantReport CheckInvariants(const MeshWithLocks& before, const MeshWithLocks& after,
  const std::vector<Index>& originalPoint, const InvariantRules& rules)
{
  InvariantReport report;
  const TetMesh& in = *before.Mesh;
  const TetMesh& out = *after.Mesh;
  const std::string adjacency = out.CheckAdjacency();
  if (!adjacency.empty())
  {
    report.Violations.push_back("output adjacency: " + adjacency);
  }

  const auto invertedIn = InvertedTets(in);
  const auto invertedOut = InvertedTets(out);
  report.InvertedBefore = static_cast<Index>(invertedIn.size());
  report.InvertedAfter = static_cast<Index>(invertedOut.size());
  Index created = 0;
  for (const Corners& c : invertedOut)
  {
    created += invertedIn.count(c) == 0;
  }
  if (created)
  {
    report.Violations.push_back(std::to_string(created) + " inverted or flat tet(s) created");
  }

  const long double vIn = TotalVolume(in), vOut = TotalVolume(out);
  report.VolumeBefore = static_cast<double>(vIn);
  report.VolumeAfter = static_cast<double>(vOut);
  if (std::fabs(static_cast<double>(vOut - vIn)) > rules.VolumeTolerance * std::fabs(static_cast<double>(vIn)))
  {
    report.Violations.push_back("total volume changed from " + std::to_string(report.VolumeBefore) +
      " to " + std::to_string(report.VolumeAfter));
  }

  LockedSurface surfaceIn, surfaceOut;
  BuildLockedSurface(in, ComputeLocks(in, before.Regions, before.NonTetFaces), before.Regions, surfaceIn);
  BuildLockedSurface(out, ComputeLocks(out, after.Regions, after.NonTetFaces), after.Regions, surfaceOut);
  const std::string surface = CompareLockedSurfaces(surfaceIn, surfaceOut, rules.PlanarPatchesMayChange);
  if (!surface.empty())
  {
    report.Violations.push_back("boundary/interface surface changed: " + surface);
  }

  std::vector<char> kept(in.NumberOfPoints(), 0);
  for (Index i = 0; i < out.NumberOfPoints(); ++i)
  {
    const Index o = originalPoint.empty() ? (i < in.NumberOfPoints() ? i : kNoIndex) : originalPoint[i];
    if (o == kNoIndex)
    {
      ++report.PointsCreated;
      continue;
    }
    kept[o] = 1;
    // bit for bit, not within a tolerance
    const bool same = std::equal(in.Point(o).begin(), in.Point(o).end(), out.Point(i).begin(),
      [](double x, double y) { return std::memcmp(&x, &y, sizeof(double)) == 0; });
    (same ? report.PointsKept : report.PointsMoved)++;
  }
  report.PointsDeleted = static_cast<Index>(std::count(kept.begin(), kept.end(), 0));
  if (report.PointsMoved && !rules.AllowMoved)
  {
    report.Violations.push_back(std::to_string(report.PointsMoved) + " node(s) moved");
  }
  return report;
}
} // namespace localremesh
