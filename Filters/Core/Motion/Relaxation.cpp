#include "Motion/Relaxation.h"

#include "Base/ThreadScratch.h"
#include "Quality/Predicates.h"
#include "Quality/QualityObjective.h"

#include <algorithm>

namespace localremesh
{
namespace
{
// The tets of a star with node v at x: their summed and least EAS, false when
// one is not positive.
bool StarQuality(const TetMesh& mesh, const std::vector<Vec3>& position, const std::vector<Index>& star, Index v,
  const Vec3& x, double& sum, double& least)
{
  sum = 0.0;
  least = kAboveEveryObjective;
  for (Index t : star)
  {
    Vec3 p[4];
    const Tet& n = mesh.Nodes(t);
    for (int k = 0; k < 4; ++k)
    {
      p[k] = n[k] == v ? x : position[n[k]];
    }
    if (Orient3D(p[0], p[1], p[2], p[3]) <= 0)
    {
      return false;
    }
    const double q = TetObjective(Objective::EAS, p[0], p[1], p[2], p[3]);
    sum += q;
    least = std::min(least, q);
  }
  return true;
}
// Whether node v goes to its neighbours' mean (`to`): every tet at it stays
// positive and, unless one was not, their mean EAS rises and their least
// does not fall.
bool Relaxed(const TetMesh& mesh, const NodeLists& neighbours, const std::vector<Vec3>& position, Index v, Vec3& to)
{
  static const ScratchSlot<std::pair<std::vector<Index>, std::vector<char>>> scratch;
  auto& [star, mark] = scratch.Get(); // (mark: all 0 between uses)
  mark.resize(mesh.NumberOfSlots(), 0);
  to = { 0, 0, 0 };
  for (const Index* u = neighbours.begin(v); u != neighbours.end(v); ++u)
  {
    to = to + position[*u];
  }
  to = (1.0 / neighbours.Size(v)) * to;
  mesh.VertexStar(v, star, mark);
  double sumBefore, leastBefore, sumAfter, leastAfter;
  const bool valid = StarQuality(mesh, position, star, v, position[v], sumBefore, leastBefore);
  return StarQuality(mesh, position, star, v, to, sumAfter, leastAfter) &&
    (!valid || (sumAfter > sumBefore && leastAfter >= leastBefore));
}
} // namespace

RelaxationReport RelaxPoorNodes(const TetMesh& mesh, const NodeLists& neighbours, const std::vector<char>& fixed,
  std::vector<Vec3>& position, const RelaxationOptions& options)
{
  RelaxationReport report;
  if (options.Below <= 0.0)
  {
    return report;
  }
  for (int sweep = 0; sweep < options.Sweeps; ++sweep)
  {
    // the nodes at a tet the motion left poor, found in parallel
    std::vector<char> poor(mesh.NumberOfSlots(), 0);
    RunParallel(options.ParallelFor, mesh.NumberOfSlots(), [&](std::int64_t first, std::int64_t last) {
      for (Index t = Index(first); t < Index(last); ++t)
      {
        const Tet& n = mesh.Nodes(t);
        // (a tet the motion left where it was is not worth its two EAS: most of
        // them, where the motion is truncated)
        if (mesh.IsAlive(t) &&
          (position[n[0]] != mesh.Point(n[0]) || position[n[1]] != mesh.Point(n[1]) ||
            position[n[2]] != mesh.Point(n[2]) || position[n[3]] != mesh.Point(n[3])))
        {
          const double now =
            TetObjective(Objective::EAS, position[n[0]], position[n[1]], position[n[2]], position[n[3]]);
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
      if (candidate[v] && neighbours.Size(v) > 0)
      {
        nodes.push_back(v);
      }
    }
    report.Candidates += static_cast<Index>(nodes.size());
    // Each candidate's move decided in parallel on the positions before the
    // sweep, then applied in node order; a node with a neighbour that moved
    // before it is decided again there. Its star is its neighbours' (and its
    // own) positions, so this is the node-order pass exactly, on any number of
    // threads.
    std::vector<Vec3> target(nodes.size());
    std::vector<char> decided(nodes.size(), 0);
    RunParallel(options.ParallelFor, static_cast<std::int64_t>(nodes.size()), [&](std::int64_t first, std::int64_t last) {
      for (std::int64_t k = first; k < last; ++k)
      {
        decided[k] = Relaxed(mesh, neighbours, position, nodes[k], target[k]);
      }
    });
    std::vector<char> movedNow(mesh.NumberOfPoints(), 0);
    Index moved = 0;
    for (std::size_t k = 0; k < nodes.size(); ++k)
    {
      const Index v = nodes[k];
      bool stale = false;
      for (const Index* u = neighbours.begin(v); u != neighbours.end(v) && !stale; ++u)
      {
        stale = movedNow[*u];
      }
      if (stale)
      {
        decided[k] = Relaxed(mesh, neighbours, position, v, target[k]);
      }
      if (decided[k])
      {
        position[v] = target[k];
        movedNow[v] = 1;
        ++moved;
      }
    }
    report.Moved += moved;
    if (moved == 0)
    {
      break;
    }
  }
  return report;
}
} // namespace localremesh
