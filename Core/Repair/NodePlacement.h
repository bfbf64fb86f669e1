// Beyond the paper: the position of one node that maximises the smallest
// quality of the tets around it, their connectivity fixed (optimisation-based
// smoothing of a single node, as in Freitag & Ollivier-Gooch; the paper's nodes
// only ever move along an edge, §2.3). Used by the last-resort repairs, for a
// free node held by the boundary and for the new node of an edge split.
#pragma once

#include "Mesh/TetMesh.h"
#include "Quality/QualityObjective.h"
#include "Repair/StarCorners.h"

#include <vector>

namespace localremesh
{
/// `tets` each contain `centre` once (kNewNode or a node id); the other nodes
/// stay at mesh.Point. Searches from `position` (Nelder-Mead simplices on the
/// minimum objective, kRuns in NodePlacement.cpp) and leaves the best position
/// found there. Returns the minimum
/// objective at it; kInvalidTetQuality if no valid position was found.
double BestPosition(const TetMesh& mesh, const std::vector<Tet>& tets, Index centre, Objective objective,
  Vec3& position);
/// The same over a star's corners (the other nodes where the caller has them).
double BestPosition(const StarCorners& star, Objective objective, Vec3& position);
} // namespace localremesh
