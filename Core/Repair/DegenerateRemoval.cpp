#include "Repair/DegenerateRemoval.h"

#include "Mesh/MeshStatistics.h"
#include "Mesh/TetOrientation.h"
#include "Mesh/TetScoreCache.h"
#include "Quality/Predicates.h"
#include "Repair/BoundarySplit.h"
#include "Repair/CavityMemory.h"
#include "Repair/LocalCopy.h"
#include "Repair/LastResorts.h"
#include "Repair/RepairApply.h"
#include "Repair/SurfaceBound.h"
#include "Repair/TypeRepairs.h"
#include "Repair/Untangling.h"

#include <algorithm>
#include <atomic>
#include <memory>
#include <numeric>
#include <tuple>
#include <unordered_map>
#include <utility>

namespace localremesh
{
namespace
{
/// Plans tried with their neighbourhood reconnected, per flat tet, at most (the
/// most promising first; on the §3.2 cubes 8 left fewer than 2 or 4, in less time than 4).
constexpr std::size_t kMostReconnectedTries = 8;
/// How much a polish (PolishBelow) must raise the minimum objective of the tets
/// it replaces: with any rise, small gains followed each other (14,051 polishes
/// in the first 100 fuzz cases, about 500 on a 160-tet squashed cube).
constexpr double kPolishGain = 0.01;
/// Several-node untanglings of one tangled region tried in a pass, at most.
constexpr int kUntangleTriesPerRegion = 3;
/// Tets repaired between two progress reports (and abort checks).
constexpr std::size_t kTetsPerProgressReport = 256;

bool IsDegenerate(int type)
{
  return type >= TypeI && type <= TypeIV;
}

/// A tet to polish (PolishBelow): not degenerate, but under the level.
bool IsToPolish(int type, double eas, double polishBelow)
{
  return type == Fine && eas < polishBelow;
}

// The type's own repair first, then the others, Type I's (the most robust in
// Table 2) before II, IV and III.
std::vector<EditKind> RepairOrder(int type)
{
  std::vector<EditKind> order = { EditKind(type) };
  for (EditKind kind : { EditKind::TypeI, EditKind::TypeII, EditKind::TypeIV, EditKind::TypeIII })
  {
    if (kind != EditKind(type))
    {
      order.push_back(kind);
    }
  }
  return order;
}

class Remover
{
public:
  Remover(TrackedMesh& tracked, const DegenerateRemovalOptions& options, const StageContext& context)
    : Tracked(tracked)
    , Mesh(tracked.Mesh)
    , Region(tracked.Regions)
    , Options(options)
    , Context(context)
  {
    tracked.CoverSlots();
    if (options.FlipPlanarBoundary)
    {
      this->Options.Reconnection.PlanarBoundary = FreeBoundaryFaces(tracked.NonTetFaces);
    }
  }

