// The degenerate repairs (§2.3): each type made as one flat tet in an otherwise
// good mesh, repaired by its own method, every invariant checked; locked flat
// tets stay and are reported; point data along the edges stays exact.
#include "Mesh/MeshInvariants.h"
#include "Quality/Predicates.h"
#include "Quality/ShapeMeasures.h"
#include "Repair/DegenerateRemoval.h"
#include "Repair/SurfaceBound.h"
#include "Repair/TypeRepairs.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>

using namespace localremesh;

namespace
{
DegenerateType TypeOf(const TetMesh& mesh, Index t, const ClassificationThresholds& thresholds = {})
{
  Vec3 p[4];
  mesh.GetTetPoints(t, p);
  return Classify(ComputeTetQuality(p), Orient3D(p[0], p[1], p[2], p[3]), thresholds);
}

// Tets of low quality, degenerate or not (EAS below 0.3).
int CountPoor(const TetMesh& mesh)
{
  int count = 0;
  for (Index t = 0; t < mesh.NumberOfSlots(); ++t)
  {
    Vec3 p[4];
    mesh.GetTetPoints(t, p);
    count += mesh.IsAlive(t) && ComputeTetQuality(p).EAS < 0.3;
  }
  return count;
}

int CountDegenerate(const TetMesh& mesh)
{
  int count = 0;
  for (Index t = 0; t < mesh.NumberOfSlots(); ++t)
  {
    const int type = mesh.IsAlive(t) ? TypeOf(mesh, t) : Fine;
    count += type >= TypeI && type <= TypeIV;
  }
  return count;
}

struct FlatTet
{
  TetMesh Mesh;
  Index Tet = kNoIndex;
  Index Node = kNoIndex; ///< the node moved to flatten it
};

// Moves one interior node v of a jittered Kuhn cube (no degenerate tet) to just
// over the opposite face F of one of its tets, where the type wants it (Fig. 2):
// over F's centroid (III), next to an edge inside F (II), beyond an edge (I),
// next to a node (IV). Of the (v, tet) that leave every tet positive, the one
// that leaves fewest tets of low quality (two or three flatten: v's star bends).
std::optional<FlatTet> MakeFlatTet(DegenerateType type)
{
  // jittered, so that no link faces are coplanar and one tet flattens alone
  const TetMesh cube = fixtures::DeformedKuhnCube(4, 0.25, 2, 1.0);
  std::optional<FlatTet> best;
  int fewest = 0;
  const double h = 0.25;
  for (Index v = 0; v < cube.NumberOfPoints(); ++v)
  {
    const Vec3 p = cube.Point(v);
    if (std::min({ p[0], p[1], p[2] }) <= 0 || std::max({ p[0], p[1], p[2] }) >= 1)
    {
      continue; // boundary node
    }
    for (Index t : cube.VertexStar(v))
    {
      const Tet& n = cube.Nodes(t);
      const int local = static_cast<int>(std::find(n.begin(), n.end(), v) - n.begin());
      const Vec3 f0 = cube.Point(n[kTetFaces[local][0]]), f1 = cube.Point(n[kTetFaces[local][1]]),
                 f2 = cube.Point(n[kTetFaces[local][2]]);
      Vec3 normal = Cross(f1 - f0, f2 - f0);
      normal = (1.0 / Norm(normal)) * normal;
      if (Dot(normal, p - f0) < 0)
      {
        normal = -1.0 * normal;
      }
      Vec3 target;
      switch (type)
      {
        case TypeIII:
          target = (1.0 / 3.0) * (f0 + f1 + f2);
          break;
        case TypeII:
          target = 0.46 * f0 + 0.46 * f1 + 0.08 * f2;
          break;
        case TypeI:
          target = 0.5 * (f0 + f1) + 0.25 * (0.5 * (f0 + f1) - f2);
          break;
        default:
          target = f0 + 0.1 * ((1.0 / 3.0) * (f0 + f1 + f2) - f0);
          break;
      }
      target = target + 0.02 * h * normal;
      std::vector<Vec3> points = cube.GetPoints();
      points[v] = target;
      std::vector<Tet> tets;
      for (Index s = 0; s < cube.NumberOfSlots(); ++s)
      {
        tets.push_back(cube.Nodes(s));
      }
      TetMesh moved(points, tets);
      moved.BuildAdjacency();
      bool positive = true;
      for (Index s : moved.VertexStar(v))
      {
        Vec3 q[4];
        moved.GetTetPoints(s, q);
        positive = positive && Orient3D(q[0], q[1], q[2], q[3]) > 0;
      }
      const int count = positive && TypeOf(moved, t) == type ? CountPoor(moved) : 0;
      if (count && (!best || count < fewest))
      {
        best = FlatTet{ std::move(moved), t, v };
        fewest = count;
      }
    }
  }
  return best;
}

struct Result
{
  DegenerateRemovalReport Report;
  InvariantReport Invariants;
  TetMesh After;
  TetMesh Edited; ///< before compaction (CheckEdited)
  std::vector<std::uint8_t> Repair;
  std::vector<PointEvent> Events;
};

Result Remove(const TetMesh& input, DegenerateRemovalOptions options = {},
  std::vector<std::int64_t> region = {})
{
  Result r;
  TrackedMesh mesh = fixtures::Tracked(input, region);
  r.Report = RemoveDegenerateTets(mesh, options);
  EXPECT_EQ(mesh.Mesh.CheckAdjacency(), "");
  r.Invariants =
    fixtures::CheckEdited(input, region, mesh.Mesh, mesh.Regions, r.After, options.FlipPlanarBoundary);
  r.Edited = std::move(mesh.Mesh);
  r.Repair = std::move(mesh.Kind);
  r.Events = std::move(mesh.Events);
  return r;
}

void ExpectRepairedByOwnMethod(DegenerateType type)
{
  const auto flat = MakeFlatTet(type);
  ASSERT_TRUE(flat) << "no flat tet of type " << type << " could be made";
  DegenerateRemovalOptions options;
  options.ReconnectBetweenPasses = false;
  const Result r = Remove(flat->Mesh, options);
  EXPECT_TRUE(r.Invariants.Passed()) << r.Invariants.Violations.front();
  EXPECT_GE(r.Report.Found[type], 1);
  EXPECT_GE(r.Report.RepairsMade[type], 1); // by its own method
  EXPECT_LE(CountDegenerate(r.After), CountDegenerate(flat->Mesh));
  EXPECT_GT(r.Report.MinAfter, r.Report.MinBefore);
  // the flat tet is gone
  const Tet flatNodes = flat->Mesh.Nodes(flat->Tet);
  for (Index t = 0; t < r.After.NumberOfSlots(); ++t)
  {
    EXPECT_NE(r.After.Nodes(t), flatNodes);
  }
  // what each repair does to nodes: I creates one, II moves one, III deletes one, IV moves and deletes
  if (type == TypeI) // (a later repair may delete it again)
  {
    const Index inputPoints = flat->Mesh.NumberOfPoints();
    EXPECT_TRUE(std::any_of(r.Events.begin(), r.Events.end(),
      [&](const PointEvent& e) { return e.Node >= inputPoints; }));
  }
  if (type == TypeII || type == TypeIV)
  {
    EXPECT_GE(r.Invariants.PointsMoved, 1);
  }
  if (type == TypeIII || type == TypeIV)
  {
    EXPECT_GE(r.Invariants.PointsDeleted, 1);
  }
}
} // namespace

