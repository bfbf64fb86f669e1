#include "Remesh/LocalRemesh.h"

#include "Base/Stopwatch.h"
#include "Mesh/TetScoreCache.h"
#include "Quality/Predicates.h"
#include "Quality/QualityObjective.h"
#include "Size/TargetSize.h"

#include <algorithm>
#include <numeric>

namespace localremesh
{
MeshSummary SummariseMesh(const TetMesh& mesh, const LockedFaceSet& locked, Objective objective,
  const ClassificationThresholds& thresholds, const ParallelForFunction& parallelFor, TetScoreCache* scores)
{
  const Index n = mesh.NumberOfSlots();
  // what it computes of each tet, handed on where the cache is for the same
  // objective and thresholds (the first sweep would compute it again)
  const bool seedsObjective = scores && scores->Serves(mesh, objective);
  const bool seedsTypes = scores && scores->Serves(mesh, thresholds);
  if (seedsObjective || seedsTypes)
  {
    scores->Sync();
  }
  std::vector<std::int8_t> type(n, NotATet);
  std::vector<char> interior(n, 0);
  std::vector<double> objectiveValue(n, kAboveEveryObjective), dihedral(n, 180.0);
  std::vector<char> low(n, 0);
  const auto body = [&](std::int64_t begin, std::int64_t end) {
    for (Index t = Index(begin); t < Index(end); ++t)
    {
      if (!mesh.IsAlive(t))
      {
        continue;
      }
      double eas;
      if (seedsObjective && seedsTypes && scores->HasObjective(t) && scores->HasType(t) && scores->HasDihedral(t))
      {
        // a tet the last summary saw as it is (the summary after the stages: of what they changed only)
        type[t] = scores->Type[t];
        eas = scores->EAS[t];
        dihedral[t] = scores->Dihedral[t];
        objectiveValue[t] = scores->Quality[t];
      }
      else
      {
        Vec3 p[4];
        mesh.GetTetPoints(t, p);
        // (not ComputeTetQuality: the distance measures only where ClassifyTet needs them)
        const DegenerateType kind = ClassifyTet(p, thresholds, &eas, &dihedral[t]);
        type[t] = std::int8_t(kind);
        objectiveValue[t] = TetObjective(objective, p[0], p[1], p[2], p[3]);
        if (seedsObjective)
        {
          scores->SetObjective(t, objectiveValue[t]);
        }
        if (seedsTypes)
        {
          scores->SetType(t, kind, eas);
          scores->SetDihedral(t, dihedral[t]);
        }
      }
      const Tet& nodes = mesh.Nodes(t);
      interior[t] = std::any_of(nodes.begin(), nodes.end(), [&](Index v) { return !locked.IsLockedPoint(v); });
      low[t] = eas < thresholds.EAS;
    }
  };
  RunParallel(parallelFor, n, body);
  MeshSummary s;
  s.MinObjective = kAboveEveryObjective;
  s.MinDihedral = 180.0;
  for (Index t = 0; t < n; ++t)
  {
    if (!mesh.IsAlive(t))
    {
      continue;
    }
    ++s.Types[type[t] + 1];
    s.MinObjective = std::min(s.MinObjective, objectiveValue[t]);
    s.MinDihedral = std::min(s.MinDihedral, dihedral[t]);
    s.LowQualityInterior += low[t] && interior[t];
    s.DegenerateInterior += interior[t] && type[t] >= TypeI && type[t] <= TypeIV;
  }
  return s;
}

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
} // namespace

