// One loop step with the motion inside (MoveAndRemesh): one part is the
// motion then Local Remesh; automatic parts keep a step that would invert
// tets valid; the boundary lands exactly where it was sent.
#include "Mesh/MeshInvariants.h"
#include "Mesh/MeshLocks.h"
#include "Remesh/MoveAndRemesh.h"
#include "Size/TargetSize.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <numeric>

using namespace localremesh;

namespace
{
bool OnOuterBox(const Vec3& p)
{
  return p[0] == 0 || p[0] == 1 || p[1] == 0 || p[1] == 1 || p[2] == 0 || p[2] == 1;
}

// The hole's nodes moved by `shift` along x, the outer box fixed.
struct HoleMotion
{
  TetMesh Mesh;
  std::vector<char> Prescribed;
  std::vector<Vec3> Displacement;
};

HoleMotion MoveHole(double shift)
{
  HoleMotion m{ fixtures::CubeWithHole(8, 0.375, 0.625), {}, {} };
  m.Prescribed = PrescribedNodes(m.Mesh, ComputeLocks(m.Mesh, {}, {}));
  m.Displacement.assign(m.Mesh.NumberOfPoints(), Vec3{ 0, 0, 0 });
  for (Index v = 0; v < m.Mesh.NumberOfPoints(); ++v)
  {
    if (m.Prescribed[v] && !OnOuterBox(m.Mesh.Point(v)))
    {
      m.Displacement[v] = { shift, 0, 0 };
    }
  }
  return m;
}

struct Stepped
{
  TetMesh Mesh;
  MoveAndRemeshReport Report;
  std::vector<PointEvent> Events;
};

Stepped Step(const HoleMotion& m, int substeps)
{
  Stepped s;
  TrackedMesh mesh = fixtures::Tracked(m.Mesh);
  std::vector<double> size = MeshSizes(mesh.Mesh);
  MoveAndRemeshOptions options;
  options.Substeps = substeps;
  s.Report = MoveAndRemesh(mesh, size, { m.Prescribed, m.Displacement }, options);
  s.Mesh = std::move(mesh.Mesh);
  s.Events = std::move(mesh.Events);
  return s;
}
} // namespace

TEST(MoveAndRemesh, OnePartIsTheMotionThenLocalRemesh)
{
  const HoleMotion m = MoveHole(0.05);
  const Stepped stepped = Step(m, 1);
  ASSERT_TRUE(stepped.Report.Motion.Solve.Converged);
  EXPECT_EQ(stepped.Report.Substeps, 1);

  TrackedMesh tracked = fixtures::Tracked(m.Mesh);
  TetMesh& mesh = tracked.Mesh;
  std::vector<Vec3> displacement = m.Displacement;
  ASSERT_TRUE(MoveMesh(mesh, m.Prescribed, displacement, MeshMotionOptions()).Solve.Converged);
  for (Index v = 0; v < mesh.NumberOfPoints(); ++v)
  {
    mesh.SetPoint(v, MovedPoint(mesh, displacement, v));
  }
  std::vector<double> size = MeshSizes(m.Mesh);
  const LocalRemeshReport report = RunLocalRemesh(tracked, size, LocalRemeshOptions());
  // the step's report is that Local Remesh's
  const LocalRemeshReport& step = stepped.Report.Remesh;
  EXPECT_EQ(step.Polished, report.Polished);
  EXPECT_EQ(step.Repaired, report.Repaired);
  EXPECT_EQ(step.RepairsMade, report.RepairsMade);
  EXPECT_EQ(step.Reconnections, report.Reconnections);
  EXPECT_EQ(step.Untangled, report.Untangled);

  ASSERT_EQ(mesh.NumberOfPoints(), stepped.Mesh.NumberOfPoints());
  ASSERT_EQ(mesh.NumberOfSlots(), stepped.Mesh.NumberOfSlots());
  for (Index v = 0; v < mesh.NumberOfPoints(); ++v)
  {
    EXPECT_EQ(mesh.Point(v), stepped.Mesh.Point(v)) << v; // bit for bit
  }
  for (Index t = 0; t < mesh.NumberOfSlots(); ++t)
  {
    EXPECT_EQ(mesh.IsAlive(t), stepped.Mesh.IsAlive(t));
    EXPECT_EQ(mesh.Nodes(t), stepped.Mesh.Nodes(t));
  }
  // the same edits, after one identity event for each node the motion moved
  const std::vector<PointEvent>& events = stepped.Events;
  ASSERT_GE(events.size(), tracked.Events.size());
  const std::size_t moved = events.size() - tracked.Events.size();
  EXPECT_GT(moved, 0u);
  for (std::size_t i = 0; i < moved; ++i)
  {
    EXPECT_EQ(events[i].Source.Size, 1);
    EXPECT_EQ(events[i].Source.Nodes[0], events[i].Node);
    EXPECT_NE(m.Mesh.Point(events[i].Node), stepped.Mesh.Point(events[i].Node));
  }
}

