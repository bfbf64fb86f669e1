// The relaxation after the motion (beyond the paper): only free nodes at tets
// the motion degraded move, every tet stays positive, a star's least quality
// never falls, and a node the motion pushed off its place comes back.
#include "Motion/MeshMotion.h"
#include "Motion/NodeGraph.h"
#include "Motion/Relaxation.h"
#include "Quality/QualityObjective.h"
#include "TestMeshes.h"

#include "Quality/Predicates.h"

#include <gtest/gtest.h>

#include <thread>

using namespace localremesh;

namespace
{
std::vector<char> BoundaryNodes(const TetMesh& mesh)
{
  std::vector<char> fixed(mesh.NumberOfPoints());
  for (Index v = 0; v < mesh.NumberOfPoints(); ++v)
    fixed[v] = fixtures::OnUnitCubeBoundary(mesh.Point(v));
  return fixed;
}

double LeastEAS(const TetMesh& mesh, const std::vector<Vec3>& position)
{
  double q = kAboveEveryObjective;
  for (Index t = 0; t < mesh.NumberOfSlots(); ++t)
  {
    const Tet& n = mesh.Nodes(t);
    q = std::min(q, TetObjective(Objective::EAS, position[n[0]], position[n[1]], position[n[2]], position[n[3]]));
  }
  return q;
}
} // namespace

TEST(Relaxation, ANodePushedOffItsPlaceComesBackAndNothingElseMoves)
{
  const TetMesh cube = fixtures::KuhnCube(4);
  const NodeGraph graph(cube);
  const Index centre = 2 + 5 * (2 + 5 * 2); // (0.5, 0.5, 0.5)
  std::vector<Vec3> position = cube.GetPoints();
  position[centre] = position[centre] + Vec3{ 0.1, 0.05, 0.0 }; // the motion's doing
  const RelaxationReport report = RelaxPoorNodes(cube, graph, BoundaryNodes(cube), position, { RelaxationOptions(), {} });
  EXPECT_EQ(report.Moved, 1);
  EXPECT_LT(Norm(position[centre] - cube.Point(centre)), 1e-12); // the mean of its neighbours: where it was
  for (Index v = 0; v < cube.NumberOfPoints(); ++v)
  {
    if (v != centre)
      EXPECT_EQ(position[v], cube.Point(v)) << v; // their tets: as the motion left them, or not degraded
  }
}

TEST(Relaxation, TetsTheMotionDidNotDegradeStay)
{
  // a jittered cube as its "mesher" made it: nothing moved it, nothing to relax
  const TetMesh mesh = fixtures::DeformedKuhnCube(5, 0.3, 11, 1.0);
  const NodeGraph graph(mesh);
  std::vector<Vec3> position = mesh.GetPoints();
  const RelaxationReport report = RelaxPoorNodes(mesh, graph, BoundaryNodes(mesh), position, { RelaxationOptions(), {} });
  EXPECT_EQ(report.Candidates, 0);
  EXPECT_EQ(position, mesh.GetPoints());
}

TEST(Relaxation, EveryTetStaysPositiveAndTheLeastQualityDoesNotFall)
{
  // the cube's free nodes jittered by the "motion": many degraded tets
  const TetMesh cube = fixtures::KuhnCube(6);
  const TetMesh jittered = fixtures::DeformedKuhnCube(6, 0.35, 5, 1.0);
  const NodeGraph graph(cube);
  const std::vector<char> fixed = BoundaryNodes(cube);
  std::vector<Vec3> position = jittered.GetPoints();
  const double before = LeastEAS(cube, position);
  RelaxationOptions options;
  options.Sweeps = 3;
  const RelaxationReport report = RelaxPoorNodes(cube, graph, fixed, position, { options, {} });
  EXPECT_GT(report.Moved, 0);
  EXPECT_GE(LeastEAS(cube, position), before);
  EXPECT_EQ(CountInvertedTets(TetMesh(position, fixtures::TetsOf(cube)), nullptr), 0);
  for (Index v = 0; v < cube.NumberOfPoints(); ++v)
  {
    if (fixed[v])
      EXPECT_EQ(position[v], jittered.Point(v)) << v;
  }
}