TEST(DegenerateRemoval, TypeIBySplittingBothDiagonals) { ExpectRepairedByOwnMethod(TypeI); }
TEST(DegenerateRemoval, TypeIIByMovingTheNodeOntoItsEdge) { ExpectRepairedByOwnMethod(TypeII); }
TEST(DegenerateRemoval, TypeIIIByCollapsingTheApex) { ExpectRepairedByOwnMethod(TypeIII); }
TEST(DegenerateRemoval, TypeIVByCollapsingTheShortEdge) { ExpectRepairedByOwnMethod(TypeIV); }

// A linear field on the input's nodes, replayed through the events as the VTK
// filter does, equals the field at every new or moved node.
void ExpectLinearFieldExact(const TetMesh& input, const TetMesh& output, const std::vector<PointEvent>& events)
{
  auto field = [](const Vec3& x) { return 2.0 * x[0] - 3.0 * x[1] + 0.5 * x[2] + 1.0; };
  std::vector<double> data;
  for (Index v = 0; v < input.NumberOfPoints(); ++v)
  {
    data.push_back(field(input.Point(v)));
  }
  data.resize(output.NumberOfPoints());
  for (const PointEvent& e : events)
  {
    double value = 0.0;
    for (int k = 0; k < e.Source.Size; ++k)
    {
      value += e.Source.Weights[k] * data[e.Source.Nodes[k]];
    }
    data[e.Node] = value;
  }
  for (const PointEvent& e : events)
  {
    EXPECT_NEAR(data[e.Node], field(output.Point(e.Node)), 1e-12) << "node " << e.Node;
  }
}

