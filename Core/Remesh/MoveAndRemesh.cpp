#include "Remesh/MoveAndRemesh.h"

#include "Base/Stopwatch.h"

#include <algorithm>

namespace localremesh
{
namespace
{
// The step's motion as parts of it: where a node is after `done` of `total`
// parts. Prescribed nodes go straight from their start x0 to x0 + d done/total
// (x0 + d exactly at the end, as Pseudo-Elastic Deform puts them); nodes in no
// tet stay; free nodes take `scale` of a solved motion `rest`.
struct StepParts
{
  const TetMesh& Mesh;
  const std::vector<char>& Prescribed;
  const std::vector<Vec3>& Start;
  const std::vector<Vec3>& Displacement;
  int Total;

  bool IsPrescribed(Index v) const { return v < Index(this->Prescribed.size()) && this->Prescribed[v]; }
  bool IsFixed(Index v) const { return this->IsPrescribed(v) || this->Mesh.IncidentTet(v) == kNoIndex; }

  Vec3 FixedAt(Index v, int done) const
  {
    if (!this->IsPrescribed(v))
    {
      return this->Mesh.Point(v);
    }
    const Vec3& x0 = this->Start[v];
    const Vec3& d = this->Displacement[v];
    return done == this->Total ? x0 + d : x0 + (double(done) / double(this->Total)) * d;
  }

  /// Every node's motion from part `from` to part `to` (`rest` empty: the
  /// free nodes' zero). A prescribed node's is (to - from) / Total of its d:
  /// all of d in one part, bit for bit.
  std::vector<Vec3> Motion(const std::vector<Vec3>& rest, double scale, int from, int to) const
  {
    std::vector<Vec3> motion(this->Mesh.NumberOfPoints(), Vec3{ 0, 0, 0 });
    for (Index v = 0; v < this->Mesh.NumberOfPoints(); ++v)
    {
      if (this->IsPrescribed(v))
      {
        motion[v] = (double(to - from) / double(this->Total)) * this->Displacement[v];
      }
      else if (!this->IsFixed(v) && !rest.empty())
      {
        motion[v] = scale * rest[v];
      }
    }
    return motion;
  }
};

// An identity event (the node's own data) for every input node the step
// moved, so that it counts as moved (the writer skips the ones a repair
// deleted since).
std::vector<PointEvent> MovedByTheStep(const TetMesh& mesh, const std::vector<Vec3>& start, Index inputNodes)
{
  std::vector<PointEvent> moved;
  for (Index v = 0; v < inputNodes; ++v)
  {
    if (mesh.Point(v) != start[v])
    {
      PointEvent e{ v, {} };
      e.Source.Nodes[0] = v;
      e.Source.Weights[0] = 1.0;
      e.Source.Size = 1;
      moved.push_back(e);
    }
  }
  return moved;
}

void Add(LocalRemeshReport& sum, LocalRemeshReport&& part, bool first)
{
  AddRemovalCounts(sum, part, first);
  if (first)
  {
    sum.Before = part.Before;
  }
  sum.After = part.After;
  sum.Iterations += part.Iterations;
  sum.Size.Splits += part.Size.Splits;
  sum.Size.Collapses += part.Size.Collapses;
  sum.Size.LongLeft = part.Size.LongLeft;
  sum.Size.ShortLeft = part.Size.ShortLeft;
  sum.ReconnectSeconds += part.ReconnectSeconds;
  sum.RemoveSeconds += part.RemoveSeconds;
  sum.SizeSeconds += part.SizeSeconds;
  sum.Aborted = sum.Aborted || part.Aborted;
}
} // namespace

MoveAndRemeshReport MoveAndRemesh(TrackedMesh& tracked, std::vector<double>& size, const StepMotion& step,
  const MoveAndRemeshOptions& options, const StageContext& context)
{
  const std::vector<char>& prescribed = step.Prescribed;
  const std::vector<Vec3>& displacement = step.Displacement;
  MoveAndRemeshReport report;
  TetMesh& mesh = tracked.Mesh;
  const std::size_t firstEvent = tracked.Events.size();
  const Index inputNodes = mesh.NumberOfPoints();
  const std::vector<Vec3> start = mesh.GetPoints();
  const bool automatic = options.Substeps == kAutomaticSubsteps;
  const int total = automatic ? kMostSubsteps : std::clamp(options.Substeps, 1, kMostSubsteps);
  const ParallelForFunction& parallelFor = context.ParallelFor;
  const StepParts parts{ mesh, prescribed, start, displacement, total };
  for (int done = 0; done < total && !report.Remesh.Aborted;)
  {
    const Stopwatch motionClock;
    // the rest of the step (automatic) or the next part, solved on the mesh as it is now
    int part = automatic ? total - done : 1;
    std::vector<char> fixed(mesh.NumberOfPoints());
    for (Index v = 0; v < mesh.NumberOfPoints(); ++v)
    {
      fixed[v] = parts.IsFixed(v);
    }
    std::vector<Vec3> rest = parts.Motion({}, 0.0, done, done + part);
    const MeshMotionReport motion = MoveMesh(mesh, fixed, rest, options.Motion, context.ParallelOnly());
    if (report.Substeps == 0)
    {
      report.Motion = motion;
    }
    else
    {
      Accumulate(report.Motion, motion);
    }
    if (!motion.Solve.Converged || motion.Solve.Aborted)
    {
      report.Remesh.Aborted = motion.Solve.Aborted;
      break;
    }
    // Linear elasticity on a fixed mesh: a fraction of the boundary motion
    // moves every node by that fraction of the solution (and of the
    // relaxation, which is not linear: the inversion test below is exact).
    std::vector<Vec3> move = parts.Motion(rest, 1.0, done, done + part);
    Index inverted = motion.InvertedAfter;
    while (automatic && part > 1 && inverted > motion.InvertedBefore)
    {
      part = (part + 1) / 2;
      move = parts.Motion(rest, double(part) / double(total - done), done, done + part);
      inverted = CountInvertedTets(mesh, &move, parallelFor);
    }
    for (Index v = 0; v < mesh.NumberOfPoints(); ++v)
    {
      mesh.SetPoint(v, fixed[v] ? parts.FixedAt(v, done + part) : MovedPoint(mesh, move, v));
    }
    report.InvertedByMotion += std::max<Index>(inverted - motion.InvertedBefore, 0);
    report.MotionSeconds += motionClock.Seconds();

    const StageContext remesh = context.Part(double(done) / total, double(done + part) / total);
    Add(report.Remesh, RunLocalRemesh(tracked, size, options.Remesh, remesh), report.Substeps == 0);
    done += part;
    ++report.Substeps;
  }
  const std::vector<PointEvent> moved = MovedByTheStep(mesh, start, inputNodes);
  tracked.Events.insert(tracked.Events.begin() + firstEvent, moved.begin(), moved.end());
  return report;
}
} // namespace localremesh
