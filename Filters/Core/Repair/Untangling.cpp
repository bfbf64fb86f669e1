#include "Repair/Untangling.h"

#include "Base/ThreadScratch.h"
#include "Mesh/TetLocation.h"
#include "Mesh/TetOrientation.h"
#include "Quality/Predicates.h"
#include "Repair/CavityStar.h"
#include "Repair/NodePlacement.h"
#include "Repair/StarKernel.h"

#include <algorithm>
#include <iterator>
#include <limits>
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
/// programmes solved for one order of them, at most: a region this budget
/// cannot untangle is left to the passes after (whose flips and repairs change
/// it) and to the refill, so that a hopeless tangle costs seconds.
constexpr std::size_t kMostSweptNodes = 128;
constexpr int kMostKernelSolves = 256;
/// Orders of the region's nodes swept (each from the mesh as it is): rotated
/// and reversed.
constexpr int kSweepOrders = 6;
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

/// The tangled region of tet t: the inverted tets reached from it through
/// their free nodes (at most kMostTangledTets), and those nodes (`free`).
std::vector<Index> TangledRegion(const TetMesh& mesh, Index t, const LockedFaceSet& locked, std::vector<Index>& free)
{
  std::vector<Index> region = { t };
  free.clear();
  for (std::size_t i = 0; i < region.size() && region.size() < kMostTangledTets; ++i)
  {
    for (Index v : mesh.Nodes(region[i]))
    {
      if (locked.IsLockedPoint(v) || std::find(free.begin(), free.end(), v) != free.end())
      {
        continue;
      }
      free.push_back(v);
      for (Index s : StarOf(mesh, v))
      {
        if (!IsPositiveTet(mesh, s) && std::find(region.begin(), region.end(), s) == region.end())
        {
          region.push_back(s);
        }
      }
    }
  }
  return region;
}

/// `nodes` and the free nodes that share an edge with them (at most kMostSweptNodes).
std::vector<Index> WithRing(const TetMesh& mesh, const std::vector<Index>& nodes, const LockedFaceSet& locked)
{
  std::vector<Index> ring = nodes;
  for (Index v : nodes)
  {
    for (Index s : StarOf(mesh, v))
    {
      for (Index w : mesh.Nodes(s))
      {
        if (ring.size() < kMostSweptNodes && !locked.IsLockedPoint(w) &&
          std::find(ring.begin(), ring.end(), w) == ring.end())
        {
          ring.push_back(w);
        }
      }
    }
  }
  return ring;
}

/// The refill of the tets around `nodes` (the cavity) from a new node at the
/// best point of its boundary's kernel; false when a locked face lies inside
/// the cavity, a node inside it is locked, or the kernel is empty.
bool PlanRefill(const TetMesh& mesh, const std::vector<Index>& nodes, const LockedFaceSet& locked,
  Objective objective, RepairPlan& plan)
{
  plan = RepairPlan();
  plan.Kind = EditKind::Refilled;
  plan.Moves = true;
  for (Index v : nodes)
  {
    const std::vector<Index> star = StarOf(mesh, v);
    plan.Cavity.insert(plan.Cavity.end(), star.begin(), star.end());
  }
  SortUnique(plan.Cavity);
  std::vector<Index> boundaryNodes, cavityNodes;
  for (Index s : plan.Cavity)
  {
    const Tet& n = mesh.Nodes(s);
    cavityNodes.insert(cavityNodes.end(), n.begin(), n.end());
    for (int f = 0; f < 4; ++f)
    {
      const Index across = mesh.Neighbour(s, f);
      const bool inside = across != kNoIndex && std::binary_search(plan.Cavity.begin(), plan.Cavity.end(), across);
      if (inside && locked.IsLockedFace(FaceKey(n, f)))
      {
        return false;
      }
      for (int k = 0; k < 4 && !inside; ++k)
      {
        if (k != f)
        {
          boundaryNodes.push_back(n[k]);
        }
      }
    }
  }
  SortUnique(boundaryNodes);
  SortUnique(cavityNodes);
  // the nodes inside the cavity go (every one of them: none may stay unused)
  std::set_difference(cavityNodes.begin(), cavityNodes.end(), boundaryNodes.begin(), boundaryNodes.end(),
    std::back_inserter(plan.Deleted));
  if (std::any_of(plan.Deleted.begin(), plan.Deleted.end(), [&](Index v) { return locked.IsLockedPoint(v); }))
  {
    return false;
  }
  std::vector<Tet> tets;
  std::vector<Index> parents;
  std::vector<CavityFace> dropped;
  StarTets(mesh, CavityBoundary(mesh, plan.Cavity), kNewNode, tets, parents, dropped);
  StarCorners star;
  star.Gather(mesh, tets, kNewNode);
  Vec3 from = { 0, 0, 0 };
  for (Index v : boundaryNodes)
  {
    from = from + (1.0 / boundaryNodes.size()) * mesh.Point(v);
  }
  const double reach = star.Reach(from);
  if (DeepestKernelPoint(star, from, reach, plan.Position) <= kThinnestKernel * reach ||
    BestPosition(star, objective, plan.Position) == kInvalidTetQuality)
  {
    return false;
  }
  plan.Source = SourceIn(mesh, NodesOf(mesh, plan.Cavity), plan.Position);
  return true;
}
} // namespace

