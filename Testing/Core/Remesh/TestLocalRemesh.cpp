// Local Remesh's size control (Figs. 4 and 5 against a target size) and its
// driver: long edges split, short ones collapsed, never a locked face or node
// touched, no existing node moved, quality not lowered, every invariant kept.
#include "Base/TetTopology.h"
#include "Remesh/LocalRemesh.h"
#include "Size/TargetSize.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <thread>

using namespace localremesh;

namespace
{
// The mesh's tets over other points.
TetMesh WithPoints(const TetMesh& mesh, const std::vector<Vec3>& points)
{
  std::vector<Tet> tets;
  for (Index t = 0; t < mesh.NumberOfSlots(); ++t)
  {
    tets.push_back(mesh.Nodes(t));
  }
  TetMesh moved(points, tets);
  moved.BuildAdjacency();
  return moved;
}

// The cube with every node scaled along z (a uniform stretch or squash).
TetMesh Scaled(const TetMesh& cube, double z)
{
  std::vector<Vec3> points = cube.GetPoints();
  for (Vec3& p : points)
  {
    p[2] *= z;
  }
  return WithPoints(cube, points);
}

// The cube with interior nodes of even (i, j, k) moved 80% of the way to
// their +x neighbour: short edges in a mesh otherwise of its own size.
TetMesh Pinched(const TetMesh& cube, int n)
{
  std::vector<Vec3> points = cube.GetPoints();
  for (int k = 2; k < n; k += 2)
    for (int j = 2; j < n; j += 2)
      for (int i = 2; i < n; i += 2)
        points[i + (n + 1) * (j + (n + 1) * k)][0] += 0.8 / n;
  return WithPoints(cube, points);
}

double MinimumQuality(const TetMesh& mesh)
{
  double q = 2.0;
  for (Index t = 0; t < mesh.NumberOfSlots(); ++t)
  {
    if (mesh.IsAlive(t))
    {
      Vec3 p[4];
      mesh.GetTetPoints(t, p);
      q = std::min(q, TetObjective(Objective::EAS, p[0], p[1], p[2], p[3]));
    }
  }
  return q;
}

const double kSplit = SizeOptions().SplitAbove, kCollapse = SizeOptions().CollapseBelow;

// Edges of the live tets out of the band [collapse, split] x target.
std::pair<int, int> OutOfBand(const TetMesh& mesh, const std::vector<double>& size, double split, double collapse)
{
  std::vector<EdgeKeyType> longEdges, shortEdges;
  for (Index t = 0; t < mesh.NumberOfSlots(); ++t)
  {
    for (int e = 0; e < 6 && mesh.IsAlive(t); ++e)
    {
      const EdgeKeyType k = EdgeKey(mesh.Nodes(t), e);
      const double ratio = Norm(mesh.Point(k[0]) - mesh.Point(k[1])) / EdgeTarget(size, k[0], k[1]);
      if (ratio > split)
        longEdges.push_back(k);
      if (ratio < collapse)
        shortEdges.push_back(k);
    }
  }
  SortUnique(longEdges);
  SortUnique(shortEdges);
  return { int(longEdges.size()), int(shortEdges.size()) };
}

struct Sized
{
  TetMesh Mesh;
  SizeReport Report;
  InvariantReport Invariants;
  TetMesh After;
  std::vector<double> Size;
  std::vector<PointEvent> Events;
  std::vector<Index> Deleted;
  std::vector<std::uint8_t> Repair;
};

Sized Adapt(const TetMesh& input, std::vector<double> size, std::vector<std::int64_t> region = {},
  SizeOptions options = {}, const StageContext& context = {})
{
  Sized r;
  TrackedMesh mesh = fixtures::Tracked(input, region);
  const LockedFaceSet locked(mesh.Mesh, ComputeLocks(mesh.Mesh, region, {}));
  r.Report = AdaptSize(mesh, locked, size, options, context);
  EXPECT_EQ(mesh.Mesh.CheckAdjacency(), "");
  r.Invariants = fixtures::CheckEdited(input, region, mesh.Mesh, mesh.Regions, r.After);
  r.Mesh = std::move(mesh.Mesh);
  r.Events = std::move(mesh.Events);
  r.Deleted = std::move(mesh.Deleted);
  r.Repair = std::move(mesh.Kind);
  r.Size = std::move(size);
  return r;
}
} // namespace