  DegenerateRemovalReport Run()
  {
    DegenerateRemovalReport report;
    if (this->Options.MeasureMinimum)
    {
      std::tie(report.MinBefore, report.InvertedBefore) = this->MinimumQuality();
    }
    // By node ids, so right through every edit: the locked faces never change
    // (a planar boundary split locks its new node).
    const std::unique_ptr<LockedFaceSet> own = this->Options.Locked
      ? nullptr
      : std::make_unique<LockedFaceSet>(this->Mesh, ComputeLocks(this->Mesh, this->Region, this->Tracked.NonTetFaces));
    LockedFaceSet& locked = this->Options.Locked ? *this->Options.Locked : *own;
    // The degenerate tets of the mesh as it is, when a pass found them and
    // changed nothing after (no second pass over every tet for the counts).
    std::vector<std::pair<double, Index>> left;
    bool leftCurrent = false, edited = false;
    for (int pass = 0; pass < this->Options.MaxPasses; ++pass)
    {
      std::vector<std::pair<double, Index>> bad = this->Degenerate();
      if (pass == 0)
      {
        if (const std::int64_t flips = this->FlipFirst(bad))
        {
          report.Reconnections += flips;
          bad = this->Degenerate();
        }
        for (const auto& entry : bad)
        {
          report.Found[this->Types[entry.second]] += IsDegenerate(this->Types[entry.second]);
        }
      }
      if (bad.empty() && this->Tangled.empty())
      {
        leftCurrent = true;
        break;
      }
      report.Passes = pass + 1;
      const std::uint32_t passStart = this->Tracked.Stamps.Stamp;
      const std::int64_t changes = this->RepairPass(pass, bad, locked, report);
      edited = edited || changes > 0;
      CheckMeshInDebug(this->Mesh, "a removal pass");
      if (changes == 0 || report.Aborted)
      {
        if (changes == 0)
        {
          left = std::move(bad);
          leftCurrent = true;
        }
        break;
      }
      if (this->Options.ReconnectBetweenPasses)
      {
        report.Reconnections += this->ReconnectSince(passStart);
      }
    }
    if (!leftCurrent)
    {
      left = this->Degenerate();
    }
    this->CountLeft(left, locked, report);
    if (this->Options.MeasureMinimum)
    {
      std::tie(report.MinAfter, report.InvertedAfter) =
        edited ? this->MinimumQuality() : std::make_pair(report.MinBefore, report.InvertedBefore);
    }
    return report;
  }

private:
  // Before the first pass (FlipTangledFirst), flips around the inverted and
  // flat tets, the cheapest untangling (and no node moves); with
  // FlipPlanarBoundary around the degenerate ones too: the mesh's
  // reconnection did not have the boundary flips, the only change without a
  // node for a tet whose nodes are all locked. The changes made.
  std::int64_t FlipFirst(const std::vector<std::pair<double, Index>>& bad)
  {
    const bool planar = this->Options.FlipPlanarBoundary && !bad.empty();
    if ((this->Tangled.empty() && !planar) || !this->Options.FlipTangledFirst || !this->Options.ReconnectBetweenPasses)
    {
      return 0;
    }
    std::vector<char> first(this->Mesh.NumberOfPoints(), 0);
    const auto mark = [&](Index t) {
      for (Index v : this->Mesh.Nodes(t))
      {
        first[v] = 1;
      }
    };
    std::for_each(this->Tangled.begin(), this->Tangled.end(), mark);
    for (const auto& entry : bad)
    {
      if (planar && IsDegenerate(this->Types[entry.second]))
      {
        mark(entry.second);
      }
    }
    return this->ReconnectWhere([&](Index s) { return HasNodeIn(this->Mesh, s, first); });
  }

  // One pass: the tangled tets untangled first (a repair's cavity must be
  // positive to be made), then every tet of `bad` repaired in order. The
  // changes made.
  std::int64_t RepairPass(int pass, const std::vector<std::pair<double, Index>>& bad, LockedFaceSet& locked,
    DegenerateRemovalReport& report)
  {
    std::int64_t changes = this->Untangle(locked, report);
    for (std::size_t i = 0; i < bad.size(); ++i)
    {
      if (i % kTetsPerProgressReport == 0 &&
        !this->Context.Continue((pass + double(i) / bad.size()) / this->Options.MaxPasses))
      {
        report.Aborted = true;
        break;
      }
      changes += this->RepairTet(bad[i].second, locked, report);
    }
    return changes;
  }

  // The reconnection only around the repairs since the stamp `since`: the
  // rest was reconnected before.
  std::int64_t ReconnectSince(std::uint32_t since)
  {
    return this->ReconnectWhere([this, since](Index s) {
      const Tet& n = this->Mesh.Nodes(s);
      return std::any_of(n.begin(), n.end(),
        [&](Index v) { return this->Tracked.Stamps.ChangedSince(v, since); });
    });
  }

  // The report's counts of what is left: degenerate tets by type and why
  // (and their bounds, where the locked surface bounds them), tangled ones by why.
  void CountLeft(const std::vector<std::pair<double, Index>>& left, const LockedFaceSet& locked,
    DegenerateRemovalReport& report)
  {
    for (const auto& entry : left)
    {
      const int type = this->Types[entry.second];
      if (!IsDegenerate(type))
      {
        continue; // (a tet to polish)
      }
      const int refusal = entry.second < Index(this->Refusal.size()) ? this->Refusal[entry.second] : 0;
      ++report.Left[type];
      ++report.LeftBecause[type][refusal];
      if (refusal == int(RepairRefusal::BoundedBySurface))
      {
        report.BoundedLeft.push_back({ this->Mesh.Nodes(entry.second), SurfaceBound(this->Mesh, entry.second, locked) });
      }
    }
    for (Index t : this->Tangled)
    {
      if (this->Mesh.IsAlive(t) && !IsPositiveTet(this->Mesh, t))
      {
        ++report.TangledLeft[int(this->WhyTangled(t, locked))];
      }
    }
  }

