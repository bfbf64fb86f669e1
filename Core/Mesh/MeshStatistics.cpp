#include "Mesh/MeshStatistics.h"

#include "Quality/Predicates.h"

#include <algorithm>

namespace localremesh
{
ObjectiveSummary SummariseObjective(const TetMesh& mesh, const std::vector<double>& quality,
  const std::vector<double>& thresholds)
{
  ObjectiveSummary out;
  std::vector<std::int64_t>& below = out.Below;
  double& minimum = out.Minimum;
  std::int64_t& inverted = out.Inverted;
  below.assign(thresholds.size(), 0);
  minimum = kAboveEveryObjective;
  double sum = 0.0;
  std::int64_t count = 0;
  inverted = 0;
  for (Index t = 0; t < mesh.NumberOfSlots(); ++t)
  {
    if (!mesh.IsAlive(t))
    {
      continue;
    }
    const double q = quality[t];
    minimum = std::min(minimum, q);
    sum += q;
    ++count;
    inverted += q == kInvalidTetQuality;
    for (std::size_t i = 0; i < below.size(); ++i)
    {
      below[i] += q < thresholds[i];
    }
  }
  out.Mean = count ? sum / count : 0.0;
  minimum = count ? minimum : 0.0;
  return out;
}

std::pair<double, std::int64_t> MinimumObjective(
  const TetMesh& mesh, Objective objective, const ParallelForFunction& parallelFor)
{
  std::vector<double> quality(mesh.NumberOfSlots(), kAboveEveryObjective);
  RunParallel(parallelFor, mesh.NumberOfSlots(), [&](std::int64_t begin, std::int64_t end) {
    for (Index t = Index(begin); t < Index(end); ++t)
    {
      if (mesh.IsAlive(t))
      {
        Vec3 p[4];
        mesh.GetTetPoints(t, p);
        quality[t] = TetObjective(objective, p[0], p[1], p[2], p[3]);
      }
    }
  });
  return { quality.empty() ? kAboveEveryObjective : *std::min_element(quality.begin(), quality.end()),
    std::count(quality.begin(), quality.end(), kInvalidTetQuality) };
}

MeshSummary SummariseMesh(const TetMesh& mesh, const LockedFaceSet& locked, const MeshRating& rating,
  const ParallelForFunction& parallelFor, TetScoreCache* scores)
{
  const Objective objective = rating.Quality;
  const ClassificationThresholds& thresholds = rating.Thresholds;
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
} // namespace localremesh
