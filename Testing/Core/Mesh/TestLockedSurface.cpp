#include "Mesh/LockedSurface.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace localremesh;


TEST(MeshLocks, BoundaryInterfaceAndNonTetFaces)
{
  const int n = 4;
  TetMesh mesh = fixtures::KuhnCube(n);
  const auto regions = fixtures::HalfRegions(mesh);
  // pretend a non-tet cell sits on one boundary face of tet 0
  FaceSet nonTet;
  for (int f = 0; f < 4; ++f)
    if (mesh.Neighbour(0, f) == kNoIndex)
    {
      nonTet.insert(FaceKey(mesh.Nodes(0), f));
      break;
    }
  const MeshLocks locks = ComputeLocks(mesh, regions, nonTet);
  EXPECT_EQ(locks.NumberOfLockedFaces[int(FaceKind::Boundary)], 12 * n * n - 1);
  EXPECT_EQ(locks.NumberOfLockedFaces[int(FaceKind::NonTetInterface)], 1);
  EXPECT_EQ(locks.NumberOfLockedFaces[int(FaceKind::RegionInterface)], 2 * n * n);
  Index lockedPoints = 0;
  for (Index v = 0; v < mesh.NumberOfPoints(); ++v)
  {
    const Vec3& p = mesh.Point(v);
    const bool onBoundary = p[0] == 0 || p[0] == 1 || p[1] == 0 || p[1] == 1 || p[2] == 0 || p[2] == 1;
    const bool onInterface = p[0] == 0.5;
    EXPECT_EQ(locks.IsLockedPoint(v), onBoundary || onInterface) << v;
    lockedPoints += locks.IsLockedPoint(v);
  }
  EXPECT_GT(lockedPoints, 0);
  // without a region array there is no interface
  EXPECT_EQ(ComputeLocks(mesh, {}, {}).NumberOfLockedFaces[int(FaceKind::RegionInterface)], 0);
}

TEST(LockedSurface, HoldsEveryLockedFaceWithItsRegions)
{
  const int n = 4;
  TetMesh mesh = fixtures::KuhnCube(n);
  const auto regions = fixtures::HalfRegions(mesh);
  const MeshLocks locks = ComputeLocks(mesh, regions, {});
  LockedSurface surface;
  BuildLockedSurface(mesh, locks, regions, surface);
  EXPECT_EQ(Index(surface.Mesh.n_faces()), 12 * n * n + 2 * n * n);
  EXPECT_GT(surface.SplitFaces, 0); // the interface meets the boundary along non-manifold edges
  Index interface = 0;
  for (auto fh : surface.Mesh.faces())
  {
    const auto pair = surface.Mesh.property(surface.Regions, fh);
    if (surface.Mesh.property(surface.Kind, fh) == FaceKind::RegionInterface)
    {
      ++interface;
      EXPECT_EQ(pair[0], 0);
      EXPECT_EQ(pair[1], 1);
    }
    else
    {
      EXPECT_EQ(pair[1], LockedSurface::kOutside);
    }
  }
  EXPECT_EQ(interface, 2 * n * n);
  // boundary faces point outwards: the surface encloses the unit volume
  double volume = 0.0;
  for (auto fh : surface.Mesh.faces())
  {
    if (surface.Mesh.property(surface.Kind, fh) != FaceKind::Boundary)
      continue;
    std::vector<OpenMesh::Vec3d> p;
    for (auto vh : surface.Mesh.fv_range(fh))
      p.push_back(surface.Mesh.point(vh));
    volume += OpenMesh::dot(p[0], OpenMesh::cross(p[1], p[2])) / 6.0;
  }
  EXPECT_NEAR(volume, 1.0, 1e-12);
}

TEST(LockedSurface, ComparisonSeesEveryChangeAndOnlyThose)
{
  TetMesh mesh = fixtures::KuhnCube(3);
  auto regions = fixtures::HalfRegions(mesh);
  LockedSurface before;
  BuildLockedSurface(mesh, ComputeLocks(mesh, regions, {}), regions, before);

  // renumbering the nodes does not matter
  {
    std::vector<Vec3> points(mesh.GetPoints().rbegin(), mesh.GetPoints().rend());
    const Index np = mesh.NumberOfPoints();
    std::vector<Tet> tets;
    for (Index t = 0; t < mesh.NumberOfSlots(); ++t)
    {
      Tet nodes = mesh.Nodes(t);
      for (auto& v : nodes)
        v = np - 1 - v;
      tets.push_back(nodes);
    }
    TetMesh renumbered(points, tets);
    ASSERT_EQ(renumbered.BuildAdjacency(), "");
    LockedSurface after;
    BuildLockedSurface(renumbered, ComputeLocks(renumbered, regions, {}), regions, after);
    EXPECT_EQ(CompareLockedSurfaces(before, after), "");
  }
  // one boundary coordinate off by one ulp is a difference
  {
    std::vector<Vec3> points = mesh.GetPoints();
    points[0][0] = std::nextafter(points[0][0], 1.0);
    std::vector<Tet> tets;
    for (Index t = 0; t < mesh.NumberOfSlots(); ++t)
      tets.push_back(mesh.Nodes(t));
    TetMesh moved(points, tets);
    ASSERT_EQ(moved.BuildAdjacency(), "");
    LockedSurface after;
    BuildLockedSurface(moved, ComputeLocks(moved, regions, {}), regions, after);
    EXPECT_NE(CompareLockedSurfaces(before, after), "");
  }
  // so is a change of region on one side of the interface
  {
    Index t = 0;
    while (regions[t] != 1)
      ++t;
    auto changed = regions;
    changed[t] = 2;
    LockedSurface after;
    BuildLockedSurface(mesh, ComputeLocks(mesh, changed, {}), changed, after);
    EXPECT_NE(CompareLockedSurfaces(before, after), "");
  }
}