  // Every degenerate tet, worst EAS first, then those to polish (Fine, EAS
  // below PolishBelow); Types[t] gets every slot's type, Tangled the inverted
  // and flat tets.
  std::vector<std::pair<double, Index>> Degenerate()
  {
    const Index n = this->Mesh.NumberOfSlots();
    this->Types.assign(n, Fine);
    std::vector<double> eas(n, 0.0);
    TetScoreCache* scores = this->Context.Scores;
    scores = scores && scores->Serves(this->Mesh, this->Options.Thresholds) ? scores : nullptr;
    if (scores)
    {
      scores->Sync();
    }
    const auto classify = [&](std::int64_t begin, std::int64_t end) {
      for (Index t = Index(begin); t < Index(end); ++t)
      {
        if (!this->Mesh.IsAlive(t))
        {
          continue;
        }
        if (scores && scores->HasType(t))
        {
          this->Types[t] = scores->Type[t];
          eas[t] = scores->EAS[t];
          continue;
        }
        Vec3 p[4];
        this->Mesh.GetTetPoints(t, p);
        const DegenerateType type = ClassifyTet(p, this->Options.Thresholds, &eas[t]);
        this->Types[t] = static_cast<std::int8_t>(type);
        if (scores)
        {
          scores->SetType(t, type, eas[t]);
        }
      }
    };
    RunParallel(this->Context.ParallelFor, n, classify);
    std::vector<std::pair<double, Index>> bad;
    this->Tangled.clear();
    for (Index t = 0; t < n; ++t)
    {
      if (IsDegenerate(this->Types[t]) || this->ToPolish(t, this->Types[t], eas[t]))
      {
        bad.emplace_back(eas[t], t);
      }
      else if (this->Mesh.IsAlive(t) && this->Types[t] == Inverted)
      {
        this->Tangled.push_back(t);
      }
    }
    std::sort(bad.begin(), bad.end());
    return bad;
  }

  bool ToPolish(Index t, int type, double eas) const
  {
    return this->Mesh.IsAlive(t) && IsToPolish(type, eas, this->Options.PolishBelow);
  }

  DegenerateType Classify(Index t, TetQuality& q) const
  {
    Vec3 p[4];
    this->Mesh.GetTetPoints(t, p);
    q = ComputeTetQuality(p);
    return localremesh::Classify(q, Orient3D(p[0], p[1], p[2], p[3]), this->Options.Thresholds);
  }

  std::pair<double, std::int64_t> MinimumQuality() const
  {
    return MinimumObjective(this->Mesh, this->Options.Quality, this->Context.ParallelFor);
  }

  // A repair ready to be made: the plan and its edit.
  struct Candidate
  {
    RepairPlan Plan;
    CavityEdit Change;
  };

  // The search for one tet's repair: the best edit found so far, and the
  // plans that fit but lower the cavity's quality (tried again with their
  // neighbourhood reconnected when nothing else works).
  struct Search
  {
    Index Tet;
    const LockedFaceSet& Locked;
    Candidate Best;
    std::vector<std::pair<RepairPlan, RepairOutcome>> Lowering;
    // Beyond the paper's rule (the minimum quality must rise), a repair must
    // also leave fewer degenerate tets than it removes: otherwise it may trade
    // one flat tet for another (measured on the §3.2 cubes: fewer left, fewer
    // nodes touched); strictly fewer for the collapses of the last resorts.
    bool StrictlyFewer = false;
    RepairRefusal Own = RepairRefusal::None; ///< why the type's own repair failed
    /// A tet to polish (PolishBelow): its repairs must raise the minimum by
    /// kPolishGain at least, and are not tried with their neighbourhood
    /// reconnected (the dearest tries: the fuzz cases polished with them in 3.4x
    /// the time, and the moving sphere's worst angles were the same without).
    bool Polish = false;
    bool Found() const { return !this->Best.Change.Empty(); }
  };

