// The pseudo-elastic mesh motion (§2.4): exact for the motions linear
// elasticity must reproduce, the solvers agree, the rigid layers move with
// their boundary.
#include "Mesh/MeshLocks.h"
#include "Motion/MeshMotion.h"
#include "Motion/NodeGraph.h"
#include "Motion/PseudoElastic.h"
#include "Motion/RigidLayers.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <set>
#include <thread>

using namespace localremesh;

namespace
{
// How closely CG's answer (Tolerance 1e-12) meets the exact one, relative to
// the motion: its operator's off-diagonal blocks are single precision
// (Motion/CompactStiffness.h); measured 1.5e-9 at most.
constexpr double kCGAgreement = 1e-8;

// The Kuhn cube with its interior nodes moved at random by up to `jitter`
// cell widths, every tet positive: tets of many sizes.
TetMesh JitteredCube(int n, double jitter)
{
  return fixtures::DeformedKuhnCube(n, jitter, 7, 1.0);
}

std::vector<char> Boundary(const TetMesh& mesh)
{
  return PrescribedNodes(mesh, ComputeLocks(mesh, {}, {}));
}

bool OnOuterBox(const Vec3& p)
{
  return p[0] == 0 || p[0] == 1 || p[1] == 0 || p[1] == 1 || p[2] == 0 || p[2] == 1;
}

// The rotation by `angle` about the unit axis (Rodrigues), row-major.
std::array<double, 9> Rotation(Vec3 axis, double angle)
{
  axis = (1.0 / Norm(axis)) * axis;
  const double c = std::cos(angle), s = std::sin(angle), k = 1 - c;
  const double x = axis[0], y = axis[1], z = axis[2];
  return { c + x * x * k, x * y * k - z * s, x * z * k + y * s, y * x * k + z * s, c + y * y * k, y * z * k - x * s,
    z * x * k - y * s, z * y * k + x * s, c + z * z * k };
}

Vec3 Apply(const std::array<double, 9>& R, const Vec3& x)
{
  return { R[0] * x[0] + R[1] * x[1] + R[2] * x[2], R[3] * x[0] + R[4] * x[1] + R[5] * x[2],
    R[6] * x[0] + R[7] * x[1] + R[8] * x[2] };
}

// An affine motion d(x) = A x + t, or R (x - c) + c + t - x for a rotation.
using Field = std::function<Vec3(const Vec3&)>;

std::vector<Vec3> Prescribe(const TetMesh& mesh, const std::vector<char>& prescribed, const Field& field,
  const Vec3& elsewhere = { 0, 0, 0 })
{
  std::vector<Vec3> d(mesh.NumberOfPoints(), elsewhere);
  for (Index v = 0; v < mesh.NumberOfPoints(); ++v)
    if (prescribed[v] && mesh.IncidentTet(v) != kNoIndex)
      d[v] = field(mesh.Point(v));
  return d;
}

// The largest node distance between two motions, and the largest motion.
double LargestDifference(const std::vector<Vec3>& a, const std::vector<Vec3>& b)
{
  double worst = 0;
  for (std::size_t v = 0; v < a.size(); ++v)
    worst = std::max(worst, Norm(a[v] - b[v]));
  return worst;
}

double Largest(const std::vector<Vec3>& d)
{
  return LargestDifference(d, std::vector<Vec3>(d.size(), Vec3{ 0, 0, 0 }));
}

double LargestError(const TetMesh& mesh, const std::vector<Vec3>& d, const Field& field)
{
  double worst = 0;
  for (Index v = 0; v < mesh.NumberOfPoints(); ++v)
    if (mesh.IncidentTet(v) != kNoIndex)
      worst = std::max(worst, Norm(d[v] - field(mesh.Point(v))));
  return worst;
}

MeshMotionOptions Options(int layers, ElasticSolver solver = ElasticSolver::ConjugateGradient)
{
  MeshMotionOptions options;
  options.RigidLayers = layers;
  options.Solve.Solver = solver;
  options.Solve.Tolerance = 1e-12;
  options.Relaxation.Below = 0.0; // (the elastic motion: the relaxation is tested on its own)
  return options;
}

// Graph distance (in mesh edges, through free nodes only) from the nodes `from`.
// The prescribed nodes (of tets) that do not move.
std::vector<char> Fixed(const TetMesh& mesh, const std::vector<char>& prescribed, const std::vector<Vec3>& d)
{
  std::vector<char> fixed(mesh.NumberOfPoints(), 0);
  for (Index v = 0; v < mesh.NumberOfPoints(); ++v)
    fixed[v] = prescribed[v] && Norm(d[v]) == 0.0 && mesh.IncidentTet(v) != kNoIndex;
  return fixed;
}

std::vector<int> Distances(const TetMesh& mesh, const std::vector<char>& prescribed, const std::vector<char>& from)
{
  std::vector<std::set<Index>> adjacent(mesh.NumberOfPoints());
  for (Index t = 0; t < mesh.NumberOfSlots(); ++t)
    for (Index a : mesh.Nodes(t))
      for (Index b : mesh.Nodes(t))
        if (a != b)
          adjacent[a].insert(b);
  std::vector<int> distance(mesh.NumberOfPoints(), -1);
  std::deque<Index> queue;
  for (Index v = 0; v < mesh.NumberOfPoints(); ++v)
    if (from[v])
    {
      distance[v] = 0;
      queue.push_back(v);
    }
  while (!queue.empty())
  {
    const Index v = queue.front();
    queue.pop_front();
    for (Index w : adjacent[v])
      if (distance[w] < 0 && !prescribed[w])
      {
        distance[w] = distance[v] + 1;
        queue.push_back(w);
      }
  }
  return distance;
}
}

