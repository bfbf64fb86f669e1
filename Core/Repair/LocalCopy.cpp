#include "Repair/LocalCopy.h"

#include "Base/ThreadScratch.h"
#include "Mesh/TetLocation.h"
#include "Repair/RepairApply.h"

#include <algorithm>

namespace localremesh
{
namespace
{
// One try: the neighbourhood copied, the plan made in the copy, the copy
// swept, and what changed read back in the mesh's ids.
class LocalTry
{
public:
  LocalTry(const TetMesh& mesh, const RepairPlan& plan, const RepairOutcome& outcome, Objective objective)
    : Mesh(mesh)
    , Plan(plan)
    , Outcome(outcome)
    , Quality(objective)
  {
    // the tets the reconnection must lift: the plan's new tets at or below
    // the minimum it replaces (the others already keep the rule)
    auto point = [&](Index v) { return v == kNewNode ? plan.Position : mesh.Point(v); };
    this->Lowering.assign(outcome.Added.size(), 0);
    for (std::size_t i = 0; i < outcome.Added.size(); ++i)
    {
      const Tet& n = outcome.Added[i];
      this->Lowering[i] = TetObjective(objective, point(n[0]), point(n[1]), point(n[2]), point(n[3])) <= outcome.OldQuality;
    }
  }

  // The neighbourhood: the cavity and every tet (of its region) at a node of
  // the cavity, or of a tet to lift (which holds every edge ring and face pair
  // of those tets); then its copy, and (PlanarBoundary) the copy's cut through
  // the mesh, its hull faces with a tet of the mesh behind them, which may not
  // change where a planar boundary patch of the mesh may.
  void CopyNeighbourhood(const std::vector<std::int64_t>& region, CopyReach reach, bool planarBoundary)
  {
    const TetMesh& mesh = this->Mesh;
    std::vector<Index> star;
    static const ScratchSlot<std::vector<char>> markSlot;
    auto& mark = markSlot.Get(); // all 0 between uses
    mark.resize(mesh.NumberOfSlots(), 0);
    this->Around = this->Plan.Cavity;
    const auto addStar = [&](Index v) {
      mesh.VertexStar(v, star, mark);
      this->Around.insert(this->Around.end(), star.begin(), star.end());
    };
    if (reach == CopyReach::Neighbourhood)
    {
      for (Index t : this->Plan.Cavity)
      {
        std::for_each(mesh.Nodes(t).begin(), mesh.Nodes(t).end(), addStar);
      }
    }
    for (std::size_t i = 0; i < this->Outcome.Added.size() && reach == CopyReach::TetsToLift; ++i)
    {
      for (Index v : this->Outcome.Added[i])
      {
        if (this->Lowering[i] && v != kNewNode)
        {
          addStar(v);
        }
      }
    }
    SortUnique(this->Around);
    const std::int64_t cavityRegion = region.empty() ? 0 : region[this->Plan.Cavity.front()];
    this->Around.erase(std::remove_if(this->Around.begin(), this->Around.end(),
                         [&](Index t) { return !region.empty() && region[t] != cavityRegion; }),
      this->Around.end());
    this->Copy.Mesh = mesh.SubMesh(this->Around, this->Global);
    this->Copy.StartTracking(); // (Kind marks the tets made here)
    for (std::size_t i = 0; i < this->Around.size() && planarBoundary; ++i)
    {
      for (int f = 0; f < 4; ++f)
      {
        const Index n = mesh.Neighbour(this->Around[i], f);
        if (n != kNoIndex && !std::binary_search(this->Around.begin(), this->Around.end(), n))
        {
          this->Cut.push_back(FaceKey(this->Copy.Mesh.Nodes(Index(i)), f));
        }
      }
    }
    std::sort(this->Cut.begin(), this->Cut.end());
  }

  // The plan made in the copy, in its ids; false when the copy refuses it.
  bool ApplyPlan()
  {
    RepairPlan local = this->Plan;
    local.Cavity.clear();
    for (Index t : this->Plan.Cavity)
    {
      local.Cavity.push_back(
        static_cast<Index>(std::lower_bound(this->Around.begin(), this->Around.end(), t) - this->Around.begin()));
    }
    local.Centre = this->LocalId(this->Plan.Centre);
    local.Kind = EditKind::Reconnected; // (a mark: the copy's Kind tells the tets made here)
    CavityEdit edit;
    edit.Removed = local.Cavity;
    edit.Added = this->Outcome.Added;
    for (Tet& n : edit.Added)
    {
      std::transform(n.begin(), n.end(), n.begin(), [this](Index v) { return this->LocalId(v); });
    }
    edit.Parents.assign(edit.Added.size(), edit.Removed.front()); // (unread)
    edit.ReshapesBoundary = this->Outcome.ReshapesBoundary;
    this->Created = ApplyRepair(this->Copy, local, edit);
    this->Centre = local.Centre == kNewNode ? this->Copy.Mesh.NumberOfPoints() - 1 : local.Centre;
    return !this->Created.empty();
  }

