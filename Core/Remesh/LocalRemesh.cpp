#include "Remesh/LocalRemesh.h"

#include "Base/Stopwatch.h"
#include "Mesh/TetScoreCache.h"
#include "Quality/Predicates.h"
#include "Quality/QualityObjective.h"
#include "Repair/CavityMemory.h"
#include "Size/TargetSize.h"

#include <algorithm>
#include <numeric>

namespace localremesh
{
namespace
{
// The tets of a mesh at one moment, slot by slot, to tell what changed since.
struct Snapshot
{
  std::vector<Tet> Tets;
  std::vector<char> Alive;
  Snapshot() = default;
  explicit Snapshot(const TetMesh& mesh)
    : Tets(mesh.NumberOfSlots())
    , Alive(mesh.NumberOfSlots())
  {
    for (Index t = 0; t < mesh.NumberOfSlots(); ++t)
    {
      this->Tets[t] = mesh.Nodes(t);
      this->Alive[t] = mesh.IsAlive(t);
    }
  }
  /// The nodes of every live tet that is not as it was.
  std::vector<char> ChangedNodes(const TetMesh& mesh) const
  {
    std::vector<char> changed(mesh.NumberOfPoints(), 0);
    for (Index t = 0; t < mesh.NumberOfSlots(); ++t)
    {
      const bool same = t < Index(this->Tets.size()) && this->Alive[t] && this->Tets[t] == mesh.Nodes(t);
      if (mesh.IsAlive(t) && !same)
      {
        for (Index v : mesh.Nodes(t))
        {
          changed[v] = 1;
        }
      }
    }
    return changed;
  }
};

/// Passes of the polishing removal (PolishBelow): on the moving sphere 2
/// polished as well as 10 (the same worst angle at every step), where on the
/// fuzz cases' squashed cubes 10 cost 3x as much.
constexpr int kPolishPasses = 2;

// The workflow of §3.1 on one tracked mesh, with its locks, its score cache
// and the size pass's memory shared by every step.
class LocalRemeshDriver
{
public:
  LocalRemeshDriver(
    TrackedMesh& tracked, std::vector<double>& size, const LocalRemeshOptions& options, const StageContext& context)
    : Tracked(tracked)
    , Mesh(tracked.Mesh)
    , Size(size)
    , Options(options)
    , Context(context)
    , Locked(tracked.Mesh, ComputeLocks(tracked.Mesh, tracked.Regions, tracked.NonTetFaces))
    , Scores(tracked.Mesh, options.Reconnection.Quality, options.Removal.Thresholds)
    , Sweep(options.Reconnection)
  {
    // (FlipPlanarBoundary: every sweep's, the removal's own and the size control's)
    if (options.Removal.FlipPlanarBoundary)
    {
      this->Sweep.PlanarBoundary = FreeBoundaryFaces(tracked.NonTetFaces);
    }
  }

  // Reconnect the whole mesh; then rounds of remove degenerate tets, keep the
  // size, reconnect where they changed the mesh, while anything changes; then
  // (PolishBelow) one removal that also polishes, and its reconnection.
  LocalRemeshReport Run()
  {
    this->Report.Before = this->Summary();
    this->Tracked.CoverSlots();
    this->Size.resize(this->Mesh.NumberOfPoints(), 0.0);
    this->Reconnect(nullptr, 0.0, 0.3);
    const int rounds = std::max(this->Options.MaxIterations, 1);
    const double polishBelow = this->Options.Removal.PolishBelow;
    const double roundsEnd = polishBelow > 0.0 ? 0.9 : 1.0;
    for (int round = 0; round < rounds && !this->Report.Aborted; ++round)
    {
      const double from = 0.3 + (roundsEnd - 0.3) * round / rounds, span = (roundsEnd - 0.3) / rounds;
      const Snapshot before(this->Mesh);
      const std::int64_t changes = this->RemoveAndSize(round, 0.0, this->Options.KeepSize, from, span);
      this->Report.Iterations = round + 1;
      if (changes == 0 || this->Report.Aborted)
      {
        break;
      }
      this->ReconnectAround(before, from + 0.6 * span, from + span);
    }
    // (polishing in every round kept the rounds going: each found more to
    // polish after its size pass)
    if (polishBelow > 0.0 && !this->Report.Aborted)
    {
      const Snapshot before(this->Mesh);
      if (this->RemoveAndSize(this->Report.Iterations, polishBelow, false, roundsEnd, 0.06) > 0 &&
        !this->Report.Aborted)
      {
        this->ReconnectAround(before, roundsEnd + 0.06, 1.0);
      }
    }
    if (this->Options.KeepSize)
    {
      const SizeReport left =
        CountOutOfBand(this->Mesh, this->Locked, this->Size, this->Options.Size, this->Context.ParallelFor);
      this->Report.Size.LongLeft = left.LongLeft;
      this->Report.Size.ShortLeft = left.ShortLeft;
    }
    this->Report.After = this->Summary();
    return this->Report;
  }

private:
  MeshSummary Summary()
  {
    return SummariseMesh(this->Mesh, this->Locked, { this->Options.Removal.Quality, this->Options.Removal.Thresholds },
      this->Context.ParallelFor, &this->Scores);
  }

  bool Progress(double fraction)
  {
    if (!this->Context.Continue(fraction))
    {
      this->Report.Aborted = true;
    }
    return !this->Report.Aborted;
  }