TEST(DegenerateRemoval, PointEventsKeepALinearFieldExact)
{
  for (DegenerateType type : { TypeI, TypeII, TypeIV })
  {
    const auto flat = MakeFlatTet(type);
    ASSERT_TRUE(flat);
    TrackedMesh mesh = fixtures::Tracked(flat->Mesh);
    DegenerateRemovalOptions options;
    options.ReconnectBetweenPasses = false;
    RemoveDegenerateTets(mesh, options);
    ASSERT_GE(mesh.Events.size(), 1u) << "type " << type;
    ExpectLinearFieldExact(flat->Mesh, mesh.Mesh, mesh.Events);
  }
}

TEST(DegenerateRemoval, ALockedFlatTetStaysAndIsReported)
{
  // the flat tet's four face neighbours in another region: its faces are an
  // interface, so all its nodes are locked
  const auto flat = MakeFlatTet(TypeIII);
  ASSERT_TRUE(flat);
  std::vector<std::int64_t> region(flat->Mesh.NumberOfSlots(), 0);
  for (int f = 0; f < 4; ++f)
  {
    region[flat->Mesh.Neighbour(flat->Tet, f)] = 1;
  }
  const Result r = Remove(flat->Mesh, {}, region);
  EXPECT_TRUE(r.Invariants.Passed()) << r.Invariants.Violations.front();
  EXPECT_EQ(r.Report.Repaired[TypeIII], 0);
  EXPECT_EQ(r.Report.Left[TypeIII], 1);
  // its own faces locked, its own flat dihedral angles are the wedges there
  EXPECT_EQ(r.Report.LeftBecause[TypeIII][int(RepairRefusal::BoundedBySurface)], 1);
  EXPECT_EQ(r.Invariants.PointsMoved + r.Invariants.PointsCreated + r.Invariants.PointsDeleted, 0);
  const LockedFaceSet locked(flat->Mesh, ComputeLocks(flat->Mesh, region, {}));
  Vec3 p[4];
  flat->Mesh.GetTetPoints(flat->Tet, p);
  double low, high;
  DihedralAngleRange(TetGeometry(p), low, high);
  EXPECT_NEAR(SurfaceBound(flat->Mesh, flat->Tet, locked), low / kIdealDihedral, 1e-12);
}

TEST(DegenerateRemoval, AKnifeEdgeBoundsTheTetsAtItAndTheyAreGivenUp)
{
  // A prism whose cross-section has a 6-degree corner, in layers: the tets at
  // the knife edge (degenerate: Type IV) can have no dihedral angle above 6
  // degrees there.
  const double knife = 6.0 * M_PI / 180.0;
  const int layers = 4;
  std::vector<Vec3> points;
  for (int k = 0; k <= layers; ++k)
  {
    const double z = double(k) / layers;
    points.push_back({ 0, 0, z });
    points.push_back({ 1, 0, z });
    points.push_back({ std::cos(knife), std::sin(knife), z });
  }
  std::vector<Tet> tets;
  for (int k = 0; k < layers; ++k)
  {
    const Index a = 3 * k, b = a + 1, c = a + 2, a1 = a + 3, b1 = a + 4, c1 = a + 5;
    for (Tet t : { Tet{ a, b, c, a1 }, Tet{ b, c, a1, b1 }, Tet{ c, a1, b1, c1 } })
    {
      if (Orient3D(points[t[0]], points[t[1]], points[t[2]], points[t[3]]) < 0)
      {
        std::swap(t[0], t[1]);
      }
      tets.push_back(t);
    }
  }
  TetMesh mesh(points, tets);
  mesh.BuildAdjacency();
  const LockedFaceSet locked(mesh, ComputeLocks(mesh, {}, {}));
  int atKnife = 0;
  for (Index t = 0; t < mesh.NumberOfSlots(); ++t)
  {
    const Tet& n = mesh.Nodes(t);
    const bool onKnife = std::count_if(n.begin(), n.end(), [](Index v) { return v % 3 == 0; }) == 2;
    atKnife += onKnife;
    if (onKnife)
    {
      EXPECT_NEAR(SurfaceBound(mesh, t, locked), knife / kIdealDihedral, 1e-12);
    }
  }
  ASSERT_EQ(atKnife, layers);
  const Result r = Remove(mesh);
  EXPECT_TRUE(r.Invariants.Passed()) << r.Invariants.Violations.front();
  std::int64_t bounded = 0, left = 0;
  for (int type = TypeI; type <= TypeIV; ++type)
  {
    bounded += r.Report.LeftBecause[type][int(RepairRefusal::BoundedBySurface)];
    left += r.Report.Left[type];
  }
  EXPECT_GE(bounded, layers); // (a flip may leave one tet at the edge in a layer)
  EXPECT_LE(bounded, left);
  // each reported by its nodes and bound, which the cell array finds in any order
  ASSERT_EQ(std::int64_t(r.Report.BoundedLeft.size()), bounded);
  std::vector<Tet> cells;
  for (const BoundedTet& b : r.Report.BoundedLeft)
  {
    EXPECT_LE(b.Bound, knife / kIdealDihedral + 1e-12);
    EXPECT_GT(b.Bound, 0.0);
    cells.push_back({ b.Nodes[3], b.Nodes[1], b.Nodes[2], b.Nodes[0] });
  }
  cells.push_back({ kNoIndex, kNoIndex, kNoIndex, kNoIndex }); // a cell that is no tet
  cells.push_back({ 1, 2, 4, 5 });                             // nodes of no bounded tet
  const std::vector<double> bounds = SurfaceBoundsOfCells(
    r.Report.BoundedLeft, cells.size(), [&](std::size_t c) { return cells[c]; }, {});
  for (std::size_t c = 0; c < r.Report.BoundedLeft.size(); ++c)
  {
    EXPECT_EQ(bounds[c], r.Report.BoundedLeft[c].Bound);
  }
  EXPECT_EQ(bounds[cells.size() - 2], 0.0);
  EXPECT_EQ(bounds.back(), 0.0);
}

