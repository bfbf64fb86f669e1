// What the stages report of a whole mesh, in one place (issue 25): the
// objective's summary of a sweep, the least objective of a removal, and the
// counts Local Remesh reports before and after. (Compute EE/NE Quality's
// QualitySummary, Quality/QualitySummary.h, sums per-tet ratings that need no
// TetMesh, so that the VTK filter can add up its cells in parallel.)
#pragma once

#include "Base/ParallelFor.h"
#include "Mesh/MeshLocks.h"
#include "Mesh/TetMesh.h"
#include "Mesh/TetScoreCache.h"
#include "Quality/DegenerateClassification.h"
#include "Quality/QualityObjective.h"

#include <cstdint>
#include <utility>
#include <vector>

namespace localremesh
{
/// A sweep's summary of the objective over the live tets.
struct ObjectiveSummary
{
  double Minimum = 0.0, Mean = 0.0;
  std::int64_t Inverted = 0;       ///< inverted or flat (kInvalidTetQuality)
  std::vector<std::int64_t> Below; ///< per threshold: how many below it
};

/// From `quality`, the objective of every slot.
ObjectiveSummary SummariseObjective(const TetMesh& mesh, const std::vector<double>& quality,
  const std::vector<double>& thresholds);

/// The least objective over the live tets (kAboveEveryObjective for none), and
/// how many are not positive (inverted or flat: kInvalidTetQuality).
std::pair<double, std::int64_t> MinimumObjective(
  const TetMesh& mesh, Objective objective, const ParallelForFunction& parallelFor);

/// Counts over the live tets of a mesh.
struct MeshSummary
{
  /// (NotATet unused)
  CountsByType Types{};
  double MinObjective = 0, MinDihedral = 0;
  /// Tets with EAS below the classification's EAS threshold and a node not on
  /// a locked face (typed or not): what a local change might still lift.
  std::int64_t LowQualityInterior = 0;
  /// Of those, the degenerate ones (Type I-IV).
  std::int64_t DegenerateInterior = 0;
};

/// What a mesh summary rates tets by.
struct MeshRating
{
  Objective Quality;
  ClassificationThresholds Thresholds;
};

/// `scores` (optional) gets the objective and types it computes, where it
/// serves them.
MeshSummary SummariseMesh(const TetMesh& mesh, const LockedFaceSet& locked, const MeshRating& rating,
  const ParallelForFunction& parallelFor, TetScoreCache* scores = nullptr);
} // namespace localremesh