  // The context of a step: the caller's hooks, the driver's scores, and
  // progress from `from` over `span` of the driver's.
  StageContext Step(double from, double span)
  {
    StageContext step = this->Context;
    step.Scores = &this->Scores;
    step.Progress = [this, from, span](double f) { return this->Progress(from + span * f); };
    return step;
  }

  // A reconnection sweep over the tets `lookAt` accepts (all: none); progress
  // from `from` to `to`. Returns the changes made.
  std::int64_t Reconnect(std::function<bool(Index)> lookAt, double from, double to)
  {
    const Stopwatch clock;
    ReconnectionOptions r = this->Sweep;
    r.LookAt = std::move(lookAt);
    const ReconnectionReport rr = localremesh::Reconnect(this->Tracked, r, this->Step(from, to - from));
    this->Report.ReconnectSeconds += clock.Seconds();
    this->Report.Aborted = this->Report.Aborted || rr.Aborted;
    this->Report.Reconnections += rr.Changes();
    return rr.Changes();
  }

  // The reconnection only where the mesh changed since `before`: the rest
  // counts as reconnected.
  void ReconnectAround(const Snapshot& before, double from, double to)
  {
    const std::vector<char> changed = before.ChangedNodes(this->Mesh);
    this->Reconnect([this, &changed](Index s) { return HasNodeIn(this->Mesh, s, changed); }, from, to);
  }

  // One removal (polishing below polishBelow) and, with keepSize, one size
  // pass; the changes they made. Progress from `from` over `span`.
  std::int64_t RemoveAndSize(int round, double polishBelow, bool keepSize, double from, double span)
  {
    CheckMeshInDebug(this->Mesh, "a Local Remesh round");
    std::int64_t changes = this->RemoveDegenerate(round, polishBelow, from, (keepSize ? 0.6 : 1.0) * span);
    if (keepSize && !this->Report.Aborted)
    {
      changes += this->KeepSize();
    }
    return changes;
  }

  std::int64_t RemoveDegenerate(int round, double polishBelow, double from, double span)
  {
    const Stopwatch clock;
    DegenerateRemovalOptions removal = this->Options.Removal;
    removal.Locked = &this->Locked;
    removal.MeasureMinimum = false;   // (the summaries before and after are the driver's)
    removal.FlipTangledFirst = false; // (the sweep before did)
    removal.PolishBelow = polishBelow;
    removal.MaxPasses = polishBelow > 0.0 ? std::min(removal.MaxPasses, kPolishPasses) : removal.MaxPasses;
    StageContext step = this->Step(from, span);
    step.SweepMemory = nullptr; // (the whole-mesh sweeps')
    step.Repairs = &this->Repairs;
    const std::size_t firstEvent = this->Tracked.Events.size();
    const DegenerateRemovalReport rem = RemoveDegenerateTets(this->Tracked, removal, step);
    this->Report.RemoveSeconds += clock.Seconds();
    AddRemovalCounts(this->Report, rem, round == 0);
    ReplayEvents(this->Size, this->Mesh.NumberOfPoints(), this->Tracked.Events, firstEvent);
    return std::accumulate(rem.Repaired.begin(), rem.Repaired.end(), std::int64_t(0)) + rem.Reconnections +
      rem.Untangled + rem.Polished;
  }

  // The size pass: after the first, only where the mesh changed since the
  // last (the rest is in the band already).
  std::int64_t KeepSize()
  {
    const Stopwatch clock;
    SizeOptions sizing = this->Options.Size;
    sizing.Quality = this->Options.Removal.Quality;
    sizing.Thresholds = this->Options.Removal.Thresholds;
    sizing.Reconnection = this->Sweep;
    const std::vector<char> changed =
      this->Sized.Tets.empty() ? std::vector<char>() : this->Sized.ChangedNodes(this->Mesh);
    if (!this->Sized.Tets.empty())
    {
      sizing.LookAt = [this, &changed](Index s) { return HasNodeIn(this->Mesh, s, changed); };
      this->Memory.Changed(changed);
    }
    sizing.CountLeft = false; // (once, after the loop)
    StageContext step = this->Context.Quiet();
    step.Sizing = &this->Memory;
    const SizeReport s = AdaptSize(this->Tracked, this->Locked, this->Size, sizing, step);
    this->Report.SizeSeconds += clock.Seconds();
    this->Report.Size.Splits += s.Splits;
    this->Report.Size.Collapses += s.Collapses;
    this->Sized = Snapshot(this->Mesh);
    return s.Splits + s.Collapses;
  }

  TrackedMesh& Tracked;
  TetMesh& Mesh; ///< Tracked's
  std::vector<double>& Size;
  const LocalRemeshOptions& Options;
  const StageContext& Context;
  LockedFaceSet Locked; ///< (a planar boundary split locks its node)
  TetScoreCache Scores;     ///< what every sweep and removal pass knows of the tets, handed on between them
  ReconnectionOptions Sweep; ///< every sweep's
  Snapshot Sized;           ///< the mesh after the last size pass (empty: none yet)
  SizeMemory Memory;        ///< the size passes'
  RepairMemory Repairs;     ///< the removals' (every edit between them goes through Tracked.Apply)
  LocalRemeshReport Report;
};
} // namespace

LocalRemeshReport RunLocalRemesh(
  TrackedMesh& mesh, std::vector<double>& size, const LocalRemeshOptions& options, const StageContext& context)
{
  return LocalRemeshDriver(mesh, size, options, context).Run();
}
} // namespace localremesh