TEST(DegenerateRemoval, AFreeNodeInsideAnInterfaceIsRepairedInside)
{
  // Type III whose apex is enclosed by an interface: every collapse of it would
  // remove interface faces, so one of its edges is split at the best point, or
  // the apex moves to its best point; nothing else changes.
  const auto flat = MakeFlatTet(TypeIII);
  ASSERT_TRUE(flat);
  std::vector<std::int64_t> region(flat->Mesh.NumberOfSlots(), 1);
  for (Index t : flat->Mesh.VertexStar(flat->Node))
  {
    region[t] = 0;
  }
  DegenerateRemovalOptions options;
  options.ReconnectBetweenPasses = false;
  options.ReconnectEachRepair = false;
  const Result r = Remove(flat->Mesh, options, region);
  EXPECT_TRUE(r.Invariants.Passed()) << r.Invariants.Violations.front();
  EXPECT_EQ(r.Report.Left[TypeIII], 0);
  EXPECT_GE(r.Report.RepairsMade[int(EditKind::Relocation)] + r.Report.RepairsMade[int(EditKind::Insertion)], 1);
  EXPECT_EQ(r.Report.RepairsMade[int(EditKind::TypeIII)], 0);
  EXPECT_EQ(r.Invariants.PointsDeleted, 0);
  EXPECT_LE(r.Invariants.PointsMoved, 1); // the apex, if any
  EXPECT_GT(r.Report.MinAfter, r.Report.MinBefore);
  ExpectLinearFieldExact(flat->Mesh, r.After, r.Events);
}

TEST(DegenerateRemoval, ARepairThatLowersQualityIsRefused)
{
  // Type IV's collapse judged by a minimum improvement no repair can reach
  const auto flat = MakeFlatTet(TypeIV);
  ASSERT_TRUE(flat);
  const LockedFaceSet locked(flat->Mesh, ComputeLocks(flat->Mesh, {}, {}));
  Vec3 p[4];
  flat->Mesh.GetTetPoints(flat->Tet, p);
  const auto plans =
    PlanRepairs(flat->Mesh, { flat->Tet, ComputeTetQuality(p) }, EditKind::TypeIV, BreakPoint::Midpoint, locked);
  ASSERT_EQ(plans.size(), 1u);
  const RepairOutcome fine = EvaluateRepair(fixtures::Tracked(flat->Mesh), plans[0], locked, Objective::EAS);
  EXPECT_EQ(fine.Refusal, RepairRefusal::None);
  const RepairOutcome refused =
    EvaluateRepair(fixtures::Tracked(flat->Mesh), plans[0], locked, Objective::EAS, fine.NewQuality - fine.OldQuality);
  EXPECT_EQ(refused.Refusal, RepairRefusal::LowersQuality);
}