LocalRemeshReport RunLocalRemesh(TrackedMesh& tracked, std::vector<double>& size, const LocalRemeshOptions& options)
{
  LocalRemeshReport report;
  TetMesh& mesh = tracked.Mesh;
  const std::vector<std::int64_t>& region = tracked.Regions;
  const FaceSet& nonTetFaces = tracked.NonTetFaces;
  const LockedFaceSet locked(mesh, ComputeLocks(mesh, region, nonTetFaces));
  const ClassificationThresholds& thresholds = options.Removal.Thresholds;
  const ParallelForFunction& parallelFor = options.Reconnection.ParallelFor;
  // what every sweep and removal pass knows of the tets, handed on between them
  TetScoreCache scores(mesh, options.Reconnection.Quality, thresholds);
  report.Before = SummariseMesh(mesh, locked, options.Removal.Quality, thresholds, parallelFor, &scores);
  tracked.CoverSlots();
  size.resize(mesh.NumberOfPoints(), 0.0);

  auto progress = [&](double fraction) {
    if (options.Progress && !options.Progress(fraction))
    {
      report.Aborted = true;
    }
    return !report.Aborted;
  };
  // (FlipPlanarBoundary: every sweep's, the removal's own and the size control's)
  ReconnectionOptions sweep = options.Reconnection;
  if (options.Removal.FlipPlanarBoundary)
  {
    sweep.PlanarBoundary = FreeBoundaryFaces(nonTetFaces);
  }
  auto reconnect = [&](std::function<bool(Index)> lookAt, double from, double to) {
    const Stopwatch clock;
    ReconnectionOptions r = sweep;
    r.LookAt = std::move(lookAt);
    r.Scores = &scores;
    r.Progress = [&](double f) { return progress(from + f * (to - from)); };
    r.TetCreated = [&](Index s) {
      tracked.CoverSlots();
      tracked.Kind[s] = kReconnected;
    };
    const ReconnectionReport rr = Reconnect(mesh, tracked.Regions, tracked.Origin, r);
    report.ReconnectSeconds += clock.Seconds();
    report.Aborted = report.Aborted || rr.Aborted;
    const std::int64_t changes = rr.Changes();
    report.Reconnections += changes;
    return changes;
  };

  // The whole mesh once (the first stage of the workflow), then only where
  // the other stages changed it: the rest counts as reconnected.
  reconnect(nullptr, 0.0, 0.3);
  const int iterations = std::max(options.MaxIterations, 1);
  Snapshot sized; // the mesh after the last size pass (empty: none yet)
  SizeMemory memory;
  // One removal (polishing below polishBelow) and, with keepSize, one size
  // pass; the changes they made. Progress from `from` over `span`.
  auto removeAndSize = [&](int it, double polishBelow, bool keepSize, double from, double span) {
    CheckMeshInDebug(mesh, "a Local Remesh round");
    Stopwatch clock;
    DegenerateRemovalOptions removal = options.Removal;
    removal.Reconnection.ParallelFor = parallelFor;
    removal.Reconnection.ParallelWidth = options.Reconnection.ParallelWidth;
    removal.Reconnection.Scores = &scores;
    removal.Locked = &locked;
    removal.MeasureMinimum = false; // (the summaries before and after are the driver's)
    removal.FlipTangledFirst = false; // (the sweep before did)
    removal.PolishBelow = polishBelow;
    removal.MaxPasses = polishBelow > 0.0 ? std::min(removal.MaxPasses, kPolishPasses) : removal.MaxPasses;
    removal.Progress = [&](double f) { return progress(from + (keepSize ? 0.6 : 1.0) * span * f); };
    const std::size_t firstEvent = tracked.Events.size();
    const DegenerateRemovalReport rem = RemoveDegenerateTets(tracked, removal);
    report.RemoveSeconds += clock.Lap();
    report.Aborted = report.Aborted || rem.Aborted;
    if (it == 0)
    {
      report.Found = rem.Found;
    }
    for (std::size_t k = 0; k < rem.Repaired.size(); ++k)
    {
      report.Repaired[k] += rem.Repaired[k];
    }
    for (std::size_t k = 0; k < rem.RepairsMade.size(); ++k)
    {
      report.RepairsMade[k] += rem.RepairsMade[k];
    }
    report.Left = rem.Left;
    report.LeftBecause = rem.LeftBecause;
    report.BoundedLeft = rem.BoundedLeft;
    report.Untangled += rem.Untangled;
    report.Polished += rem.Polished;
    report.TangledLeft = rem.TangledLeft;
    report.Reconnections += rem.Reconnections;
    ReplayEvents(size, mesh.NumberOfPoints(), tracked.Events, firstEvent);
    std::int64_t changes = std::accumulate(rem.Repaired.begin(), rem.Repaired.end(), std::int64_t(0)) +
      rem.Reconnections + rem.Untangled + rem.Polished;

    if (keepSize && !report.Aborted)
    {
      clock.Lap();
      SizeOptions sizing = options.Size;
      sizing.Quality = options.Removal.Quality;
      sizing.Thresholds = thresholds;
      sizing.Reconnection = sweep;
      // after the first pass only where the mesh changed since: the rest is in the band already
      const std::vector<char> changed = sized.Tets.empty() ? std::vector<char>() : sized.ChangedNodes(mesh);
      if (!sized.Tets.empty())
      {
        sizing.LookAt = [&](Index s) { return HasNodeIn(mesh, s, changed); };
        memory.Changed(changed);
      }
      sizing.Memory = &memory;
      sizing.CountLeft = false; // (once, after the loop)
      const SizeReport s = AdaptSize(tracked, locked, size, sizing);
      report.SizeSeconds += clock.Seconds();
      report.Size.Splits += s.Splits;
      report.Size.Collapses += s.Collapses;
      changes += s.Splits + s.Collapses;
      sized = Snapshot(mesh);
    }
    return changes;
  };

  // The paper's rounds, then (PolishBelow) one removal that also polishes, and
  // the reconnection around it: polishing in every round kept the rounds going
  // (each found more to polish after its size pass).
  const double polishBelow = options.Removal.PolishBelow;
  const double roundsEnd = polishBelow > 0.0 ? 0.9 : 1.0;
  for (int it = 0; it < iterations && !report.Aborted; ++it)
  {
    const double from = 0.3 + (roundsEnd - 0.3) * it / iterations, span = (roundsEnd - 0.3) / iterations;
    const Snapshot before(mesh);
    const std::int64_t changes = removeAndSize(it, 0.0, options.KeepSize, from, span);
    report.Iterations = it + 1;
    if (changes == 0 || report.Aborted)
    {
      break;
    }
    const std::vector<char> changed = before.ChangedNodes(mesh);
    reconnect([&](Index s) { return HasNodeIn(mesh, s, changed); }, from + 0.6 * span, from + span);
  }
  if (polishBelow > 0.0 && !report.Aborted)
  {
    const Snapshot before(mesh);
    if (removeAndSize(report.Iterations, polishBelow, false, roundsEnd, 0.06) > 0 && !report.Aborted)
    {
      const std::vector<char> changed = before.ChangedNodes(mesh);
      reconnect([&](Index s) { return HasNodeIn(mesh, s, changed); }, roundsEnd + 0.06, 1.0);
    }
  }
  if (options.KeepSize)
  {
    CountOutOfBand(mesh, locked, size, options.Size, report.Size);
  }
  report.After = SummariseMesh(mesh, locked, options.Removal.Quality, thresholds, parallelFor, &scores);
  return report;
}
} // namespace localremesh
