#include "Motion/MeshMotion.h"

#include "Base/Stopwatch.h"
#include "Motion/NodeGraph.h"
#include "Quality/Predicates.h"

#include <atomic>

namespace localremesh
{
std::vector<char> PrescribedNodes(const TetMesh& mesh, const MeshLocks& locks)
{
  std::vector<char> prescribed(locks.LockedPoints.begin(), locks.LockedPoints.end());
  prescribed.resize(mesh.NumberOfPoints(), 0);
  for (Index v = 0; v < mesh.NumberOfPoints(); ++v)
  {
    prescribed[v] = prescribed[v] || mesh.IncidentTet(v) == kNoIndex;
  }
  return prescribed;
}

void Accumulate(MeshMotionReport& sum, const MeshMotionReport& part)
{
  const PseudoElasticReport earlier = sum.Solve;
  sum.Solve = part.Solve;
  sum.Solve.Iterations += earlier.Iterations;
  sum.Solve.AssemblySeconds += earlier.AssemblySeconds;
  sum.Solve.SetupSeconds += earlier.SetupSeconds;
  sum.Solve.SolveSeconds += earlier.SolveSeconds;
  sum.Relaxation.Candidates += part.Relaxation.Candidates;
  sum.Relaxation.Moved += part.Relaxation.Moved;
  sum.InvertedAfter = part.InvertedAfter;
  sum.GraphSeconds += part.GraphSeconds;
  sum.LayersSeconds += part.LayersSeconds;
  sum.RelaxationSeconds += part.RelaxationSeconds;
  sum.CheckSeconds += part.CheckSeconds;
}

Vec3 MovedPoint(const TetMesh& mesh, const std::vector<Vec3>& displacement, Index v)
{
  const Vec3& x = mesh.Point(v);
  const Vec3& d = displacement[v];
  return { x[0] + d[0], x[1] + d[1], x[2] + d[2] };
}

Index CountInvertedTets(const TetMesh& mesh, const std::vector<Vec3>* displacement,
  const ParallelForFunction& parallelFor)
{
  std::atomic<Index> inverted(0);
  auto body = [&](std::int64_t first, std::int64_t last) {
    Index count = 0;
    for (Index t = static_cast<Index>(first); t < static_cast<Index>(last); ++t)
    {
      if (!mesh.IsAlive(t))
      {
        continue;
      }
      Vec3 p[4];
      for (int k = 0; k < 4; ++k)
      {
        const Index v = mesh.Nodes(t)[k];
        p[k] = displacement ? MovedPoint(mesh, *displacement, v) : mesh.Point(v);
      }
      count += Orient3D(p[0], p[1], p[2], p[3]) <= 0;
    }
    inverted += count;
  };
  RunParallel(parallelFor, mesh.NumberOfSlots(), body);
  return inverted;
}

MeshMotionReport MoveMesh(const TetMesh& mesh, std::vector<char> prescribed, std::vector<Vec3>& displacement,
  const MeshMotionOptions& options, const StageContext& context)
{
  MeshMotionReport report;
  Stopwatch clock;
  report.InvertedBefore = CountInvertedTets(mesh, nullptr, context.ParallelFor);
  report.CheckSeconds = clock.Lap();
  const NodeGraph graph(mesh, context.ParallelFor);
  report.GraphSeconds = clock.Lap();
  // the reach from the moving boundary itself (its rigid layers would widen its extent)
  report.Reach = HoldBeyondReach(mesh, graph.Neighbours, options.Reach, prescribed, displacement);
  if (options.RigidLayers > 0)
  {
    report.Layers = AddRigidLayers(mesh, graph.Neighbours, options.RigidLayers, prescribed, displacement);
  }
  report.LayersSeconds = clock.Lap();
  report.Solve = SolvePseudoElastic(mesh, graph, prescribed, displacement, { options.Solve, context });
  clock.Lap();
  if (report.Solve.Converged && options.Relaxation.Below > 0.0)
  {
    std::vector<Vec3> position(mesh.NumberOfPoints());
    for (Index v = 0; v < mesh.NumberOfPoints(); ++v)
    {
      position[v] = MovedPoint(mesh, displacement, v);
    }
    report.Relaxation = RelaxPoorNodes(mesh, graph, prescribed, position, { options.Relaxation, context });
    for (Index v = 0; v < mesh.NumberOfPoints(); ++v)
    {
      if (position[v] != MovedPoint(mesh, displacement, v))
      {
        displacement[v] = position[v] - mesh.Point(v);
      }
    }
  }
  report.RelaxationSeconds = clock.Lap();
  if (report.Solve.Converged)
  {
    report.InvertedAfter = CountInvertedTets(mesh, &displacement, context.ParallelFor);
  }
  report.CheckSeconds += clock.Lap();
  return report;
}
} // namespace localremesh
