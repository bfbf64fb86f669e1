#include "Motion/Relaxation.h"

#include "Base/ThreadScratch.h"
#include "Quality/Predicates.h"
#include "Quality/QualityObjective.h"

#include <algorithm>

namespace localremesh
{
namespace
{
/// In `rated`: a tet's EAS at `position` not computed yet.
constexpr double kNotRated = -2.0;

// The EAS of the tet with node v at x (kInvalidTetQuality: not positive).
double Rate(const TetMesh& mesh, const std::vector<Vec3>& position, Index t, Index v, const Vec3& x)
{
  Vec3 p[4];
  const Tet& n = mesh.Nodes(t);
  for (int k = 0; k < 4; ++k)
  {
    p[k] = n[k] == v ? x : position[n[k]];
  }
  return TetObjective(Objective::EAS, p[0], p[1], p[2], p[3]);
}

// A sweep's state: the nodes at `Position`, and `Rated`, the EAS of tets
// there where known (kNotRated elsewhere).
struct Positions
{
  const TetMesh& Mesh;
  const NodeGraph& Graph;
  const std::vector<Vec3>& Position;
  std::vector<double>& Rated;
};

// Whether node v goes to its neighbours' mean (`to`): every tet at it stays
// positive and, unless one was not, their mean EAS rises and their least
// does not fall. `after` gets the EAS of v's tets at `to`.
bool Relaxed(const Positions& at, Index v, Vec3& to, std::vector<double>& after)
{
  const TetMesh& mesh = at.Mesh;
  const NodeGraph& graph = at.Graph;
  const std::vector<Vec3>& position = at.Position;
  const std::vector<double>& rated = at.Rated;
  to = { 0, 0, 0 };
  for (const Index* u = graph.Neighbours.begin(v); u != graph.Neighbours.end(v); ++u)
  {
    to = to + position[*u];
  }
  to = (1.0 / graph.Neighbours.Size(v)) * to;
  double sumBefore = 0.0, leastBefore = kAboveEveryObjective, sumAfter = 0.0, leastAfter = kAboveEveryObjective;
  bool valid = true;
  after.clear();
  for (const Index* t = graph.Tets.begin(v); t != graph.Tets.end(v); ++t)
  {
    const double q = Rate(mesh, position, *t, v, to);
    if (q == kInvalidTetQuality)
    {
      return false;
    }
    after.push_back(q);
    sumAfter += q;
    leastAfter = std::min(leastAfter, q);
    const double was = rated[*t] != kNotRated ? rated[*t] : Rate(mesh, position, *t, v, position[v]);
    valid = valid && was != kInvalidTetQuality;
    sumBefore += was;
    leastBefore = std::min(leastBefore, was);
  }
  return !valid || (sumAfter > sumBefore && leastAfter >= leastBefore);
}

// The free nodes at a tet the motion left poor (EAS below options.Below at
// the positions, and lower than before the motion), in node order, with a
// node; at.Rated gets each moved tet's EAS at the positions.
std::vector<Index> PoorNodes(const Positions& at, const std::vector<char>& fixed, const StageRun<RelaxationOptions>& run)
{
  const RelaxationOptions& options = run.Options;
  const TetMesh& mesh = at.Mesh;
  const std::vector<Vec3>& position = at.Position;
  std::vector<double>& rated = at.Rated;
  std::vector<char> poor(mesh.NumberOfSlots(), 0);
  RunParallel(run.Context.ParallelFor, mesh.NumberOfSlots(), [&](std::int64_t first, std::int64_t last) {
    for (Index t = Index(first); t < Index(last); ++t)
    {
      const Tet& n = mesh.Nodes(t);
      // (a tet the motion left where it was is not worth its two EAS: most of
      // them, where the motion is truncated)
      if (mesh.IsAlive(t) &&
        (position[n[0]] != mesh.Point(n[0]) || position[n[1]] != mesh.Point(n[1]) ||
          position[n[2]] != mesh.Point(n[2]) || position[n[3]] != mesh.Point(n[3])))
      {
        const double now = TetObjective(Objective::EAS, position[n[0]], position[n[1]], position[n[2]], position[n[3]]);
        rated[t] = now;
        // (a tet the motion did not degrade, a boundary layer's anisotropic
        // one at a fixed wall say, is as its mesher made it)
        poor[t] = now < options.Below &&
          now < TetObjective(Objective::EAS, mesh.Point(n[0]), mesh.Point(n[1]), mesh.Point(n[2]), mesh.Point(n[3]));
      }
    }
  });
  std::vector<char> candidate(mesh.NumberOfPoints(), 0);
  for (Index t = 0; t < mesh.NumberOfSlots(); ++t)
  {
    for (int k = 0; k < 4 && poor[t]; ++k)
    {
      const Index v = mesh.Nodes(t)[k];
      candidate[v] = !fixed[v];
    }
  }
  std::vector<Index> nodes;
  for (Index v = 0; v < mesh.NumberOfPoints(); ++v)
  {
    if (candidate[v] && at.Graph.Neighbours.Size(v) > 0)
    {
      nodes.push_back(v);
    }
  }
  return nodes;
}

// The node-order pass (each node decides on the positions its predecessors
// left), run as waves: a candidate's wave is one past the latest of its
// lower-numbered candidate neighbours'. Neighbours are never in one wave, a
// node's lower-numbered neighbours are all in earlier waves and its
// higher-numbered ones in later ones, so each wave runs in parallel and the
// result is the node-order pass's exactly, on any number of threads.
// `byWave` gets the nodes wave by wave; returns where each wave starts (and
// the end).
std::vector<std::int64_t> Waves(const TetMesh& mesh, const NodeLists& neighbours, const std::vector<Index>& nodes,
  std::vector<Index>& byWave)
{
  std::vector<int> wave(mesh.NumberOfPoints(), -1);
  int waves = 0;
  for (Index v : nodes)
  {
    int w = 0;
    for (const Index* u = neighbours.begin(v); u != neighbours.end(v) && *u < v; ++u)
    {
      w = std::max(w, wave[*u] + 1);
    }
    wave[v] = w;
    waves = std::max(waves, w + 1);
  }
  std::vector<std::int64_t> start(static_cast<std::size_t>(waves) + 1, 0);
  for (Index v : nodes)
  {
    ++start[wave[v] + 1];
  }
  for (int w = 0; w < waves; ++w)
  {
    start[w + 1] += start[w];
  }
  byWave.assign(nodes.size(), kNoIndex);
  std::vector<std::int64_t> next(start.begin(), start.end() - 1);
  for (Index v : nodes)
  {
    byWave[next[wave[v]]++] = v;
  }
  return start;
}
} // namespace

RelaxationReport RelaxPoorNodes(const TetMesh& mesh, const NodeGraph& graph, const std::vector<char>& fixed,
  std::vector<Vec3>& position, const StageRun<RelaxationOptions>& run)
{
  const RelaxationOptions& options = run.Options;
  RelaxationReport report;
  if (options.Below <= 0.0)
  {
    return report;
  }
  for (int sweep = 0; sweep < options.Sweeps; ++sweep)
  {
    // each tet's EAS at `position` once, kept up to date as nodes move: a
    // node's tets then cost one rating each, at its new place only
    std::vector<double> rated(mesh.NumberOfSlots(), kNotRated);
    const Positions at{ mesh, graph, position, rated };
    const std::vector<Index> nodes = PoorNodes(at, fixed, run);
    report.Candidates += static_cast<Index>(nodes.size());
    std::vector<Index> byWave;
    const std::vector<std::int64_t> start = Waves(mesh, graph.Neighbours, nodes, byWave);
    std::vector<char> relaxed(nodes.size(), 0);
    for (std::size_t w = 0; w + 1 < start.size(); ++w)
    {
      RunParallel(run.Context.ParallelFor, start[w + 1] - start[w], [&](std::int64_t first, std::int64_t last) {
        static const ScratchSlot<std::vector<double>> scratch;
        std::vector<double>& after = scratch.Get();
        for (std::int64_t k = start[w] + first; k < start[w] + last; ++k)
        {
          const Index v = byWave[k];
          Vec3 to;
          if (Relaxed(at, v, to, after))
          {
            position[v] = to;
            relaxed[k] = 1;
            const Index* t = graph.Tets.begin(v);
            for (std::size_t i = 0; i < after.size(); ++i)
            {
              rated[t[i]] = after[i];
            }
          }
        }
      });
    }
    const Index moved = static_cast<Index>(std::count(relaxed.begin(), relaxed.end(), 1));
    report.Moved += moved;
    if (moved == 0)
    {
      break;
    }
  }
  return report;
}
} // namespace localremesh