  // Repairs tet t if it is (still) degenerate; 1 when a repair was made. The
  // attempts in turn, each only while nothing is found (TryAllRepairs: the
  // best of the type repairs): the type's own repair and the others (§2.3);
  // then, beyond the paper, any collapse of a free node and the plans that
  // lower quality with their neighbourhood reconnected; then a new node on an
  // edge or a free node moved, alone and reconnected.
  int RepairTet(Index t, LockedFaceSet& locked, DegenerateRemovalReport& report)
  {
    if (!this->Mesh.IsAlive(t))
    {
      return 0;
    }
    TetQuality q;
    const int type = this->Classify(t, q);
    const bool polish = this->ToPolish(t, type, q.EAS);
    if ((!IsDegenerate(type) && !polish) || this->NothingChangedSinceItFailed(t))
    {
      return 0;
    }
    Search search{ t, locked, {}, {} };
    search.Polish = polish;
    if (!polish)
    {
      this->TryTypeRepairs(search, type, q);
    }
    // (a tet to polish is not degenerate: none of its repairs may leave one more)
    search.StrictlyFewer = !polish;
    if (!search.Found())
    {
      this->TryPlans(search, CollapsePlans(this->Mesh, t, locked));
    }
    if (!search.Found() && !polish && SurfaceBound(this->Mesh, t, locked) < this->Options.Thresholds.EAS)
    {
      // whatever replaces it, a degenerate tet stays at its locked edge: the
      // cheap repairs may still lower the count around it, the dear ones not
      this->MarkFailed(t);
      this->SetRefusal(t, RepairRefusal::BoundedBySurface);
      return 0;
    }
    this->TryReconnected(search);
    // A free node held by the boundary around it, where no collapse works.
    // New nodes first: they leave every existing node where it is. As many
    // degenerate tets as before will do here: each raises the minimum quality
    // of the tets it changes, so they cannot cycle, and the next pass may
    // finish the repair.
    search.StrictlyFewer = false;
    if (!search.Found() && !polish) // (a polish makes no node: PolishBelow)
    {
      this->TryPlans(search, SplitPlans(this->Mesh, t, locked, this->Placer));
      this->TryPlans(search, BoundarySplitPlans(this->Mesh, t, this->Options.Reconnection.PlanarBoundary));
    }
    if (!search.Found())
    {
      // (a polish: the best point alone, 1.5x faster on the sheared 0.06 cube
      // for the same worst angle there and in the sphere loop)
      this->TryPlans(search, RelocationPlans(this->Mesh, t, locked, this->Placer, !polish));
    }
    this->TryReconnected(search);
    if (!search.Found())
    {
      this->MarkFailed(t);
      this->SetRefusal(t, search.Own);
      return 0;
    }
    if (!this->Apply(search.Best))
    {
      return 0;
    }
    if (search.Best.Plan.SplitsBoundary())
    {
      locked.LockPoint(this->Mesh.NumberOfPoints() - 1); // (its new node, on the boundary)
    }
    if (polish)
    {
      ++report.Polished;
      return 1;
    }
    ++report.Repaired[type];
    ++report.RepairsMade[int(search.Best.Plan.Kind)];
    return 1;
  }

  void MarkFailed(Index t)
  {
    this->FailedAt.resize(std::max<std::size_t>(this->FailedAt.size(), t + 1), 0);
    this->FailedAt[t] = this->Tracked.Stamps.Stamp;
  }

  // A reconnection sweep over the tets lookAt accepts; its changes.
  std::int64_t ReconnectWhere(std::function<bool(Index)> lookAt)
  {
    ReconnectionOptions reconnection = this->Options.Reconnection;
    reconnection.LookAt = std::move(lookAt);
    this->Tracked.Made.clear();
    const std::int64_t changes = Reconnect(this->Tracked, reconnection, this->Context.Quiet()).Changes();
    for (Index s : this->Tracked.Made)
    {
      this->SetRefusal(s, RepairRefusal::None); // a new tet, not tried yet
      this->MarkNew(s);
    }
    return changes;
  }