TEST(DegenerateRemoval, DeformedCubeKeepsEveryInvariant)
{
  const TetMesh mesh = fixtures::DeformedKuhnCube(6, 0.3, 7);
  const int before = CountDegenerate(mesh);
  ASSERT_GT(before, 10);
  int left[2];
  for (bool reconnectEach : { false, true })
  {
    DegenerateRemovalOptions options;
    options.ReconnectEachRepair = reconnectEach;
    const Result r = Remove(mesh, options);
    EXPECT_TRUE(r.Invariants.Passed()) << r.Invariants.Violations.front();
    left[reconnectEach] = CountDegenerate(r.After);
    EXPECT_LT(left[reconnectEach], before / 2);
  }
  // repairs tried with their neighbourhood reconnected remove no fewer
  EXPECT_LE(left[1], left[0]);
}

// Beyond the paper (issue 24): a cube squashed sevenfold has tets whose nodes
// are all on its faces; flips of the planar faces give up fewer of them, and
// the surface covers the same planes.
TEST(DegenerateRemoval, FlippingPlanarBoundaryLeavesFewerOnASquashedCube)
{
  const TetMesh mesh = fixtures::DeformedKuhnCube(4, 0.3, 1, 7);
  const Result paper = Remove(mesh);
  DegenerateRemovalOptions options;
  options.FlipPlanarBoundary = true;
  const Result flipped = Remove(mesh, options);
  EXPECT_TRUE(flipped.Invariants.Passed()) << flipped.Invariants.Violations.front();
  EXPECT_GT(flipped.Report.Reconnections, 0);
  EXPECT_LT(CountDegenerate(flipped.After), CountDegenerate(paper.After));
  // without the planar rule, the checker sees the boundary retriangulated
  TetMesh after;
  EXPECT_FALSE(fixtures::CheckEdited(mesh, {}, flipped.Edited, {}, after).Passed());
}

// Beyond the paper (issue 24): on a cube squashed eightfold, flat tets whose
// nodes are all on its walls are lifted by nodes split into the walls' edges;
// each such node lies exactly on its wall and stays there, and the surface
// covers the same planes (the checker's planar rule).
TEST(DegenerateRemoval, SplittingPlanarBoundaryPutsNewNodesOnTheWalls)
{
  const double squash = 8.0;
  const TetMesh mesh = fixtures::DeformedKuhnCube(4, 0.3, 1, squash);
  DegenerateRemovalOptions options;
  options.FlipPlanarBoundary = true;
  const Result split = Remove(mesh, options);
  EXPECT_TRUE(split.Invariants.Passed()) << split.Invariants.Violations.front();
  int onWalls = 0;
  for (Index v = mesh.NumberOfPoints(); v < split.Edited.NumberOfPoints(); ++v)
  {
    const Vec3& p = split.Edited.Point(v);
    onWalls += p[0] == 0.0 || p[0] == 1.0 || p[1] == 0.0 || p[1] == 1.0 || p[2] == 0.0 || p[2] == 1.0 / squash;
  }
  EXPECT_GT(onWalls, 0);
  EXPECT_LT(CountDegenerate(split.After), CountDegenerate(Remove(mesh).After) / 2);
}

TEST(DegenerateRemoval, PolishingLiftsPoorTetsThatAreNotDegenerate)
{
  const TetMesh mesh = fixtures::DeformedKuhnCube(6, 0.3, 7);
  const Result paper = Remove(mesh);
  DegenerateRemovalOptions options;
  options.PolishBelow = 0.3;
  const Result polished = Remove(mesh, options);
  EXPECT_TRUE(polished.Invariants.Passed()) << polished.Invariants.Violations.front();
  EXPECT_EQ(paper.Report.Polished, 0);
  EXPECT_GT(polished.Report.Polished, 0);
  // the degenerate tets are found and counted as without it, and polishing leaves no more of them
  EXPECT_EQ(polished.Report.Found, paper.Report.Found);
  EXPECT_LE(CountDegenerate(polished.After), CountDegenerate(paper.After));
  // fewer tets under EAS 0.3 (CountPoor), and the worst no lower
  EXPECT_LT(CountPoor(polished.After), CountPoor(paper.After));
  EXPECT_GE(polished.Report.MinAfter, paper.Report.MinAfter);
}