TEST(PseudoElastic, RigidTranslationAndRotationMoveEveryNodeRigidly)
{
  const TetMesh mesh = JitteredCube(5, 0.2);
  const std::vector<char> prescribed = Boundary(mesh);
  const auto R = Rotation({ 1, 2, 3 }, 0.4);
  const Vec3 c = { 0.5, 0.5, 0.5 }, shift = { 0.1, -0.2, 0.3 };
  const Field translation = [shift](const Vec3&) { return shift; };
  const Field rotation = [R, c, shift](const Vec3& x) { return Apply(R, x - c) + c + shift - x; };
  for (int layers : { 0, 2 })
    for (const Field& field : { translation, rotation })
    {
      std::vector<Vec3> d = Prescribe(mesh, prescribed, field, { 9, 9, 9 });
      const MeshMotionReport report = MoveMesh(mesh, prescribed, d, Options(layers));
      ASSERT_TRUE(report.Solve.Converged) << report.Solve.Error;
      EXPECT_LT(LargestError(mesh, d, field), kCGAgreement) << "layers " << layers;
      EXPECT_EQ(report.InvertedAfter, 0);
      if (layers > 0)
      {
        EXPECT_EQ(report.Layers.Patches, 1);
        EXPECT_EQ(report.Layers.RigidPatches, 1);
        EXPECT_GT(report.Layers.LayerNodes, 0);
      }
    }
}

TEST(PseudoElastic, AnAffineBoundaryMotionIsReproducedInside)
{
  // the patch test: constant strain is an exact P1 solution, whatever the mesh
  const TetMesh mesh = JitteredCube(6, 0.25);
  const std::vector<char> prescribed = Boundary(mesh);
  const Field affine = [](const Vec3& x) {
    return Vec3{ 0.2 * x[0] + 0.05 * x[1] - 0.1 * x[2] + 0.01, -0.15 * x[1] + 0.3 * x[2],
      0.1 * x[0] + 0.12 * x[2] - 0.02 };
  };
  for (ElasticSolver solver : { ElasticSolver::ConjugateGradient, ElasticSolver::Direct })
  {
    std::vector<Vec3> d = Prescribe(mesh, prescribed, affine);
    const MeshMotionReport report = MoveMesh(mesh, prescribed, d, Options(0, solver));
    ASSERT_TRUE(report.Solve.Converged) << report.Solve.Error;
    EXPECT_EQ(report.Solve.Used, solver);
    EXPECT_GT(report.Solve.FreeNodes, 100);
    EXPECT_LT(LargestError(mesh, d, affine), kCGAgreement);
  }
}

namespace
{
// A boundary motion no linear field matches: the interior solution is a real solve.
const Field kBump = [](const Vec3& x) {
  return Vec3{ 0.05 * std::sin(3 * x[1]) * x[2], 0.04 * std::cos(2 * x[0] + x[2]), 0.03 * x[0] * x[1] };
};
}