  // Untangles each inverted or flat tet of Tangled that is still so
  // (Untangling.h): the best single-node move into its star's kernel, else
  // several nodes moved together, else the best refill of the tangled cavity.
  // Returns the edits made; Tangled keeps those left.
  std::int64_t Untangle(const LockedFaceSet& locked, DegenerateRemovalReport& report)
  {
    std::int64_t changes = 0;
    std::vector<Index> left;
    std::unordered_map<Index, int> tries; // by region (its smallest slot)
    for (Index t : this->Tangled)
    {
      if (!this->Mesh.IsAlive(t) || IsPositiveTet(this->Mesh, t))
      {
        continue;
      }
      if (this->NothingChangedSinceItFailed(t))
      {
        left.push_back(t);
        continue;
      }
      Candidate best;
      for (const RepairPlan& plan : UntanglePlans(this->Mesh, t, locked, this->Options.Quality))
      {
        this->ConsiderUntangling(plan, locked, best);
      }
      NodeMoves moves;
      bool made = (!best.Change.Empty() && this->Apply(best)) ||
        (PlanClusterUntangle(this->Mesh, t, locked, this->Options.Quality, moves) && this->Apply(moves));
      if (!made)
      {
        best = Candidate();
        for (const RepairPlan& plan : RefillPlans(this->Mesh, t, locked, this->Options.Quality))
        {
          this->ConsiderUntangling(plan, locked, best);
        }
        made = !best.Change.Empty() && this->Apply(best);
      }
      if (made)
      {
        ++changes;
        ++report.Untangled;
      }
      else
      {
        // The region's other tets gather the same region, but the nodes in
        // another order (the result may differ): a few tries, then not again
        // this pass.
        const Index key = moves.Region.empty() ? t : *std::min_element(moves.Region.begin(), moves.Region.end());
        if (++tries[key] >= kUntangleTriesPerRegion)
        {
          for (Index s : moves.Region)
          {
            this->MarkFailed(s);
          }
        }
        this->MarkFailed(t);
        left.push_back(t);
      }
    }
    this->Tangled = std::move(left);
    return changes;
  }

  // An untangling plan that checks becomes `best` when its tets are better.
  void ConsiderUntangling(const RepairPlan& plan, const LockedFaceSet& locked, Candidate& best) const
  {
    const RepairOutcome o = EvaluateRepair(this->Tracked, plan, locked, this->Options.Quality);
    if (o.Refusal == RepairRefusal::None && o.NewQuality > best.Change.NewQuality)
    {
      best = { plan, o };
    }
  }

  // Why a tangled tet is left: every node locked, or no move found.
  TangledReason WhyTangled(Index t, const LockedFaceSet& locked) const
  {
    const Tet& n = this->Mesh.Nodes(t);
    return std::all_of(n.begin(), n.end(), [&](Index v) { return locked.IsLockedPoint(v); })
      ? TangledReason::AllNodesLocked
      : TangledReason::NoMoveFound;
  }

  void Consider(Search& search, Candidate candidate) const
  {
    if (candidate.Change.NewQuality > search.Best.Change.NewQuality &&
      this->FewerDegenerate(candidate, search.StrictlyFewer))
    {
      search.Best = std::move(candidate);
    }
  }

  // Checks the plan on the mesh as it is: a candidate, or one to reconnect.
  RepairRefusal Evaluate(Search& search, const RepairPlan& plan) const
  {
    RepairOutcome outcome =
      EvaluateRepair(this->Tracked, plan, search.Locked, this->Options.Quality, search.Polish ? kPolishGain : 0.0);
    const RepairRefusal refusal = outcome.Refusal;
    if (refusal == RepairRefusal::None)
    {
      this->Consider(search, { plan, outcome });
    }
    else if (refusal == RepairRefusal::LowersQuality)
    {
      search.Lowering.emplace_back(plan, std::move(outcome));
    }
    return refusal;
  }

  void TryPlans(Search& search, const std::vector<RepairPlan>& plans) const
  {
    for (const RepairPlan& plan : plans)
    {
      this->Evaluate(search, plan);
    }
  }

