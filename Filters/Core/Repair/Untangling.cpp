#include "Repair/Untangling.h"

#include "Base/ThreadScratch.h"
#include "Mesh/TetLocation.h"
#include "Quality/Predicates.h"
#include "Repair/NodePlacement.h"
#include "Repair/StarKernel.h"

#include <algorithm>
#include <unordered_map>

namespace localremesh
{
namespace
{
/// Inverted tets gathered into one region, at most (a tangle larger than this
/// is left to the later passes, piece by piece).
constexpr std::size_t kMostTangledTets = 64;
/// Sweeps over the region's nodes, at most, for each of the two node sets.
constexpr int kUntangleSweeps = 8;
/// Nodes swept, at most (the region's first, then its ring), and kernel
/// programmes solved for one region, at most: a region this budget cannot
/// untangle is left to the passes after (whose flips and repairs change it),
/// instead of costing minutes (seen: a step of a fast oscillation, over 9
/// minutes in these programmes before the budget).
constexpr std::size_t kMostSweptNodes = 48;
constexpr int kMostKernelSolves = 256;
/// A kernel thinner than this, relative to its star's reach, counts as empty:
/// the exact orientation test would be at the mercy of rounding there.
constexpr double kThinnestKernel = 1e-9;

/// The live tets with node v, sorted.
std::vector<Index> StarOf(const TetMesh& mesh, Index v)
{
  static const ScratchSlot<std::vector<char>> markSlot;
  auto& mark = markSlot.Get(); // all 0 between uses
  mark.resize(mesh.NumberOfSlots(), 0);
  std::vector<Index> star;
  mesh.VertexStar(v, star, mark);
  std::sort(star.begin(), star.end());
  return star;
}

std::vector<Tet> NodesOf(const TetMesh& mesh, const std::vector<Index>& slots)
{
  std::vector<Tet> tets;
  tets.reserve(slots.size());
  for (Index s : slots)
  {
    tets.push_back(mesh.Nodes(s));
  }
  return tets;
}

/// x's point data from the tets of the mesh as they are.
PointSource SourceIn(const TetMesh& mesh, const std::vector<Tet>& tets, const Vec3& x)
{
  return InTet(mesh, tets[ContainingTet(mesh, tets, x)], x);
}
} // namespace

std::vector<RepairPlan> UntanglePlans(const TetMesh& mesh, Index t, const LockedFaceSet& locked, Objective objective)
{
  std::vector<RepairPlan> plans;
  for (Index v : mesh.Nodes(t))
  {
    if (locked.IsLockedPoint(v))
    {
      continue;
    }
    RepairPlan plan;
    plan.Kind = RepairKind::Relocation;
    plan.Cavity = StarOf(mesh, v);
    plan.Centre = v;
    plan.Moves = true;
    const std::vector<Tet> tets = NodesOf(mesh, plan.Cavity);
    StarCorners star;
    star.Gather(mesh, tets, v);
    const double reach = star.Reach(mesh.Point(v));
    if (DeepestKernelPoint(star, mesh.Point(v), reach, plan.Position) <= kThinnestKernel * reach ||
      BestPosition(star, objective, plan.Position) == kInvalidTetQuality)
    {
      continue;
    }
    plan.Source = SourceIn(mesh, tets, plan.Position);
    plans.push_back(std::move(plan));
  }
  return plans;
}

bool PlanClusterUntangle(const TetMesh& mesh, Index t, const LockedFaceSet& locked, Objective objective,
  NodeMoves& moves)
{
  moves = NodeMoves();
  int solves = 0;
  const auto positive = [&mesh](const Tet& n, const auto& point) {
    return Orient3D(point(n[0]), point(n[1]), point(n[2]), point(n[3])) > 0;
  };
  const auto meshPoint = [&mesh](Index v) -> const Vec3& { return mesh.Point(v); };
  // The region: inverted tets reached from t through their free nodes.
  std::vector<Index>& region = moves.Region;
  region = { t };
  std::vector<Index> tangled;
  for (std::size_t i = 0; i < region.size() && region.size() < kMostTangledTets; ++i)
  {
    for (Index v : mesh.Nodes(region[i]))
    {
      if (locked.IsLockedPoint(v) || std::find(tangled.begin(), tangled.end(), v) != tangled.end())
      {
        continue;
      }
      tangled.push_back(v);
      for (Index s : StarOf(mesh, v))
      {
        if (!positive(mesh.Nodes(s), meshPoint) && std::find(region.begin(), region.end(), s) == region.end())
        {
          region.push_back(s);
        }
      }
    }
  }
  if (tangled.empty())
  {
    return false;
  }
  // Each node's star, by connectivity (fixed), and where the nodes are now.
  std::unordered_map<Index, std::vector<Index>> stars;
  std::unordered_map<Index, Vec3> moved;
  const auto point = [&](Index v) -> const Vec3& {
    const auto at = moved.find(v);
    return at == moved.end() ? mesh.Point(v) : at->second;
  };
  const auto starOf = [&](Index v) -> const std::vector<Index>& {
    auto at = stars.find(v);
    return at != stars.end() ? at->second : stars.emplace(v, StarOf(mesh, v)).first->second;
  };
  const auto inverted = [&](const std::vector<Index>& nodes) {
    std::vector<Index> cavity;
    for (Index v : nodes)
    {
      cavity.insert(cavity.end(), starOf(v).begin(), starOf(v).end());
    }
    SortUnique(cavity);
    return int(std::count_if(
      cavity.begin(), cavity.end(), [&](Index s) { return !positive(mesh.Nodes(s), point); }));
  };
  StarCorners star;
  const auto sweep = [&](const std::vector<Index>& nodes) {
    for (int pass = 0; pass < kUntangleSweeps && inverted(nodes) > 0; ++pass)
    {
      bool gained = false;
      for (Index v : nodes)
      {
        star.Gather(NodesOf(mesh, starOf(v)), v, point);
        const Vec3 from = point(v);
        const double now = KernelDepth(star, from);
        Vec3 x;
        if (now <= 0.0 && solves++ < kMostKernelSolves && DeepestKernelPoint(star, from, star.Reach(from), x) > now)
        {
          moved[v] = x;
          gained = true;
        }
      }
      if (!gained)
      {
        break;
      }
    }
  };
  std::vector<Index> nodes = tangled;
  sweep(nodes);
  if (inverted(nodes) > 0)
  {
    // the ring: free nodes sharing an edge with the region's, swept with them
    for (Index v : tangled)
    {
      for (Index s : starOf(v))
      {
        for (Index w : mesh.Nodes(s))
        {
          if (nodes.size() < kMostSweptNodes && !locked.IsLockedPoint(w) &&
            std::find(nodes.begin(), nodes.end(), w) == nodes.end())
          {
            nodes.push_back(w);
          }
        }
      }
    }
    sweep(nodes);
  }
  if (moved.empty())
  {
    return false;
  }
  // Each moved node whose star is untangled now, placed for quality within it.
  for (auto& [v, x] : moved)
  {
    star.Gather(NodesOf(mesh, starOf(v)), v, point);
    Vec3 best = x;
    if (BestPosition(star, objective, best) != kInvalidTetQuality)
    {
      x = best;
    }
  }
  std::vector<Index> movedNodes;
  for (const auto& entry : moved)
  {
    movedNodes.push_back(entry.first);
  }
  std::sort(movedNodes.begin(), movedNodes.end());
  for (Index v : movedNodes)
  {
    moves.Cavity.insert(moves.Cavity.end(), starOf(v).begin(), starOf(v).end());
  }
  SortUnique(moves.Cavity);
  bool creates = false; // a positive tet made inverted or flat: never
  for (Index s : moves.Cavity)
  {
    const bool before = positive(mesh.Nodes(s), meshPoint), after = positive(mesh.Nodes(s), point);
    moves.InvertedBefore += !before;
    moves.InvertedAfter += !after;
    creates = creates || (before && !after);
  }
  if (creates || moves.InvertedAfter >= moves.InvertedBefore)
  {
    return false;
  }
  for (Index v : movedNodes)
  {
    moves.Nodes.push_back(v);
    moves.Positions.push_back(moved[v]);
    moves.Sources.push_back(SourceIn(mesh, NodesOf(mesh, starOf(v)), moved[v]));
  }
  return true;
}

std::vector<Index> ApplyNodeMoves(TetMesh& mesh, const NodeMoves& moves)
{
  const std::vector<Index> slots = mesh.ReplaceTets(moves.Cavity, NodesOf(mesh, moves.Cavity));
  if (!slots.empty())
  {
    for (std::size_t i = 0; i < moves.Nodes.size(); ++i)
    {
      mesh.SetPoint(moves.Nodes[i], moves.Positions[i]);
    }
  }
  return slots;
}
} // namespace localremesh