TEST(TargetSize, AnEdgeLengthOfTheMeshAtEachNode)
{
  const TetMesh cube = fixtures::KuhnCube(4);
  const std::vector<double> size = MeshSizes(cube);
  ASSERT_EQ(Index(size.size()), cube.NumberOfPoints());
  for (double h : size)
  {
    // Kuhn edges are 1, sqrt 2 or sqrt 3 cell widths long
    EXPECT_GE(h, 0.25 - 1e-12);
    EXPECT_LE(h, 0.25 * std::sqrt(3.0) + 1e-12);
  }
  // a shear keeps every tet's volume and lengthens the mean edge: the size
  // lies between the two
  std::vector<Vec3> points = cube.GetPoints();
  for (Vec3& p : points)
  {
    p[2] += 1.5 * p[1];
  }
  const std::vector<double> sheared = MeshSizes(WithPoints(cube, points));
  const double mean = std::accumulate(size.begin(), size.end(), 0.0) / size.size();
  const double meanSheared = std::accumulate(sheared.begin(), sheared.end(), 0.0) / size.size();
  EXPECT_GT(meanSheared, mean);
  EXPECT_LT(meanSheared, 1.2 * mean);
  // a new node's target is its edge's, interpolated
  std::vector<double> grown = size;
  ReplayEvents(grown, cube.NumberOfPoints() + 1, { { cube.NumberOfPoints(), PointSource::OnEdge(0, 1, 0.5) } });
  EXPECT_DOUBLE_EQ(grown.back(), 0.5 * (size[0] + size[1]));
}

TEST(EdgeSizing, StretchedMeshGetsItsLongEdgesSplit)
{
  const TetMesh cube = fixtures::KuhnCube(4);
  const std::vector<double> target = MeshSizes(cube); // what the mesh was made for
  const TetMesh stretched = Scaled(cube, 3.0);
  const auto before = OutOfBand(stretched, target, kSplit, kCollapse);
  ASSERT_GT(before.first, 20);
  const Sized r = Adapt(stretched, target);
  EXPECT_TRUE(r.Invariants.Passed()) << r.Invariants.Violations.front();
  EXPECT_GT(r.Report.Splits, 0);
  EXPECT_EQ(r.Invariants.PointsMoved, 0);
  // (a few new nodes may end close to each other, and one of them go again)
  EXPECT_EQ(r.Invariants.PointsCreated - r.Invariants.PointsDeleted, r.Report.Splits - r.Report.Collapses);
  EXPECT_LT(OutOfBand(r.Mesh, r.Size, kSplit, kCollapse).first, before.first);
  EXPECT_GE(MinimumQuality(r.Mesh), MinimumQuality(stretched));
  // every split is recorded: a new node at the midpoint of its edge
  ASSERT_EQ(std::int64_t(r.Events.size()), r.Report.Splits);
  for (const PointEvent& e : r.Events)
  {
    ASSERT_EQ(e.Source.Size, 2);
    const Vec3 mid = 0.5 * (r.Mesh.Point(e.Source.Nodes[0]) + r.Mesh.Point(e.Source.Nodes[1]));
    EXPECT_EQ(Norm(r.Mesh.Point(e.Node) - mid), 0.0);
  }
  int split = 0;
  for (Index t = 0; t < r.Mesh.NumberOfSlots(); ++t)
  {
    const std::uint8_t made = r.Mesh.IsAlive(t) ? r.Repair[t] : 0;
    EXPECT_TRUE(made == 0 || made == std::uint8_t(EditKind::SplitLong) ||
      made == std::uint8_t(EditKind::CollapseShort));
    split += made == std::uint8_t(EditKind::SplitLong);
  }
  EXPECT_GT(split, 0);
}