std::vector<RepairPlan> RefillPlans(const TetMesh& mesh, Index t, const LockedFaceSet& locked, Objective objective)
{
  std::vector<Index> free;
  TangledRegion(mesh, t, locked, free);
  std::vector<RepairPlan> plans;
  RepairPlan plan;
  if (!free.empty() && PlanRefill(mesh, free, locked, objective, plan))
  {
    plans.push_back(std::move(plan));
  }
  // with the ring: a larger cavity, whose boundary lies further from the tangle
  if (!free.empty() && PlanRefill(mesh, WithRing(mesh, free, locked), locked, objective, plan))
  {
    plans.push_back(std::move(plan));
  }
  return plans;
}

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
    plan.Kind = EditKind::Relocation;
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
  std::vector<Index> tangled;
  moves.Region = TangledRegion(mesh, t, locked, tangled);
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
  // A state's score over the tets around `nodes`: how many are not positive,
  // or kRefused when one that was positive is not (never made).
  constexpr int kRefused = std::numeric_limits<int>::max();
  const auto score = [&](const std::vector<Index>& nodes) {
    std::vector<Index> cavity;
    for (Index v : nodes)
    {
      cavity.insert(cavity.end(), starOf(v).begin(), starOf(v).end());
    }
    SortUnique(cavity);
    int count = 0;
    for (Index s : cavity)
    {
      const Tet& n = mesh.Nodes(s);
      const bool now = Orient3D(point(n[0]), point(n[1]), point(n[2]), point(n[3])) > 0;
      if (!now && IsPositiveTet(mesh, s))
      {
        return kRefused;
      }
      count += !now;
    }
    return count;
  };
  StarCorners star;
  int solves = 0;
  // Sweeps keep the best state seen: raising each star's least distance in
  // turn does not lower the count at every sweep.
  const auto sweep = [&](const std::vector<Index>& nodes) {
    int fewest = score(nodes);
    std::unordered_map<Index, Vec3> best = moved;
    for (int pass = 0; pass < kUntangleSweeps && fewest > 0; ++pass)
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
      const int count = score(nodes);
      if (count < fewest)
      {
        fewest = count;
        best = moved;
      }
      if (!gained)
      {
        break;
      }
    }
    moved = std::move(best);
    return fewest;
  };
  // The order of the sweep matters (seen: a 12-tet tangle left with 0 or with
  // 9 by the order its nodes were gathered in): a few orders, the best kept.
  std::unordered_map<Index, Vec3> chosen;
  int fewest = kRefused;
  const std::vector<Index> ring = WithRing(mesh, tangled, locked);
  for (int order = 0; order < kSweepOrders && fewest > 0; ++order)
  {
    moved.clear();
    solves = 0;
    std::vector<Index> nodes = tangled;
    std::rotate(nodes.begin(), nodes.begin() + order / 2 * 2 * nodes.size() / kSweepOrders, nodes.end());
    if (order % 2)
    {
      std::reverse(nodes.begin(), nodes.end());
    }
    if (sweep(nodes) > 0)
    {
      // with the ring: the free nodes sharing an edge with the region's
      nodes.insert(nodes.end(), ring.begin() + tangled.size(), ring.end());
      sweep(nodes);
    }
    const int left = score(ring); // (one measure for every order)
    if (!moved.empty() && left < fewest)
    {
      fewest = left;
      chosen = moved;
    }
  }
  moved = std::move(chosen);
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
  for (Index s : moves.Cavity)
  {
    const Tet& n = mesh.Nodes(s);
    moves.InvertedBefore += !IsPositiveTet(mesh, s);
    moves.InvertedAfter += Orient3D(point(n[0]), point(n[1]), point(n[2]), point(n[3])) <= 0;
  }
  if (score(movedNodes) == kRefused || moves.InvertedAfter >= moves.InvertedBefore)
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
