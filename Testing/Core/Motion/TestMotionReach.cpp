// The truncated solve (beyond the paper): nodes past the reach are held still,
// those inside solved, and no reach is the whole-domain solve bit for bit.
#include "Mesh/MeshLocks.h"
#include "Motion/MeshMotion.h"
#include "Motion/MotionReach.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace localremesh;

namespace
{
bool OnOuterBox(const Vec3& p)
{
  return p[0] == 0 || p[0] == 1 || p[1] == 0 || p[1] == 1 || p[2] == 0 || p[2] == 1;
}

// A small hole in a 16^3 cube, its surface moved along x; the box fixed.
struct Moving
{
  TetMesh Mesh = fixtures::CubeWithHole(16, 0.4375, 0.5625);
  std::vector<char> Prescribed;
  std::vector<Vec3> Displacement;
  Moving()
  {
    Prescribed = PrescribedNodes(Mesh, ComputeLocks(Mesh, {}, {}));
    Displacement.assign(Mesh.NumberOfPoints(), Vec3{ 0, 0, 0 });
    for (Index v = 0; v < Mesh.NumberOfPoints(); ++v)
      if (Prescribed[v] && !OnOuterBox(Mesh.Point(v)))
        Displacement[v] = { 0.02, 0, 0 };
  }
  double DistanceToHole(Index v) const
  {
    double best = 1e300;
    for (Index w = 0; w < Mesh.NumberOfPoints(); ++w)
      if (Norm2(Displacement[w]) > 0 && Prescribed[w])
        best = std::min(best, Norm(Mesh.Point(v) - Mesh.Point(w)));
    return best;
  }
};

MeshMotionOptions Options(double reach)
{
  MeshMotionOptions options;
  options.RigidLayers = 0;
  options.Reach = reach;
  options.Solve.Tolerance = 1e-12;
  options.Relaxation.Below = 0.0;
  return options;
}
}

TEST(MotionReach, HoldsTheNodesPastTheReachAndSolvesTheRest)
{
  const Moving m;
  std::vector<Vec3> d = m.Displacement;
  const MeshMotionReport report = MoveMesh(m.Mesh, m.Prescribed, d, Options(1.0));
  ASSERT_TRUE(report.Solve.Converged) << report.Solve.Error;
  // the hole's extent is its diagonal, 0.125 sqrt(3)
  EXPECT_NEAR(report.Reach.Distance, 0.125 * std::sqrt(3.0), 1e-12);
  EXPECT_GT(report.Reach.Held, 0);
  // Past the reach, every free node is held; the nearest moving node found
  // along edges may be a little farther than the nearest of all, so a few
  // held nodes are just inside it, none much.
  Index held = 0, inside = 0;
  for (Index v = 0; v < m.Mesh.NumberOfPoints(); ++v)
  {
    if (m.Prescribed[v])
    {
      EXPECT_EQ(d[v], m.Displacement[v]);
      continue;
    }
    const double distance = m.DistanceToHole(v);
    const bool still = d[v] == Vec3{ 0, 0, 0 };
    held += still;
    if (distance > report.Reach.Distance)
    {
      EXPECT_TRUE(still) << v;
    }
    else if (still)
    {
      EXPECT_GT(distance, 0.9 * report.Reach.Distance) << v;
    }
    else
    {
      ++inside;
    }
  }
  EXPECT_EQ(held, report.Reach.Held);
  EXPECT_GT(inside, 0);
  EXPECT_EQ(report.InvertedAfter, 0);
  EXPECT_LT(report.Solve.FreeNodes + report.Reach.Held, m.Mesh.NumberOfPoints());
}

TEST(MotionReach, NoReachIsTheWholeDomain)
{
  const Moving m;
  std::vector<Vec3> whole = m.Displacement, unbounded = m.Displacement;
  const MeshMotionReport a = MoveMesh(m.Mesh, m.Prescribed, whole, Options(0.0));
  const MeshMotionReport b = MoveMesh(m.Mesh, m.Prescribed, unbounded, Options(100.0));
  ASSERT_TRUE(a.Solve.Converged && b.Solve.Converged);
  EXPECT_EQ(a.Reach.Held, 0);
  EXPECT_EQ(a.Reach.Distance, 0.0);
  EXPECT_EQ(b.Reach.Held, 0);
  EXPECT_EQ(whole, unbounded);
}

TEST(MotionReach, NothingMovingHoldsNothing)
{
  const Moving m;
  std::vector<char> prescribed = m.Prescribed;
  std::vector<Vec3> still(m.Mesh.NumberOfPoints(), Vec3{ 0, 0, 0 });
  const NodeGraph graph(m.Mesh);
  const MotionReachReport report = HoldBeyondReach(m.Mesh, graph.Neighbours, 1.0, prescribed, still);
  EXPECT_EQ(report.Held, 0);
  EXPECT_EQ(prescribed, m.Prescribed);
}