TEST(EdgeSizing, PlacedNewNodesLeaveTheExistingOnesAndTheMinimum)
{
  // jittered and stretched: splits at the midpoint that lower the minimum
  const TetMesh cube = fixtures::DeformedKuhnCube(4, 0.3, 1);
  const std::vector<double> target = MeshSizes(cube);
  const TetMesh stretched = Scaled(cube, 3.0);
  SizeOptions options;
  options.PlaceNewNodes = true;
  const Sized r = Adapt(stretched, target, {}, options);
  EXPECT_TRUE(r.Invariants.Passed()) << r.Invariants.Violations.front();
  EXPECT_EQ(r.Invariants.PointsMoved, 0);
  EXPECT_GE(MinimumQuality(r.Mesh), MinimumQuality(stretched));
  // a placed node takes its point data from the tet that held it (PointSource
  // InTet), a midpoint from its edge's ends
  const auto placed = std::count_if(r.Events.begin(), r.Events.end(), [](const PointEvent& e) { return e.Source.Size == 4; });
  EXPECT_GT(placed, 0);
  const Sized midpoints = Adapt(stretched, target);
  EXPECT_TRUE(std::all_of(midpoints.Events.begin(), midpoints.Events.end(),
    [](const PointEvent& e) { return e.Source.Size == 2; }));
}

TEST(EdgeSizing, PinchedMeshGetsItsShortEdgesCollapsedWithoutMovingANode)
{
  const TetMesh cube = fixtures::KuhnCube(6);
  const std::vector<double> target = MeshSizes(cube);
  const TetMesh squashed = Pinched(cube, 6);
  const auto before = OutOfBand(squashed, target, kSplit, kCollapse);
  ASSERT_GT(before.second, 5);
  const Sized r = Adapt(squashed, target);
  EXPECT_TRUE(r.Invariants.Passed()) << r.Invariants.Violations.front();
  EXPECT_GT(r.Report.Collapses, 0);
  EXPECT_EQ(r.Invariants.PointsMoved, 0);
  EXPECT_EQ(r.Invariants.PointsDeleted - r.Invariants.PointsCreated, r.Report.Collapses - r.Report.Splits);
  EXPECT_GE(MinimumQuality(r.Mesh), MinimumQuality(squashed));
  EXPECT_LT(OutOfBand(r.Mesh, r.Size, kSplit, kCollapse).second, before.second);
  // a collapse keeps its surviving node where it was: the input's nodes are
  // either where they were (bit for bit: PointsMoved) or gone
  EXPECT_EQ(r.Invariants.PointsKept + r.Invariants.PointsDeleted, squashed.NumberOfPoints());
}

TEST(EdgeSizing, TheSameChangesOnOneThreadOrTwo)
{
  // the edges of a batch are tried in parallel and their changes made in
  // order: the result does not depend on the threads
  const TetMesh cube = fixtures::KuhnCube(6);
  const std::vector<double> target = MeshSizes(cube);
  StageContext twoThreads;
  twoThreads.ParallelFor = fixtures::TwoThreads;
  for (const TetMesh& deformed : { Pinched(cube, 6), Scaled(cube, 2.5), fixtures::DeformedKuhnCube(6, 0.3, 7) })
  {
    const Sized one = Adapt(deformed, target);
    const Sized two = Adapt(deformed, target, {}, {}, twoThreads);
    EXPECT_GT(one.Report.Splits + one.Report.Collapses, 0);
    EXPECT_EQ(one.Report.Splits, two.Report.Splits);
    EXPECT_EQ(one.Report.Collapses, two.Report.Collapses);
    ASSERT_EQ(one.Mesh.NumberOfSlots(), two.Mesh.NumberOfSlots());
    for (Index t = 0; t < one.Mesh.NumberOfSlots(); ++t)
    {
      ASSERT_EQ(one.Mesh.IsAlive(t), two.Mesh.IsAlive(t));
      EXPECT_EQ(one.Mesh.Nodes(t), two.Mesh.Nodes(t));
    }
    EXPECT_EQ(one.Mesh.GetPoints(), two.Mesh.GetPoints());
    EXPECT_TRUE(two.Invariants.Passed());
  }
}