TEST(PseudoElastic, ConjugateGradientAndDirectAgree)
{
  const TetMesh mesh = JitteredCube(6, 0.25);
  const std::vector<char> prescribed = Boundary(mesh);
  std::vector<Vec3> cg = Prescribe(mesh, prescribed, kBump), direct = cg, ic = cg;
  MeshMotionOptions options = Options(0);
  const MeshMotionReport a = MoveMesh(mesh, prescribed, cg, options);
  options.Solve.Preconditioner = CGPreconditioner::IncompleteCholesky;
  const MeshMotionReport c = MoveMesh(mesh, prescribed, ic, options);
  const MeshMotionReport b = MoveMesh(mesh, prescribed, direct, Options(0, ElasticSolver::Direct));
  ASSERT_TRUE(a.Solve.Converged && b.Solve.Converged && c.Solve.Converged);
  EXPECT_EQ(a.Solve.Preconditioner, CGPreconditioner::Diagonal); // (automatic, a small mesh)
  EXPECT_GT(a.Solve.Iterations, 0);
  EXPECT_EQ(b.Solve.Iterations, 0);
  EXPECT_LT(b.Solve.Residual, 1e-12);
  for (Index v = 0; v < mesh.NumberOfPoints(); ++v)
    if (prescribed[v])
      EXPECT_EQ(cg[v], kBump(mesh.Point(v)));
  const double scale = Largest(direct);
  EXPECT_GT(scale, 0.01);
  EXPECT_LT(std::max(LargestDifference(cg, direct), LargestDifference(ic, direct)), kCGAgreement * scale);
}

// (the tests with multigrid in their name start Open MPI: make sanitize runs
// them without LeakSanitizer, scripts/sanitize.sh)
TEST(PseudoElastic, MultigridAndJacobiAgreeWithDirect)
{
  const TetMesh mesh = JitteredCube(6, 0.25);
  const std::vector<char> prescribed = Boundary(mesh);
  std::vector<Vec3> cg = Prescribe(mesh, prescribed, kBump), direct = cg, amg = cg;
  MeshMotionOptions options = Options(0);
  const MeshMotionReport a = MoveMesh(mesh, prescribed, cg, options);
  options.Solve.Preconditioner = CGPreconditioner::Multigrid;
  const MeshMotionReport m = MoveMesh(mesh, prescribed, amg, options);
  const MeshMotionReport b = MoveMesh(mesh, prescribed, direct, Options(0, ElasticSolver::Direct));
  ASSERT_TRUE(a.Solve.Converged && b.Solve.Converged && m.Solve.Converged);
  EXPECT_EQ(m.Solve.Preconditioner, CGPreconditioner::Multigrid);
  EXPECT_LT(m.Solve.Iterations, a.Solve.Iterations / 2); // the point of multigrid
  const double scale = Largest(direct);
  EXPECT_GT(scale, 0.01);
  EXPECT_LT(LargestDifference(amg, direct), kCGAgreement * scale);
}

TEST(PseudoElastic, AutomaticPreconditionerIsMultigridAboveItsSize)
{
  const TetMesh mesh = JitteredCube(8, 0.2); // 343 free nodes
  const std::vector<char> prescribed = Boundary(mesh);
  for (Index above : { Index(342), Index(343) })
  {
    std::vector<Vec3> d = Prescribe(mesh, prescribed, kBump);
    MeshMotionOptions options = Options(0);
    options.Solve.MultigridAbove = above;
    const MeshMotionReport report = MoveMesh(mesh, prescribed, d, options);
    ASSERT_TRUE(report.Solve.Converged) << report.Solve.Error;
    EXPECT_EQ(report.Solve.Preconditioner, above < 343 ? CGPreconditioner::Multigrid : CGPreconditioner::Diagonal);
    EXPECT_LT(report.Solve.Residual, 1e-11);
  }
}

TEST(PseudoElastic, AutomaticSolvesSmallSystemsDirectly)
{
  for (int n : { 4, 8 }) // 27 and 343 free nodes
  {
    const TetMesh mesh = JitteredCube(n, 0.2);
    const std::vector<char> prescribed = Boundary(mesh);
    std::vector<Vec3> d = Prescribe(mesh, prescribed, kBump);
    const MeshMotionReport report = MoveMesh(mesh, prescribed, d, Options(0, ElasticSolver::Automatic));
    ASSERT_TRUE(report.Solve.Converged);
    EXPECT_EQ(report.Solve.Used,
      report.Solve.FreeNodes < PseudoElasticOptions().DirectBelow ? ElasticSolver::Direct : ElasticSolver::ConjugateGradient);
    EXPECT_EQ(report.Solve.Used, n == 4 ? ElasticSolver::Direct : ElasticSolver::ConjugateGradient);
  }
}