  // The type's own repair, then the others (RepairOrder); records why the own one failed.
  void TryTypeRepairs(Search& search, int type, const TetQuality& q) const
  {
    for (EditKind kind : RepairOrder(type))
    {
      RepairRefusal refusal = RepairRefusal::NotApplicable; // the furthest any plan got
      for (const RepairPlan& plan :
        PlanRepairs(this->Mesh, { search.Tet, q }, kind, this->Options.TypeIBreakPoint, search.Locked))
      {
        const RepairRefusal r = this->Evaluate(search, plan);
        refusal = std::max(refusal, r == RepairRefusal::None ? refusal : r);
      }
      if (kind == EditKind(type))
      {
        search.Own = search.Found() ? RepairRefusal::None : refusal;
      }
      if (search.Found() && !this->Options.TryAllRepairs)
      {
        break;
      }
    }
  }

  // The plans that lower quality alone, each on a copy with its neighbourhood
  // reconnected (LocalCopy.h): the most promising first, and only a few (each
  // costs a reconnection sweep).
  void TryReconnected(Search& search)
  {
    auto& lowering = search.Lowering;
    if (search.Found() || !this->Options.ReconnectEachRepair || search.Polish)
    {
      lowering.clear(); // (a polish's: not tried so)
      return;
    }
    std::sort(lowering.begin(), lowering.end(),
      [](const auto& x, const auto& y) { return x.second.NewQuality > y.second.NewQuality; });
    lowering.resize(std::min<std::size_t>(lowering.size(), kMostReconnectedTries));
    // (one known to fail would fail again: the same tries, fewer made)
    const auto knownToFail = [this](const auto& entry) {
      return this->Memory.FailedTries.Find(this->Mesh, entry.first, this->Tracked.Stamps) != nullptr;
    };
    lowering.erase(std::remove_if(lowering.begin(), lowering.end(), knownToFail), lowering.end());
    // As many at a time as run at once (each on its own copy), taken in
    // order: the same repair as one by one.
    const ReconnectionOptions& reconnection = this->Options.Reconnection;
    const std::size_t width = std::max(1, this->Context.ParallelWidth);
    std::vector<CavityEdit> tries;
    for (std::size_t first = 0; first < lowering.size(); first += width)
    {
      tries.assign(std::min(width, lowering.size() - first), CavityEdit());
      RunParallel(width > 1 ? this->Context.ParallelFor : nullptr, std::int64_t(tries.size()),
        [&](std::int64_t begin, std::int64_t end) {
          for (std::int64_t i = begin; i < end; ++i)
          {
            const auto& [plan, outcome] = lowering[first + i];
            tries[i] = RepairWithReconnection(
              this->Tracked, plan, outcome, reconnection, { this->Options.Quality, CopyReach::Neighbourhood });
          }
        });
      for (std::size_t i = 0; i < tries.size(); ++i)
      {
        if (tries[i].Empty())
        {
          this->Memory.FailedTries.Remember(lowering[first + i].first, this->Tracked.Stamps, true);
        }
      }
      for (std::size_t i = 0; i < tries.size() && (!search.Found() || this->Options.TryAllRepairs); ++i)
      {
        if (!tries[i].Empty())
        {
          this->Consider(search, { lowering[first + i].first, std::move(tries[i]) });
        }
      }
      if (search.Found() && !this->Options.TryAllRepairs)
      {
        break;
      }
    }
    lowering.clear();
  }


  // The edit leaves no more degenerate tets than it removes (strictly fewer).
  bool FewerDegenerate(const Candidate& edit, bool strictly) const
  {
    const ClassificationThresholds& thresholds = this->Options.Thresholds;
    const int after = CountDegenerate(this->Mesh, edit.Change.Added, &edit.Plan, thresholds);
    const int before = CountDegenerate(this->Mesh, edit.Change.Removed, thresholds);
    return strictly ? after < before : after <= before;
  }

  // FailedAt: the mesh's Stamp (TrackedMesh::Stamps) when every repair of a
  // slot's tet failed. While no node of the tets around its nodes changed, it
  // is not tried again (the reconnection retries reach one ring further, so
  // this may skip a repair that would now work; on the §3.2 cubes and the
  // 110k-tet sheared cube the result was the same, in less time).
  void MarkNew(Index slot)
  {
    this->FailedAt.resize(std::max<std::size_t>(this->FailedAt.size(), slot + 1), 0);
    this->FailedAt[slot] = 0;
  }