TEST(EdgeSizing, AUniformSquashIsLeftAsItIs)
{
  // every collapse there would lower the minimum quality: none is made
  const TetMesh cube = fixtures::KuhnCube(6);
  const TetMesh squashed = Scaled(cube, 0.2);
  const Sized r = Adapt(squashed, MeshSizes(cube));
  EXPECT_EQ(r.Report.Collapses, 0);
  EXPECT_GT(r.Report.ShortLeft, 20);
  EXPECT_TRUE(r.Invariants.Passed());
}

TEST(EdgeSizing, NothingToDoInAMeshOfItsOwnSize)
{
  const TetMesh cube = fixtures::KuhnCube(4);
  const Sized r = Adapt(cube, MeshSizes(cube));
  EXPECT_EQ(r.Report.Splits + r.Report.Collapses, 0);
  EXPECT_TRUE(r.Invariants.Passed());
}

TEST(EdgeSizing, InterfacesAndTheirNodesStay)
{
  const TetMesh cube = fixtures::KuhnCube(6);
  const std::vector<double> target = MeshSizes(cube);
  for (const TetMesh& deformed : { Scaled(cube, 3.0), Pinched(cube, 6) })
  {
    const Sized r = Adapt(deformed, target, fixtures::HalfRegions(deformed));
    // CheckInvariants compares the interface between the regions too
    EXPECT_TRUE(r.Invariants.Passed()) << r.Invariants.Violations.front();
    EXPECT_GT(r.Report.Splits + r.Report.Collapses, 0);
  }
}

TEST(LocalRemesh, TheSizeOfAShearedMeshIsTheSizeItWasMadeFor)
{
  // Issue 24: with the size from the deformed input, the size control makes
  // about as many nodes as it removes (here: 90 splits, 91 collapses; with the
  // mean edge length as the size: 34 and 124). (The repairs of this jittered
  // Kuhn cube add nodes of their own: Type I and II repairs split.)
  const TetMesh cube = fixtures::DeformedKuhnCube(8, 0.3, 3, 1.0);
  std::vector<Vec3> points = cube.GetPoints();
  for (Vec3& p : points)
  {
    p[2] += 1.5 * p[1];
  }
  TrackedMesh mesh = fixtures::Tracked(WithPoints(cube, points));
  std::vector<double> size = MeshSizes(mesh.Mesh);
  const LocalRemeshReport report = RunLocalRemesh(mesh, size, {});
  EXPECT_GT(report.Size.Splits + report.Size.Collapses, 50);
  EXPECT_LE(std::abs(report.Size.Splits - report.Size.Collapses), 0.05 * cube.NumberOfPoints());
}

TEST(LocalRemesh, DeformedCubeLeavesNoDegenerateTetWithAnInteriorNode)
{
  const TetMesh input = fixtures::DeformedKuhnCube(6, 0.3, 7);
  TrackedMesh tracked = fixtures::Tracked(input);
  std::vector<double> size = MeshSizes(fixtures::KuhnCube(6));
  const LocalRemeshReport report = RunLocalRemesh(tracked, size, {});
  const TetMesh& mesh = tracked.Mesh;
  const std::vector<std::int64_t>& region = tracked.Regions;
  EXPECT_EQ(mesh.CheckAdjacency(), "");
  EXPECT_GT(report.Before.DegenerateInterior, 10);
  EXPECT_EQ(report.After.DegenerateInterior, 0);
  EXPECT_EQ(report.After.Types[Inverted + 1], 0);
  EXPECT_GT(report.After.MinObjective, report.Before.MinObjective);
  EXPECT_GE(report.Iterations, 1);
  EXPECT_EQ(Index(size.size()), mesh.NumberOfPoints());
  TetMesh after;
  const InvariantReport invariants = fixtures::CheckEdited(input, {}, mesh, region, after);
  EXPECT_TRUE(invariants.Passed()) << invariants.Violations.front();
  // what the summary counts is what the mesh has
  const LockedFaceSet locked(mesh, ComputeLocks(mesh, region, {}));
  const MeshSummary s = SummariseMesh(mesh, locked, { Objective::EAS, {} }, nullptr);
  EXPECT_EQ(s.Types, report.After.Types);
  EXPECT_EQ(std::accumulate(s.Types.begin(), s.Types.end(), std::int64_t(0)), mesh.NumberOfTets());
}