TEST(PseudoElastic, WarmStartFromTheSolutionTakesNoIterations)
{
  const TetMesh mesh = JitteredCube(6, 0.25);
  const std::vector<char> prescribed = Boundary(mesh);
  std::vector<Vec3> d = Prescribe(mesh, prescribed, kBump);
  MeshMotionOptions options = Options(0, ElasticSolver::Direct);
  options.Solve.Tolerance = 1e-8;
  ASSERT_TRUE(MoveMesh(mesh, prescribed, d, options).Solve.Converged);
  options.Solve.Solver = ElasticSolver::ConjugateGradient;
  std::vector<Vec3> cold = Prescribe(mesh, prescribed, kBump, { 1, 1, 1 });
  const MeshMotionReport coldReport = MoveMesh(mesh, prescribed, cold, options);
  options.Solve.WarmStart = true;
  std::vector<Vec3> warm = d;
  const MeshMotionReport warmReport = MoveMesh(mesh, prescribed, warm, options);
  ASSERT_TRUE(coldReport.Solve.Converged && warmReport.Solve.Converged);
  EXPECT_GT(coldReport.Solve.Iterations, 5);
  EXPECT_LE(warmReport.Solve.Iterations, 1);
  // a bad start (1, 1, 1 everywhere) costs iterations but finds the same solution
  std::vector<Vec3> far = cold;
  for (Index v = 0; v < mesh.NumberOfPoints(); ++v)
    if (!prescribed[v])
      far[v] = { 1, 1, 1 };
  const MeshMotionReport farReport = MoveMesh(mesh, prescribed, far, options);
  ASSERT_TRUE(farReport.Solve.Converged);
  EXPECT_GT(farReport.Solve.Iterations, warmReport.Solve.Iterations);
  for (Index v = 0; v < mesh.NumberOfPoints(); ++v)
    EXPECT_LT(Norm(far[v] - d[v]), 1e-6);
}

TEST(PseudoElastic, StiffeningChangesTheInteriorButNotThePrescribedNodes)
{
  const TetMesh mesh = JitteredCube(6, 0.3);
  const std::vector<char> prescribed = Boundary(mesh);
  std::vector<Vec3> plain = Prescribe(mesh, prescribed, kBump), stiff = plain;
  MeshMotionOptions options = Options(0, ElasticSolver::Direct);
  ASSERT_TRUE(MoveMesh(mesh, prescribed, plain, options).Solve.Converged);
  options.Solve.StiffeningExponent = 1.5;
  ASSERT_TRUE(MoveMesh(mesh, prescribed, stiff, options).Solve.Converged);
  double change = 0;
  for (Index v = 0; v < mesh.NumberOfPoints(); ++v)
  {
    if (prescribed[v])
    {
      EXPECT_EQ(stiff[v], kBump(mesh.Point(v)));
      EXPECT_EQ(plain[v], stiff[v]);
    }
    else
      change = std::max(change, Norm(stiff[v] - plain[v]));
  }
  EXPECT_GT(change, 1e-5);
  // a field of zero linear strain (a translation plus a skew-symmetric
  // gradient) is exact with any stiffness; other affine fields are not: the
  // stress jumps between elements of different stiffness
  const Field rigid = [](const Vec3& x) {
    return Vec3{ 0.1 + 0.2 * x[1] - 0.1 * x[2], -0.2 * x[0] + 0.3 * x[2], 0.1 * x[0] - 0.3 * x[1] };
  };
  std::vector<Vec3> d = Prescribe(mesh, prescribed, rigid);
  ASSERT_TRUE(MoveMesh(mesh, prescribed, d, options).Solve.Converged);
  EXPECT_LT(LargestError(mesh, d, rigid), 1e-10);
}

