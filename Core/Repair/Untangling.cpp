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
  CavityEdit refill;
  std::vector<CavityFace> dropped;
  StarTets(mesh, CavityBoundary(mesh, plan.Cavity), kNewNode, refill, dropped);
  const std::vector<Tet>& tets = refill.Added;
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

namespace
{
// The several-node untangling of one tangled region: its free nodes (then
// with the ring around them) moved in turn each to the deepest point of its
// own star, in a few orders, the best kept, then placed for quality.
class ClusterUntangler
{
public:
  /// A state's score: kRefused when a tet that was positive is not (never made).
  static constexpr int kRefused = std::numeric_limits<int>::max();

  explicit ClusterUntangler(const TetMesh& mesh)
    : Mesh(mesh)
  {
  }

  // The sweeps in kSweepOrders orders of `tangled` (then with `ring` when
  // they leave tets inverted); the moves of the order that leaves the fewest
  // inverted tets around `ring` kept. False when no order moved a node.
  bool BestOrder(const std::vector<Index>& tangled, const std::vector<Index>& ring)
  {
    // (seen: a 12-tet tangle left with 0 or with 9 by the order its nodes were gathered in)
    std::unordered_map<Index, Vec3> chosen;
    int fewest = kRefused;
    for (int order = 0; order < kSweepOrders && fewest > 0; ++order)
    {
      this->Moved.clear();
      this->Solves = 0;
      std::vector<Index> nodes = tangled;
      std::rotate(nodes.begin(), nodes.begin() + order / 2 * 2 * nodes.size() / kSweepOrders, nodes.end());
      if (order % 2)
      {
        std::reverse(nodes.begin(), nodes.end());
      }
      if (this->Sweep(nodes) > 0)
      {
        // with the ring: the free nodes sharing an edge with the region's
        nodes.insert(nodes.end(), ring.begin() + tangled.size(), ring.end());
        this->Sweep(nodes);
      }
      const int left = this->Score(ring); // (one measure for every order)
      if (!this->Moved.empty() && left < fewest)
      {
        fewest = left;
        chosen = this->Moved;
      }
    }
    this->Moved = std::move(chosen);
    return !this->Moved.empty();
  }

  // Each moved node whose star is untangled now, placed for quality within
  // it; then the moves, made only when they leave fewer inverted tets and
  // invert none that was positive.
  bool Finish(Objective objective, NodeMoves& moves)
  {
    for (auto& [v, x] : this->Moved)
    {
      this->Star.Gather(NodesOf(this->Mesh, this->StarAt(v)), v, [this](Index w) -> const Vec3& { return this->Point(w); });
      Vec3 best = x;
      if (BestPosition(this->Star, objective, best) != kInvalidTetQuality)
      {
        x = best;
      }
    }
    std::vector<Index> movedNodes;
    for (const auto& entry : this->Moved)
    {
      movedNodes.push_back(entry.first);
    }
    std::sort(movedNodes.begin(), movedNodes.end());
    for (Index v : movedNodes)
    {
      moves.Cavity.insert(moves.Cavity.end(), this->StarAt(v).begin(), this->StarAt(v).end());
    }
    SortUnique(moves.Cavity);
    for (Index s : moves.Cavity)
    {
      const Tet& n = this->Mesh.Nodes(s);
      moves.InvertedBefore += !IsPositiveTet(this->Mesh, s);
      moves.InvertedAfter += Orient3D(this->Point(n[0]), this->Point(n[1]), this->Point(n[2]), this->Point(n[3])) <= 0;
    }
    if (this->Score(movedNodes) == kRefused || moves.InvertedAfter >= moves.InvertedBefore)
    {
      return false;
    }
    for (Index v : movedNodes)
    {
      moves.Nodes.push_back(v);
      moves.Positions.push_back(this->Moved[v]);
      moves.Sources.push_back(SourceIn(this->Mesh, NodesOf(this->Mesh, this->StarAt(v)), this->Moved[v]));
    }
    return true;
  }

private:
  // where node v is now
  const Vec3& Point(Index v) const
  {
    const auto at = this->Moved.find(v);
    return at == this->Moved.end() ? this->Mesh.Point(v) : at->second;
  }

  // node v's star, by connectivity (fixed)
  const std::vector<Index>& StarAt(Index v)
  {
    auto at = this->Stars.find(v);
    return at != this->Stars.end() ? at->second : this->Stars.emplace(v, StarOf(this->Mesh, v)).first->second;
  }

  // The state's score over the tets around `nodes`: how many are not positive,
  // or kRefused when one that was positive is not.
  int Score(const std::vector<Index>& nodes)
  {
    std::vector<Index> cavity;
    for (Index v : nodes)
    {
      cavity.insert(cavity.end(), this->StarAt(v).begin(), this->StarAt(v).end());
    }
    SortUnique(cavity);
    int count = 0;
    for (Index s : cavity)
    {
      const Tet& n = this->Mesh.Nodes(s);
      const bool now = Orient3D(this->Point(n[0]), this->Point(n[1]), this->Point(n[2]), this->Point(n[3])) > 0;
      if (!now && IsPositiveTet(this->Mesh, s))
      {
        return kRefused;
      }
      count += !now;
    }
    return count;
  }

  // Sweeps over `nodes`, keeping the best state seen: raising each star's
  // least distance in turn does not lower the count at every sweep.
  int Sweep(const std::vector<Index>& nodes)
  {
    int fewest = this->Score(nodes);
    std::unordered_map<Index, Vec3> best = this->Moved;
    for (int pass = 0; pass < kUntangleSweeps && fewest > 0; ++pass)
    {
      bool gained = false;
      for (Index v : nodes)
      {
        this->Star.Gather(NodesOf(this->Mesh, this->StarAt(v)), v, [this](Index w) -> const Vec3& { return this->Point(w); });
        const Vec3 from = this->Point(v);
        const double now = KernelDepth(this->Star, from);
        Vec3 x;
        if (now <= 0.0 && this->Solves++ < kMostKernelSolves &&
          DeepestKernelPoint(this->Star, from, this->Star.Reach(from), x) > now)
        {
          this->Moved[v] = x;
          gained = true;
        }
      }
      const int count = this->Score(nodes);
      if (count < fewest)
      {
        fewest = count;
        best = this->Moved;
      }
      if (!gained)
      {
        break;
      }
    }
    this->Moved = std::move(best);
    return fewest;
  }

  const TetMesh& Mesh;
  std::unordered_map<Index, std::vector<Index>> Stars;
  std::unordered_map<Index, Vec3> Moved; ///< the nodes moved so far and where
  StarCorners Star;
  int Solves = 0;
};
} // namespace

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
  ClusterUntangler untangler(mesh);
  return untangler.BestOrder(tangled, WithRing(mesh, tangled, locked)) && untangler.Finish(objective, moves);
}

std::vector<Index> ApplyNodeMoves(TrackedMesh& mesh, const NodeMoves& moves)
{
  CavityEdit edit; // the same tets, at the nodes' new positions
  edit.Removed = edit.Parents = moves.Cavity;
  edit.Added = NodesOf(mesh.Mesh, moves.Cavity);
  const std::vector<Index> slots = mesh.Apply(edit, EditKind::Relocation);
  for (std::size_t i = 0; i < moves.Nodes.size() && !slots.empty(); ++i)
  {
    mesh.Mesh.SetPoint(moves.Nodes[i], moves.Positions[i]);
    mesh.Events.push_back({ moves.Nodes[i], moves.Sources[i] });
  }
  return slots;
}
} // namespace localremesh