TEST(Relaxation, OffLeavesTheMotionAsItIs)
{
  const TetMesh cube = fixtures::KuhnCube(4);
  const NodeGraph graph(cube);
  std::vector<Vec3> position = cube.GetPoints();
  position[62] = position[62] + Vec3{ 0.1, 0.0, 0.0 };
  const std::vector<Vec3> moved = position;
  RelaxationOptions off;
  off.Below = 0.0;
  EXPECT_EQ(RelaxPoorNodes(cube, graph, BoundaryNodes(cube), position, { off, {} }).Moved, 0);
  EXPECT_EQ(position, moved);
}

TEST(Relaxation, InParallelWavesItIsTheNodeOrderPassExactly)
{
  // The reference: one node at a time in node order, each deciding on the
  // positions its predecessors left (what the relaxation documents).
  const TetMesh cube = fixtures::KuhnCube(7);
  const TetMesh jittered = fixtures::DeformedKuhnCube(7, 0.35, 11, 1.0);
  const NodeGraph graph(cube);
  const std::vector<char> fixed = BoundaryNodes(cube);
  const RelaxationOptions options;
  std::vector<Vec3> reference = jittered.GetPoints();
  std::vector<char> candidate(cube.NumberOfPoints(), 0);
  for (Index t = 0; t < cube.NumberOfSlots(); ++t)
  {
    const Tet& n = cube.Nodes(t);
    const double now = TetObjective(Objective::EAS, reference[n[0]], reference[n[1]], reference[n[2]], reference[n[3]]);
    const double was = TetObjective(Objective::EAS, cube.Point(n[0]), cube.Point(n[1]), cube.Point(n[2]), cube.Point(n[3]));
    for (Index v : n)
      candidate[v] = candidate[v] || (now < options.Below && now < was && !fixed[v]);
  }
  auto star = [&](Index v, const Vec3& x, double& sum, double& least) {
    sum = 0;
    least = kAboveEveryObjective;
    for (const Index* t = graph.Tets.begin(v); t != graph.Tets.end(v); ++t)
    {
      Vec3 p[4];
      for (int k = 0; k < 4; ++k)
        p[k] = cube.Nodes(*t)[k] == v ? x : reference[cube.Nodes(*t)[k]];
      if (Orient3D(p[0], p[1], p[2], p[3]) <= 0)
        return false;
      const double q = TetObjective(Objective::EAS, p[0], p[1], p[2], p[3]);
      sum += q;
      least = std::min(least, q);
    }
    return true;
  };
  Index moved = 0;
  for (Index v = 0; v < cube.NumberOfPoints(); ++v)
  {
    if (!candidate[v])
      continue;
    Vec3 mean{ 0, 0, 0 };
    for (const Index* u = graph.Neighbours.begin(v); u != graph.Neighbours.end(v); ++u)
      mean = mean + reference[*u];
    mean = (1.0 / graph.Neighbours.Size(v)) * mean;
    double s0, l0, s1, l1;
    const bool valid = star(v, reference[v], s0, l0);
    if (star(v, mean, s1, l1) && (!valid || (s1 > s0 && l1 >= l0)))
    {
      reference[v] = mean;
      ++moved;
    }
  }
  ASSERT_GT(moved, 10);
  for (int threads : { 1, 2 })
  {
    std::vector<Vec3> position = jittered.GetPoints();
    StageContext parallel;
    if (threads == 2)
      parallel.ParallelFor = fixtures::TwoThreads;
    const RelaxationReport report = RelaxPoorNodes(cube, graph, fixed, position, { options, parallel });
    EXPECT_EQ(report.Moved, moved);
    EXPECT_EQ(position, reference) << threads << " thread(s)";
  }
}