TEST(PseudoElastic, RigidLayersMoveExactlyWithATranslatedInnerBoundary)
{
  const TetMesh mesh = fixtures::CubeWithHole(12, 5.0 / 12, 7.0 / 12);
  const std::vector<char> prescribed = Boundary(mesh);
  std::vector<char> inner(mesh.NumberOfPoints(), 0);
  for (Index v = 0; v < mesh.NumberOfPoints(); ++v)
    inner[v] = prescribed[v] && mesh.IncidentTet(v) != kNoIndex && !OnOuterBox(mesh.Point(v));
  const Vec3 shift = { 0.03, 0.01, -0.02 };
  for (int layers : { 1, 2, 3 })
  {
    std::vector<Vec3> d(mesh.NumberOfPoints(), { 0, 0, 0 });
    for (Index v = 0; v < mesh.NumberOfPoints(); ++v)
      if (inner[v])
        d[v] = shift;
    const MeshMotionReport report = MoveMesh(mesh, prescribed, d, Options(layers));
    ASSERT_TRUE(report.Solve.Converged) << report.Solve.Error;
    EXPECT_EQ(report.Layers.Patches, 1);
    EXPECT_EQ(report.Layers.RigidPatches, 1);
    const std::vector<int> distance = Distances(mesh, prescribed, inner);
    const std::vector<int> toFixed = Distances(mesh, prescribed, Fixed(mesh, prescribed, d));
    Index within = 0, beyond = 0;
    for (Index v = 0; v < mesh.NumberOfPoints(); ++v)
    {
      if (prescribed[v])
        continue;
      // a layer node is nearer the moving boundary than the fixed one
      if (distance[v] >= 1 && distance[v] <= layers && distance[v] < toFixed[v])
      {
        ++within;
        EXPECT_EQ(d[v], shift) << "node " << v << " at distance " << distance[v];
      }
      else if (distance[v] == layers + 1)
      {
        ++beyond;
        EXPECT_LT(Norm(d[v]), Norm(shift) * (1 - 1e-6));
        EXPECT_GT(Norm(d[v]), 0.0);
      }
    }
    EXPECT_EQ(report.Layers.LayerNodes, within);
    EXPECT_GT(beyond, 0);
    EXPECT_EQ(report.InvertedAfter, 0);
  }
}

TEST(PseudoElastic, RigidLayersFollowARotatedBoundaryAndElseItsShape)
{
  const TetMesh mesh = fixtures::CubeWithHole(12, 5.0 / 12, 7.0 / 12);
  const std::vector<char> prescribed = Boundary(mesh);
  std::vector<char> inner(mesh.NumberOfPoints(), 0);
  for (Index v = 0; v < mesh.NumberOfPoints(); ++v)
    inner[v] = prescribed[v] && mesh.IncidentTet(v) != kNoIndex && !OnOuterBox(mesh.Point(v));
  const std::vector<int> distance = Distances(mesh, prescribed, inner);
  const auto R = Rotation({ 0, 0, 1 }, 0.1);
  const Vec3 c = { 0.5, 0.5, 0.5 };
  const Field rotation = [R, c](const Vec3& x) { return Apply(R, x - c) + c - x; };
  std::vector<Vec3> d(mesh.NumberOfPoints(), { 0, 0, 0 });
  for (Index v = 0; v < mesh.NumberOfPoints(); ++v)
    if (inner[v])
      d[v] = rotation(mesh.Point(v));
  // (the nodes on the axis of the hole's top and bottom faces stay: fixed too)
  const std::vector<int> toFixed = Distances(mesh, prescribed, Fixed(mesh, prescribed, d));
  MeshMotionReport report = MoveMesh(mesh, prescribed, d, Options(2));
  ASSERT_TRUE(report.Solve.Converged);
  EXPECT_EQ(report.Layers.RigidPatches, 1);
  for (Index v = 0; v < mesh.NumberOfPoints(); ++v)
    if (!prescribed[v] && distance[v] >= 1 && distance[v] <= 2 && distance[v] < toFixed[v])
      EXPECT_LT(Norm(d[v] - rotation(mesh.Point(v))), 1e-14);

  // not rigid: each first-layer node takes the inverse-squared-distance mean of
  // its moving neighbours' displacements (a smooth copy of the boundary's shape)
  std::vector<Vec3> bent(mesh.NumberOfPoints(), { 0, 0, 0 });
  for (Index v = 0; v < mesh.NumberOfPoints(); ++v)
    if (inner[v])
      bent[v] = kBump(mesh.Point(v));
  const std::vector<Vec3> given = bent;
  report = MoveMesh(mesh, prescribed, bent, Options(1));
  ASSERT_TRUE(report.Solve.Converged);
  EXPECT_EQ(report.Layers.Patches, 1);
  EXPECT_EQ(report.Layers.RigidPatches, 0);
  const NodeLists neighbours = NodeNeighbours(mesh, NodeTets(mesh));
  Index checked = 0;
  for (Index v = 0; v < mesh.NumberOfPoints(); ++v)
  {
    if (prescribed[v] || distance[v] != 1)
      continue;
    Vec3 sum = { 0, 0, 0 };
    double weights = 0.0;
    for (const Index* w = neighbours.begin(v); w != neighbours.end(v); ++w)
      if (inner[*w] && Norm(given[*w]) > 0.0)
      {
        const double weight = 1.0 / Norm2(mesh.Point(*w) - mesh.Point(v));
        sum = sum + weight * given[*w];
        weights += weight;
      }
    ASSERT_GT(weights, 0.0);
    EXPECT_LT(Norm(bent[v] - (1.0 / weights) * sum), 1e-15);
    ++checked;
  }
  EXPECT_GT(checked, 20);
}

