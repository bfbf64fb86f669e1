#include "Quality/Predicates.h"
#include "Reconnect/FaceRemoval.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace localremesh;

namespace
{
// The triangulated n-gon at z = 0 (a fan from node 0) with apex u above and w
// below: 2(n-2) tets, n-2 faces sandwiched between u and w.
TetMesh SandwichedPolygon(int n, double radius, double height)
{
  std::vector<Vec3> points;
  for (int i = 0; i < n; ++i)
  {
    const double angle = 2.0 * M_PI * i / n;
    points.push_back({ radius * std::cos(angle), radius * std::sin(angle), 0.0 });
  }
  const Index u = n, w = n + 1;
  points.push_back({ 0, 0, height });
  points.push_back({ 0, 0, -height });
  std::vector<Tet> tets;
  for (int i = 1; i + 1 < n; ++i)
  {
    tets.push_back({ 0, i, i + 1, u });  // positive: the fan is counter-clockwise seen from u
    tets.push_back({ 0, i + 1, i, w });
  }
  for (const Tet& t : tets)
  {
    EXPECT_EQ(Orient3D(points[t[0]], points[t[1]], points[t[2]], points[t[3]]), 1);
  }
  TetMesh mesh(points, tets);
  EXPECT_EQ(mesh.BuildAdjacency(), "");
  return mesh;
}

const auto kAnyFace = [](Index, int) { return true; };

int FaceOpposite(const TetMesh& mesh, Index t, Index apex)
{
  for (int f = 0; f < 4; ++f)
    if (mesh.Nodes(t)[f] == apex)
      return f;
  return -1;
}
}

TEST(FaceRemoval, SingleFaceIsATwoThreeFlip)
{
  TetMesh mesh = SandwichedPolygon(3, 1.0, 0.2);
  const Index u = 3, w = 4;
  const FaceRemoval removal =
    BestMultiFaceRemoval(mesh, 0, FaceOpposite(mesh, 0, u), { Objective::EAS, 12, kAnyFace });
  ASSERT_EQ(removal.Faces, 1);
  EXPECT_EQ(removal.U, u);
  EXPECT_EQ(removal.W, w);
  ASSERT_EQ(removal.NewTets.size(), 3u);
  EXPECT_EQ(removal.Cavity.size(), 2u);
  double worst = 2.0;
  for (const Tet& t : removal.NewTets)
  {
    const auto& p = mesh.GetPoints();
    EXPECT_EQ(Orient3D(p[t[0]], p[t[1]], p[t[2]], p[t[3]]), 1);
    worst = std::min(worst, TetObjective(Objective::EAS, p[t[0]], p[t[1]], p[t[2]], p[t[3]]));
  }
  EXPECT_EQ(worst, removal.Quality);
  // flat tets over a wide face: the three tets around uw are better
  const double old = std::min(TetObjective(Objective::EAS, mesh.Point(0), mesh.Point(1), mesh.Point(2), mesh.Point(3)),
    TetObjective(Objective::EAS, mesh.Point(0), mesh.Point(2), mesh.Point(1), mesh.Point(4)));
  EXPECT_GT(removal.Quality, old);
  // and the edit goes through
  mesh.ReplaceTets(removal.Cavity, removal.NewTets);
  EXPECT_EQ(mesh.CheckAdjacency(), "");
  EXPECT_EQ(mesh.NumberOfTets(), 3);
}

TEST(FaceRemoval, RemovesEverySandwichedFaceWhenThatIsBest)
{
  // Flat tets over a hexagon: the six tets around uw are far better than any
  // partial removal, which would leave flat tets behind.
  TetMesh mesh = SandwichedPolygon(6, 1.0, 0.35);
  const Index u = 6;
  const FaceRemoval removal =
    BestMultiFaceRemoval(mesh, 0, FaceOpposite(mesh, 0, u), { Objective::EAS, 12, kAnyFace });
  ASSERT_EQ(removal.Faces, 4);
  EXPECT_EQ(removal.NewTets.size(), 6u);
  EXPECT_EQ(removal.Cavity.size(), 8u);
  mesh.ReplaceTets(removal.Cavity, removal.NewTets);
  EXPECT_EQ(mesh.CheckAdjacency(), "");
  EXPECT_EQ(mesh.NumberOfTets(), 6);
}

TEST(FaceRemoval, RespectsFacesThatMayNotGo)
{
  TetMesh mesh = SandwichedPolygon(6, 1.0, 0.35);
  const Index u = 6;
  // only the start face may go: a 2-3 flip at most
  const Tet start = mesh.Nodes(0);
  const auto startFace = FaceKey(start, FaceOpposite(mesh, 0, u));
  const auto onlyStart = [&mesh, &startFace](Index t, int f) {
    return FaceKey(mesh.Nodes(t), f) == startFace;
  };
  const FaceRemoval removal =
    BestMultiFaceRemoval(mesh, 0, FaceOpposite(mesh, 0, u), { Objective::EAS, 12, onlyStart });
  EXPECT_LE(removal.Faces, 1);
  const auto none = [](Index, int) { return false; };
  EXPECT_EQ(BestMultiFaceRemoval(mesh, 0, FaceOpposite(mesh, 0, u), { Objective::EAS, 12, none }).Quality,
    kInvalidTetQuality);
}