  bool NothingChangedSinceItFailed(Index t)
  {
    if (t >= Index(this->FailedAt.size()) || this->FailedAt[t] == 0)
    {
      return false;
    }
    this->Mark.resize(this->Mesh.NumberOfSlots(), 0);
    for (Index v : this->Mesh.Nodes(t))
    {
      this->Mesh.VertexStar(v, this->Star, this->Mark);
      for (Index s : this->Star)
      {
        for (Index w : this->Mesh.Nodes(s))
        {
          if (this->Tracked.Stamps.ChangedSince(w, this->FailedAt[t]))
          {
            return false;
          }
        }
      }
    }
    return true;
  }

  // Makes a checked edit; false when the mesh refuses it.
  bool Apply(const Candidate& edit)
  {
    const std::vector<Index> slots = ApplyRepair(this->Tracked, edit.Plan, edit.Change);
    if (slots.empty())
    {
      return false;
    }
    this->Made(slots);
    return true;
  }

  // Makes planned node moves; false when the mesh refuses them.
  bool Apply(const NodeMoves& moves)
  {
    const std::vector<Index> slots = ApplyNodeMoves(this->Tracked, moves);
    if (slots.empty())
    {
      return false;
    }
    this->Made(slots);
    return true;
  }

  // The bookkeeping of an edit made (its stamps are the mesh's): new tets, not tried yet.
  void Made(const std::vector<Index>& slots)
  {
    for (Index slot : slots)
    {
      this->MarkNew(slot);
      this->SetRefusal(slot, RepairRefusal::None);
    }
  }

  void SetRefusal(Index t, RepairRefusal refusal)
  {
    this->Refusal.resize(std::max<std::size_t>(this->Refusal.size(), t + 1), 0);
    this->Refusal[t] = static_cast<std::uint8_t>(refusal);
  }

  TrackedMesh& Tracked;
  TetMesh& Mesh;                      ///< Tracked's
  std::vector<std::int64_t>& Region;  ///< Tracked's
  DegenerateRemovalOptions Options; // (a copy: FlipPlanarBoundary sets its reconnection's PlanarBoundary)
  const StageContext& Context;
  std::vector<std::int8_t> Types;     ///< per slot, from the last classification
  std::vector<Index> Tangled;         ///< inverted or flat slots, from it (and those left untangled)
  std::vector<std::uint8_t> Refusal;  ///< per slot: why its last repair failed
  std::vector<std::uint32_t> FailedAt; ///< see MarkNew
  RepairMemory OwnMemory;               ///< without the context's
  RepairMemory& Memory = this->Context.Repairs ? *this->Context.Repairs : this->OwnMemory;
  CentrePlacer Placer{ this->Options.Quality, this->Context.ParallelFor, &this->Memory.Placements,
    &this->Tracked.Stamps };
  std::vector<Index> Star;            ///< scratch space of VertexStar
  std::vector<char> Mark;
};
} // namespace

DegenerateRemovalReport RemoveDegenerateTets(
  TrackedMesh& mesh, const DegenerateRemovalOptions& options, const StageContext& context)
{
  return Remover(mesh, options, context).Run();
}

bool HasTetsToRepair(const TetMesh& mesh, const DegenerateRemovalOptions& options, const StageContext& context,
  DegenerateRemovalReport& report)
{
  // (stops at the first: the removal classifies every tet again anyway)
  std::atomic<bool> found{ false };
  RunParallel(context.ParallelFor, mesh.NumberOfSlots(), [&](std::int64_t begin, std::int64_t end) {
    for (Index t = Index(begin); t < Index(end) && !found.load(std::memory_order_relaxed); ++t)
    {
      if (mesh.IsAlive(t))
      {
        Vec3 p[4];
        mesh.GetTetPoints(t, p);
        double eas = 0.0;
        const int type = ClassifyTet(p, options.Thresholds, &eas);
        if (IsDegenerate(type) || type == Inverted || IsToPolish(type, eas, options.PolishBelow))
        {
          found = true;
        }
      }
    }
  });
  if (found)
  {
    return true;
  }
  report = DegenerateRemovalReport();
  if (options.MeasureMinimum)
  {
    std::tie(report.MinBefore, report.InvertedBefore) =
      MinimumObjective(mesh, options.Quality, context.ParallelFor);
  }
  report.MinAfter = report.MinBefore;
  report.InvertedAfter = report.InvertedBefore;
  return false;
}
} // namespace localremesh
