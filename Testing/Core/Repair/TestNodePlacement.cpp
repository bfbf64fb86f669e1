// The optimisation-based placement of a single node (NodePlacement) and the
// last-resort plans built on it: the position found lifts a flattened star,
// and the point data source of every placed node reproduces its position.
#include "Repair/CavityStar.h"
#include "Repair/LastResorts.h"
#include "Repair/RepairCheck.h"
#include "Repair/NodePlacement.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

using namespace localremesh;

namespace
{
constexpr Index kCentre = 13; // (0.5, 0.5, 0.5) of KuhnCube(2)

double StarMinimum(const TetMesh& mesh, Index v)
{
  double minimum = 2.0;
  for (Index t : mesh.VertexStar(v))
  {
    Vec3 p[4];
    mesh.GetTetPoints(t, p);
    minimum = std::min(minimum, TetObjective(Objective::EAS, p[0], p[1], p[2], p[3]));
  }
  return minimum;
}

Vec3 FromSource(const TetMesh& mesh, const PointSource& source)
{
  Vec3 x = { 0, 0, 0 };
  for (int k = 0; k < source.Size; ++k)
  {
    x = x + source.Weights[k] * mesh.Point(source.Nodes[k]);
  }
  return x;
}
} // namespace

TEST(NodePlacement, BestPositionLiftsAFlattenedStar)
{
  TetMesh mesh = fixtures::KuhnCube(2);
  ASSERT_EQ(mesh.Point(kCentre), (Vec3{ 0.5, 0.5, 0.5 }));
  const double original = StarMinimum(mesh, kCentre);
  mesh.SetPoint(kCentre, { 0.9, 0.62, 0.55 }); // near the cube's face x = 1: its tets there flatten
  const double flattened = StarMinimum(mesh, kCentre);
  ASSERT_GT(flattened, 0.0);
  ASSERT_LT(flattened, 0.5 * original);

  Vec3 x = mesh.Point(kCentre);
  const double best = BestPosition(mesh, fixtures::StarTetsOf(mesh, kCentre), kCentre, Objective::EAS, x);
  mesh.SetPoint(kCentre, x);
  EXPECT_DOUBLE_EQ(best, StarMinimum(mesh, kCentre)); // what it says is what it gives
  EXPECT_GT(best, 0.95 * original); // back near the cell centre, the best there is
}

TEST(NodePlacement, NoTetsOrATetWithoutTheCentreIsNoPosition)
{
  const TetMesh mesh = fixtures::KuhnCube(1);
  Vec3 x = { 0.5, 0.5, 0.5 };
  EXPECT_EQ(BestPosition(mesh, {}, kNewNode, Objective::EAS, x), kInvalidTetQuality);
  EXPECT_EQ(BestPosition(mesh, { mesh.Nodes(0) }, kNewNode, Objective::EAS, x), kInvalidTetQuality);
  EXPECT_EQ(x, (Vec3{ 0.5, 0.5, 0.5 }));
}

TEST(NodePlacement, PlacedNodesComeWithTheirPointDataSource)
{
  TetMesh mesh = fixtures::KuhnCube(2);
  mesh.SetPoint(kCentre, { 0.9, 0.62, 0.55 });
  const LockedFaceSet locked(mesh, ComputeLocks(mesh, {}, {}));
  const Index t = mesh.VertexStar(kCentre).front();
  CentrePlacer placer(Objective::EAS);
  const std::vector<RepairPlan> splits = SplitPlans(mesh, t, locked, placer);
  const std::vector<RepairPlan> moves = RelocationPlans(mesh, t, locked, placer);
  EXPECT_FALSE(splits.empty());
  EXPECT_FALSE(moves.empty());
  for (const std::vector<RepairPlan>* plans : { &splits, &moves })
  {
    for (const RepairPlan& plan : *plans)
    {
      double sum = 0.0;
      for (int k = 0; k < plan.Source.Size; ++k)
      {
        EXPECT_GE(plan.Source.Weights[k], 0.0);
        sum += plan.Source.Weights[k];
      }
      EXPECT_NEAR(sum, 1.0, 1e-12);
      const Vec3 x = FromSource(mesh, plan.Source);
      EXPECT_NEAR(Norm(x - plan.Position), 0.0, 1e-12);
      const RepairOutcome outcome = EvaluateRepair(fixtures::Tracked(mesh), plan, locked, Objective::EAS);
      EXPECT_TRUE(outcome.Refusal == RepairRefusal::None || outcome.Refusal == RepairRefusal::LowersQuality);
    }
  }
}
