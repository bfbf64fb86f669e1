// Shewchuk's multi-face removal, the inverse of edge removal: faces sandwiched
// between two nodes u and w (each face has a tet with apex u on one side and
// apex w on the other) are removed together with their 2k tets, and the k+2
// tets around the new edge uw take their place. A dynamic programme over the
// tree of sandwiched faces grown from a start face picks the subset that
// maximises the smallest new quality. k = 1 is the 2-3 flip.
#pragma once

#include "Mesh/TetMesh.h"
#include "Quality/QualityObjective.h"

#include <functional>
#include <vector>

namespace localremesh
{
struct FaceRemoval
{
  double Quality = kInvalidTetQuality; ///< smallest objective over NewTets
  Index U = kNoIndex, W = kNoIndex;
  std::vector<Index> Cavity;           ///< the removed tets
  std::vector<Tet> NewTets;            ///< the tets around the new edge uw
  int Faces = 0;                       ///< how many faces were removed
};

/// What a search rates and may take: `Removable(t, f)` says whether face f of
/// tet t may disappear (not locked, same region behind it); at most MaxFaces
/// sandwiched faces are considered.
struct FaceRemovalSearch
{
  Objective Quality = Objective::EAS;
  int MaxFaces = 12;
  std::function<bool(Index, int)> Removable;
};

/// Starts from face f of tet t. Quality stays kInvalidTetQuality when nothing
/// valid is found.
FaceRemoval BestMultiFaceRemoval(const TetMesh& mesh, Index t, int f, const FaceRemovalSearch& search);
} // namespace localremesh
