// The untangling of inverted tets (Untangling.h, StarKernel.h): the kernel's
// deepest point, and the removal stage untangling a node pushed through a
// locked face, one pushed through an interior face, and two adjacent nodes
// pushed together, with every invariant checked and no locked node moved.
#include "Mesh/MeshInvariants.h"
#include "Repair/DegenerateRemoval.h"
#include "Repair/StarKernel.h"
#include "Repair/RepairApply.h"
#include "Repair/Untangling.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

using namespace localremesh;

namespace
{
/// KuhnCube(4)'s node at (i, j, k) / 4.
Index NodeAt(int i, int j, int k)
{
  return Index(i + 5 * (j + 5 * k));
}

int CountInverted(const TetMesh& mesh)
{
  int count = 0;
  for (Index t = 0; t < mesh.NumberOfSlots(); ++t)
  {
    Vec3 p[4];
    mesh.GetTetPoints(t, p);
    count += mesh.IsAlive(t) && Orient3D(p[0], p[1], p[2], p[3]) <= 0;
  }
  return count;
}

/// The cube with the given nodes moved, its adjacency built.
TetMesh Pushed(const std::vector<std::pair<Index, Vec3>>& moves)
{
  const TetMesh cube = fixtures::KuhnCube(4);
  std::vector<Vec3> points = cube.GetPoints();
  for (const auto& [v, x] : moves)
  {
    points[v] = x;
  }
  TetMesh mesh(points, fixtures::TetsOf(cube));
  mesh.BuildAdjacency();
  return mesh;
}

struct Untangled
{
  DegenerateRemovalReport Report;
  InvariantReport Invariants;
  TetMesh After;
};

Untangled Remove(const TetMesh& input)
{
  Untangled r;
  TrackedMesh mesh = fixtures::Tracked(input);
  r.Report = RemoveDegenerateTets(mesh, {});
  EXPECT_EQ(mesh.Mesh.CheckAdjacency(), "");
  r.Invariants = fixtures::CheckEdited(input, {}, mesh.Mesh, mesh.Regions, r.After);
  return r;
}

void ExpectUntangled(const TetMesh& input, int mostMoved)
{
  ASSERT_GT(CountInverted(input), 0);
  const Untangled r = Remove(input);
  EXPECT_EQ(r.Report.InvertedBefore, CountInverted(input));
  EXPECT_EQ(r.Report.InvertedAfter, 0);
  EXPECT_EQ(CountInverted(r.After), 0);
  EXPECT_EQ(r.Report.TangledLeft[0] + r.Report.TangledLeft[1], 0);
  // the checker refuses a locked node moved, a boundary face changed, a
  // volume changed and a tet inverted that was not
  EXPECT_TRUE(r.Invariants.Passed()) << r.Invariants.Violations.front();
  EXPECT_EQ(r.Invariants.InvertedAfter, 0);
  EXPECT_GE(r.Invariants.PointsMoved, 1);
  EXPECT_LE(r.Invariants.PointsMoved, mostMoved);
}
} // namespace

TEST(StarKernel, DeepestPointOfAStarIsInside)
{
  const TetMesh cube = fixtures::KuhnCube(2);
  const Index centre = 13; // (0.5, 0.5, 0.5)
  StarCorners star;
  ASSERT_TRUE(star.Gather(cube, fixtures::StarTetsOf(cube, centre), centre));
  Vec3 x;
  const Vec3 from = { 0.9, 0.1, 0.3 }; // outside the kernel: some tets inverted there
  EXPECT_LT(KernelDepth(star, from), 0.0);
  const double depth = DeepestKernelPoint(star, from, star.Reach(from), x);
  // the kernel is the cube [0, 1]^3 cut by the Kuhn diagonals' planes around the
  // centre; its deepest point is at least as deep as the centre itself
  EXPECT_GT(depth, 0.0);
  EXPECT_NEAR(depth, KernelDepth(star, x), 1e-12);
  EXPECT_GE(depth, KernelDepth(star, { 0.5, 0.5, 0.5 }) - 1e-12);
  for (const Tet& n : fixtures::StarTetsOf(cube, centre))
  {
    Vec3 p[4];
    for (int k = 0; k < 4; ++k)
    {
      p[k] = n[k] == centre ? x : cube.Point(n[k]);
    }
    EXPECT_GT(Orient3D(p[0], p[1], p[2], p[3]), 0);
  }
}

TEST(StarKernel, DeepestPointBeatsEveryPointOfAGrid)
{
  // a jittered star, from a point outside its kernel: no grid point is deeper
  const TetMesh cube = fixtures::DeformedKuhnCube(2, 0.3, 7, 1.0);
  const Index centre = 13;
  StarCorners star;
  ASSERT_TRUE(star.Gather(cube, fixtures::StarTetsOf(cube, centre), centre));
  const Vec3 from = { 0.8, 0.2, 0.7 };
  const double reach = star.Reach(from);
  Vec3 x;
  const double depth = DeepestKernelPoint(star, from, reach, x);
  double best = -1e300;
  for (int i = 0; i <= 40; ++i)
    for (int j = 0; j <= 40; ++j)
      for (int k = 0; k <= 40; ++k)
      {
        const Vec3 p = { i / 40.0, j / 40.0, k / 40.0 };
        best = std::max(best, KernelDepth(star, p));
      }
  EXPECT_GT(depth, 0.0);
  EXPECT_GE(depth, best - 1e-12);
  EXPECT_LT(depth, best + 0.05); // (the grid's spacing bounds the gap)
}