TEST(PseudoElastic, FitRigidMotionRecoversARotationAndRejectsAStretch)
{
  const TetMesh mesh = fixtures::KuhnCube(2);
  const auto R = Rotation({ 1, -1, 2 }, 1.2);
  std::vector<Vec3> x = mesh.GetPoints(), rigid, stretch;
  for (const Vec3& p : x)
  {
    rigid.push_back(Apply(R, p) + Vec3{ 1, 2, 3 } - p);
    stretch.push_back({ 0.1 * p[0], 0, 0 });
  }
  double misfit = 1;
  const RigidMotion motion = FitRigidMotion(x, rigid, misfit);
  EXPECT_FALSE(motion.IsTranslation);
  EXPECT_LT(misfit, 1e-14);
  for (int k = 0; k < 9; ++k)
    EXPECT_NEAR(motion.Rotation[k], R[k], 1e-14);
  FitRigidMotion(x, stretch, misfit);
  EXPECT_GT(misfit, 0.01);
  // a mirror image is no rigid motion
  std::vector<Vec3> mirror;
  for (const Vec3& p : x)
    mirror.push_back(Vec3{ -p[0], p[1], p[2] } - p);
  FitRigidMotion(x, mirror, misfit);
  EXPECT_GT(misfit, 0.1);
}

TEST(PseudoElastic, ParallelAssemblyGivesTheSameResultBitForBit)
{
  const TetMesh mesh = JitteredCube(6, 0.25);
  const std::vector<char> prescribed = Boundary(mesh);
  std::vector<Vec3> serial = Prescribe(mesh, prescribed, kBump), parallel = serial;
  MeshMotionOptions options = Options(2);
  ASSERT_TRUE(MoveMesh(mesh, prescribed, serial, options).Solve.Converged);
  StageContext context;
  context.ParallelFor = [](std::int64_t n, const std::function<void(std::int64_t, std::int64_t)>& body) {
    std::thread other(body, n / 3, n);
    body(0, n / 3);
    other.join();
  };
  ASSERT_TRUE(MoveMesh(mesh, prescribed, parallel, options, context).Solve.Converged);
  EXPECT_EQ(serial, parallel);
}

TEST(PseudoElastic, FailuresAreReportedNotHidden)
{
  const TetMesh mesh = JitteredCube(5, 0.2);
  const std::vector<char> prescribed = Boundary(mesh);
  std::vector<Vec3> d = Prescribe(mesh, prescribed, kBump);
  MeshMotionOptions options = Options(0);
  options.Solve.MaxIterations = 1;
  MeshMotionReport report = MoveMesh(mesh, prescribed, d, options);
  EXPECT_FALSE(report.Solve.Converged);
  EXPECT_EQ(report.Solve.Iterations, 1);
  EXPECT_NE(report.Solve.Error.find("did not converge"), std::string::npos) << report.Solve.Error;
  // abort between chunks
  options.Solve.MaxIterations = 1000;
  options.Solve.ChunkIterations = 1;
  StageContext aborting;
  aborting.Progress = [](double fraction) { return fraction < 0.2 + 1e-12; };
  report = MoveMesh(mesh, prescribed, d, options, aborting);
  EXPECT_TRUE(report.Solve.Aborted);
  EXPECT_FALSE(report.Solve.Converged);
  // nothing to solve: every node prescribed
  std::vector<char> all(mesh.NumberOfPoints(), 1);
  report = MoveMesh(mesh, all, d, Options(2));
  EXPECT_TRUE(report.Solve.Converged);
  EXPECT_EQ(report.Solve.FreeNodes, 0);
}