  // The copy's reconnection sweep; whether it flipped a planar boundary patch.
  bool Sweep(const ReconnectionOptions& reconnection, CopyReach reach)
  {
    // (with no context: serial, no progress, and no scores or memory, which
    // are the mesh's, not the copy's)
    ReconnectionOptions options = reconnection;
    options.MeasureMesh = false; // (rates only the tets the sweep reads)
    // TetsToLift: only the tets to lift are looked at, and those the sweep
    // makes from them (the rest of the copy is as reconnected as the mesh),
    // only up to the minimum to beat: the reconnection that follows (after a
    // size pass) raises the rest. Letting the sweep reach the copy's other tets
    // cost more and made fewer size changes (bench/RESULTS-loop.md run P).
    std::vector<char> toLift;
    if (reach == CopyReach::TetsToLift)
    {
      toLift.assign(this->Copy.Mesh.NumberOfSlots(), 0);
      for (std::size_t i = 0; i < this->Created.size(); ++i)
      {
        toLift[this->Created[i]] = this->Lowering[i];
      }
      options.LookAt = [&toLift](Index t) { return t < static_cast<Index>(toLift.size()) && toLift[t]; };
      options.LookAtNewTetsOnly = true;
      options.ThresholdSweep = { this->Outcome.OldQuality };
    }
    if (options.PlanarBoundary)
    {
      options.PlanarBoundary = [&](const FaceKeyType& face) {
        return !std::binary_search(this->Cut.begin(), this->Cut.end(), face) &&
          reconnection.PlanarBoundary(
            FaceKey(this->GlobalId(face[0]), this->GlobalId(face[1]), this->GlobalId(face[2])));
      };
    }
    // (its hull is locked but for planar patches: no tet behind it)
    const bool reshapes = Reconnect(this->Copy, options).BoundaryFlips > 0;
    this->Copy.CoverSlots();
    return reshapes;
  }

  // What changed: the copy's first slots (the neighbourhood's tets) that are
  // gone or hold a tet made here, and a tet at a moved node even with the
  // same nodes; what replaces them: the live tets made here.
  void ReadBack(CavityEdit& result)
  {
    const TetMesh& mesh = this->Mesh;
    const bool moved = this->Plan.Moves && this->Plan.Centre != kNewNode;
    std::vector<Tet> removedNodes;
    result.OldQuality = result.NewQuality = kAboveEveryObjective;
    for (std::size_t i = 0; i < this->Around.size(); ++i)
    {
      const Tet& n = mesh.Nodes(this->Around[i]);
      const bool atMoved = moved && std::find(n.begin(), n.end(), this->Plan.Centre) != n.end();
      const bool kept = this->Copy.Mesh.IsAlive(Index(i)) && !this->Copy.Kind[i];
      if (kept && !atMoved)
      {
        continue;
      }
      if (kept)
      {
        this->Copy.Kind[i] = std::uint8_t(EditKind::Reconnected); // the same nodes, moved: replaced by itself
      }
      result.Removed.push_back(this->Around[i]);
      Tet local;
      std::transform(n.begin(), n.end(), local.begin(), [this](Index v) { return this->LocalId(v); });
      removedNodes.push_back(local);
      result.OldQuality = std::min(result.OldQuality,
        TetObjective(this->Quality, mesh.Point(n[0]), mesh.Point(n[1]), mesh.Point(n[2]), mesh.Point(n[3])));
    }
    const TetMesh& copy = this->Copy.Mesh;
    for (Index t = 0; t < copy.NumberOfSlots(); ++t)
    {
      if (!copy.IsAlive(t) || !this->Copy.Kind[t])
      {
        continue;
      }
      const Tet& n = copy.Nodes(t);
      result.NewQuality = std::min(result.NewQuality,
        TetObjective(this->Quality, copy.Point(n[0]), copy.Point(n[1]), copy.Point(n[2]), copy.Point(n[3])));
      result.Parents.push_back(result.Removed[ContainingTet(copy, removedNodes, Centroid(copy, n))]);
      Tet g;
      for (int k = 0; k < 4; ++k)
      {
        g[k] = n[k] == this->Centre && this->Plan.Centre == kNewNode ? kNewNode : this->Global[n[k]];
      }
      result.Added.push_back(g);
    }
    if (result.Added.empty() || result.NewQuality <= result.OldQuality)
    {
      result = CavityEdit(); // (no gain: nothing to make)
    }
  }

private:
  /// The mesh's node of a node of the copy (kNewNode: the plan's new node).
  Index GlobalId(Index v) const { return v < Index(this->Global.size()) ? this->Global[v] : kNewNode; }
  Index LocalId(Index v) const
  {
    return v == kNewNode ? kNewNode
                         : static_cast<Index>(std::find(this->Global.begin(), this->Global.end(), v) - this->Global.begin());
  }

  const TetMesh& Mesh;
  const RepairPlan& Plan;
  const RepairOutcome& Outcome;
  const Objective Quality;
  std::vector<char> Lowering; ///< per new tet of the plan: at or below the minimum it replaces
  std::vector<Index> Around;  ///< the neighbourhood's slots, sorted: the copy's first slots
  TrackedMesh Copy;              ///< its Kind: per slot, holds a tet made here (by the plan or the sweep)
  std::vector<Index> Global;     ///< the mesh's node of each node of the copy
  std::vector<FaceKeyType> Cut;  ///< sorted
  std::vector<Index> Created;    ///< the plan's tets in the copy
  Index Centre = kNoIndex;       ///< the plan's centre in the copy
};
} // namespace

CavityEdit RepairWithReconnection(const TrackedMesh& mesh, const RepairPlan& plan, const RepairOutcome& outcome,
  const ReconnectionOptions& reconnection, CopyGoal goal)
{
  const CopyReach reach = goal.Reach;
  CavityEdit result;
  LocalTry attempt(mesh.Mesh, plan, outcome, goal.Quality);
  attempt.CopyNeighbourhood(mesh.Regions, reach, bool(reconnection.PlanarBoundary));
  if (!attempt.ApplyPlan())
  {
    return result;
  }
  result.ReshapesBoundary = attempt.Sweep(reconnection, reach) || outcome.ReshapesBoundary;
  attempt.ReadBack(result);
  return result;
}
} // namespace localremesh