TEST(StarKernel, EmptyKernelIsNotPositive)
{
  // two tets on one face with their apexes on the same side: no position of the
  // shared apex makes both positive
  const TetMesh mesh({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } }, { { 0, 1, 2, 3 } });
  const std::vector<Tet> tets = { { 0, 1, 2, 3 }, { 0, 2, 1, 3 } };
  StarCorners star;
  ASSERT_TRUE(star.Gather(mesh, tets, 3));
  Vec3 x;
  EXPECT_LE(DeepestKernelPoint(star, mesh.Point(3), 1.0, x), 0.0);
}

TEST(Untangling, NodePushedThroughALockedFace)
{
  // (1/4, 1/2, 1/2) pushed just beyond the boundary face x = 0: its tets with a
  // face on the wall turn inside out; the wall's nodes are locked
  ExpectUntangled(Pushed({ { NodeAt(1, 2, 2), { -0.01, 0.5, 0.5 } } }), 1);
}

TEST(Untangling, NodePushedThroughAnInteriorFace)
{
  // the centre pushed past its neighbours' faces toward a corner of its cell:
  // 10 tets inverted, 4 of them left by flips and the type repairs alone
  ExpectUntangled(Pushed({ { NodeAt(2, 2, 2), { 0.76, 0.24, 0.76 } } }), 1);
}

/// The centre and its neighbour at (3/4, 1/2, 1/2) pushed across each other's
/// stars: 17 tets inverted, 11 left by flips and the type repairs alone.
TetMesh TwoPushedNodes()
{
  return Pushed({ { NodeAt(2, 2, 2), { 0.72, 0.25, 0.75 } }, { NodeAt(3, 2, 2), { 0.5, 0.75, 0.25 } } });
}

TEST(Untangling, TwoAdjacentPushedNodes)
{
  // (the two, and the nodes the type repairs of the flat tets left move)
  ExpectUntangled(TwoPushedNodes(), 6);
}

TEST(Untangling, ClusterMovesUntangleTwoPushedNodes)
{
  // the several-node sweep alone, from any of the inverted tets
  const TetMesh mesh = TwoPushedNodes();
  const LockedFaceSet locked(mesh, ComputeLocks(mesh, {}, {}));
  for (Index t = 0; t < mesh.NumberOfSlots(); ++t)
  {
    Vec3 p[4];
    mesh.GetTetPoints(t, p);
    if (Orient3D(p[0], p[1], p[2], p[3]) > 0)
    {
      continue;
    }
    NodeMoves moves;
    ASSERT_TRUE(PlanClusterUntangle(mesh, t, locked, Objective::EAS, moves));
    EXPECT_GT(moves.InvertedBefore, moves.InvertedAfter);
    for (Index v : moves.Nodes)
    {
      EXPECT_FALSE(locked.IsLockedPoint(v));
    }
    TrackedMesh moved = fixtures::Tracked(mesh);
    ASSERT_FALSE(ApplyNodeMoves(moved, moves).empty());
    EXPECT_EQ(moved.Mesh.CheckAdjacency(), "");
    EXPECT_EQ(CountInverted(moved.Mesh), CountInverted(mesh) - moves.InvertedBefore + moves.InvertedAfter);
    EXPECT_EQ(moved.Events.size(), moves.Nodes.size());
  }
}

TEST(Untangling, RefillReplacesATangledCavity)
{
  // the third rung alone: the tets around the tangled free nodes refilled from
  // one new node; the free nodes inside go, no locked node does
  const TetMesh mesh = TwoPushedNodes();
  const LockedFaceSet locked(mesh, ComputeLocks(mesh, {}, {}));
  int refilled = 0;
  for (Index t = 0; t < mesh.NumberOfSlots(); ++t)
  {
    Vec3 p[4];
    mesh.GetTetPoints(t, p);
    if (Orient3D(p[0], p[1], p[2], p[3]) > 0)
    {
      continue;
    }
    for (const RepairPlan& plan : RefillPlans(mesh, t, locked, Objective::EAS))
    {
      EXPECT_EQ(plan.Kind, EditKind::Refilled);
      EXPECT_EQ(plan.Centre, kNewNode);
      for (Index v : plan.Deleted)
      {
        EXPECT_FALSE(locked.IsLockedPoint(v));
      }
      const RepairOutcome outcome = EvaluateRepair(fixtures::Tracked(mesh), plan, locked, Objective::EAS);
      if (outcome.Refusal != RepairRefusal::None)
      {
        continue;
      }
      TrackedMesh tracked = fixtures::Tracked(mesh);
      ASSERT_FALSE(ApplyRepair(tracked, plan, outcome).empty());
      const TetMesh& refill = tracked.Mesh;
      EXPECT_EQ(refill.CheckAdjacency(), "");
      int invertedInCavity = 0;
      for (Index s : plan.Cavity)
      {
        mesh.GetTetPoints(s, p);
        invertedInCavity += Orient3D(p[0], p[1], p[2], p[3]) <= 0;
      }
      EXPECT_EQ(CountInverted(refill), CountInverted(mesh) - invertedInCavity);
      ++refilled;
    }
  }
  EXPECT_GT(refilled, 0);
}

TEST(Untangling, PlansMoveOnlyFreeNodes)
{
  const TetMesh mesh = Pushed({ { NodeAt(1, 2, 2), { -0.01, 0.5, 0.5 } } });
  const LockedFaceSet locked(mesh, ComputeLocks(mesh, {}, {}));
  for (Index t = 0; t < mesh.NumberOfSlots(); ++t)
  {
    for (const RepairPlan& plan : UntanglePlans(mesh, t, locked, Objective::EAS))
    {
      EXPECT_FALSE(locked.IsLockedPoint(plan.Centre));
      EXPECT_EQ(plan.Kind, EditKind::Relocation);
    }
  }
}