TEST(PseudoElastic, AHugeMotionInvertsTetsAndIsCounted)
{
  const TetMesh mesh = fixtures::CubeWithHole(12, 5.0 / 12, 7.0 / 12);
  const std::vector<char> prescribed = Boundary(mesh);
  std::vector<Vec3> d(mesh.NumberOfPoints(), { 0, 0, 0 });
  for (Index v = 0; v < mesh.NumberOfPoints(); ++v)
    if (prescribed[v] && mesh.IncidentTet(v) != kNoIndex && !OnOuterBox(mesh.Point(v)))
      d[v] = { 0.45, 0, 0 }; // through the wall
  const MeshMotionReport report = MoveMesh(mesh, prescribed, d, Options(2));
  ASSERT_TRUE(report.Solve.Converged);
  EXPECT_EQ(report.InvertedBefore, 0);
  EXPECT_GT(report.InvertedAfter, 0);
  EXPECT_EQ(report.InvertedAfter, CountInvertedTets(mesh, &d));
}

// Not a test: the measurements behind the Automatic threshold and the CG
// preconditioner. Run with
//   build-motion/bin/LocalRemeshCoreTests --gtest_also_run_disabled_tests --gtest_filter='*SolverTimings*'
TEST(PseudoElastic, DISABLED_SolverTimings)
{
  std::printf("| cube n | tets | free nodes | Direct s | CG+IC s (its) | CG+diagonal s (its) | CG+AMG s (its) | CG+IC 2 threads s | CG+diagonal 2 threads s | CG+AMG 2 threads s |\n");
  const ParallelForFunction twoThreads = [](std::int64_t n, const std::function<void(std::int64_t, std::int64_t)>& body) {
    std::thread other(body, n / 2, n);
    body(0, n / 2);
    other.join();
  };
  for (int n : { 4, 6, 8, 10, 12, 16, 20, 24, 32, 40, 56 })
  {
    const TetMesh mesh = JitteredCube(n, 0.2);
    const std::vector<char> prescribed = Boundary(mesh);
    auto time = [&](ElasticSolver solver, CGPreconditioner preconditioner, bool threads, int& iterations) {
      double best = 1e300;
      for (int round = 0; round < (n <= 12 ? 3 : 1); ++round)
      {
        std::vector<Vec3> d = Prescribe(mesh, prescribed, kBump);
        MeshMotionOptions options = Options(0, solver);
        options.Solve.Tolerance = 1e-8;
        options.Solve.Preconditioner = preconditioner;
        StageContext context;
        if (threads)
          context.ParallelFor = twoThreads;
        const auto start = std::chrono::steady_clock::now();
        const MeshMotionReport report = MoveMesh(mesh, prescribed, d, options, context);
        EXPECT_TRUE(report.Solve.Converged);
        iterations = report.Solve.Iterations;
        best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      }
      return best;
    };
    int itsIC = 0, itsDiag = 0, itsAMG = 0, none = 0;
    const double direct = n <= 12 ? time(ElasticSolver::Direct, CGPreconditioner::IncompleteCholesky, false, none) : NAN;
    const double ic = n <= 40 ? time(ElasticSolver::ConjugateGradient, CGPreconditioner::IncompleteCholesky, false, itsIC) : NAN;
    const double diag = time(ElasticSolver::ConjugateGradient, CGPreconditioner::Diagonal, false, itsDiag);
    const double amg = time(ElasticSolver::ConjugateGradient, CGPreconditioner::Multigrid, false, itsAMG);
    const double ic2 = n <= 40 ? time(ElasticSolver::ConjugateGradient, CGPreconditioner::IncompleteCholesky, true, none) : NAN;
    const double diag2 = time(ElasticSolver::ConjugateGradient, CGPreconditioner::Diagonal, true, none);
    const double amg2 = time(ElasticSolver::ConjugateGradient, CGPreconditioner::Multigrid, true, none);
    std::printf("| %d | %d | %d | %.4f | %.4f (%d) | %.4f (%d) | %.4f (%d) | %.4f | %.4f | %.4f |\n", n,
      mesh.NumberOfTets(), (n - 1) * (n - 1) * (n - 1), direct, ic, itsIC, diag, itsDiag, amg, itsAMG, ic2, diag2, amg2);
    std::fflush(stdout);
  }
}