TEST(MoveAndRemesh, AutomaticPartsKeepALargeStepValid)
{
  // 2.4 cells toward a wall 3 cells away: one move inverts tets
  const HoleMotion m = MoveHole(0.3);
  {
    TetMesh mesh = m.Mesh;
    std::vector<Vec3> displacement = m.Displacement;
    const MeshMotionReport once = MoveMesh(mesh, m.Prescribed, displacement, MeshMotionOptions());
    ASSERT_TRUE(once.Solve.Converged);
    ASSERT_GT(once.InvertedAfter, 0) << "the case must need parts";
  }
  const Stepped stepped = Step(m, kAutomaticSubsteps);
  ASSERT_TRUE(stepped.Report.Motion.Solve.Converged);
  EXPECT_GT(stepped.Report.Substeps, 1);
  EXPECT_LE(stepped.Report.Substeps, kMostSubsteps);
  EXPECT_EQ(stepped.Report.InvertedByMotion, 0);
  EXPECT_EQ(CountInvertedTets(stepped.Mesh, nullptr), 0);
  EXPECT_EQ(stepped.Report.Remesh.After.Types[Inverted + 1], 0);
  for (Index v = 0; v < m.Mesh.NumberOfPoints(); ++v)
  {
    if (m.Prescribed[v] && m.Mesh.IncidentTet(v) != kNoIndex) // (the hole's inner nodes are in no tet)
    {
      const Vec3 target = m.Mesh.Point(v) + m.Displacement[v];
      EXPECT_EQ(stepped.Mesh.Point(v), target) << v; // exactly where it was sent
      EXPECT_NE(stepped.Mesh.IncidentTet(v), kNoIndex) << v; // never deleted
    }
  }
  // against the input with its boundary moved: a conforming mesh of the same
  // domain with the same boundary surface
  std::vector<Vec3> moved = m.Mesh.GetPoints();
  for (Index v = 0; v < m.Mesh.NumberOfPoints(); ++v)
  {
    moved[v] = moved[v] + m.Displacement[v];
  }
  TetMesh reference(moved, fixtures::TetsOf(m.Mesh));
  reference.BuildAdjacency();
  TetMesh after;
  const InvariantReport invariants = fixtures::CheckEdited(reference, {}, stepped.Mesh, {}, after);
  EXPECT_TRUE(invariants.Passed()) << invariants.Violations.front();

}

TEST(MoveAndRemesh, EqualPartsAreTaken)
{
  const Stepped stepped = Step(MoveHole(0.05), 3);
  ASSERT_TRUE(stepped.Report.Motion.Solve.Converged);
  EXPECT_EQ(stepped.Report.Substeps, 3);
  EXPECT_EQ(CountInvertedTets(stepped.Mesh, nullptr), 0);
}
